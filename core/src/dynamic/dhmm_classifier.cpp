#include "sign_hand/dynamic/dhmm_classifier.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "sign_hand/classify/model_file.h"
#include "sign_hand/classify/model_header.h"

namespace sign_hand::core {
namespace {

constexpr int kMaxDimension = 1024;
constexpr int kMaxStates = 1000;
constexpr int kMaxSymbols = 10000;
constexpr int kRestartIterations = 10;  // GRT: each random start is trained this long
constexpr double kRowTolerance = 1e-6;  // a stored distribution must sum to 1 within this

}  // namespace

DhmmClassifier::DhmmClassifier(DhmmOptions options) : options_(options) { checkOptions(); }

void DhmmClassifier::checkOptions() const {
  const DhmmOptions& o = options_;
  if (o.symbols < 1 || o.symbols > kMaxSymbols)
    throw std::invalid_argument("DHMM: symbols must be within 1..10000");
  if (o.states < 1 || o.states > kMaxStates)
    throw std::invalid_argument("DHMM: states must be within 1..1000");
  if (o.left_right && (o.delta < 1 || o.delta >= std::max(2, o.states + 1)))
    throw std::invalid_argument("DHMM: delta must be within 1..states");
  if (o.downsample_factor < 1 || o.downsample_factor > 1000)
    throw std::invalid_argument("DHMM: downsample factor must be within 1..1000");
  if (o.max_iterations < 0 || o.random_restarts < 1)
    throw std::invalid_argument("DHMM: bad iteration counts");
  if (!(o.min_improvement >= 0.0))
    throw std::invalid_argument("DHMM: min improvement must be >= 0");
  if (!(o.emission_floor >= 0.0 && o.emission_floor * o.symbols < 1.0))
    throw std::invalid_argument("DHMM: emission floor must be within [0, 1 / symbols)");
  if (!(o.rejection_threshold >= 0.0 && o.rejection_threshold <= 1.0))
    throw std::invalid_argument("DHMM: rejection threshold must be within [0, 1]");
}

void DhmmClassifier::setRejectionThreshold(double threshold) {
  if (!(threshold >= 0.0 && threshold <= 1.0))
    throw std::invalid_argument("DHMM: rejection threshold must be within [0, 1]");
  options_.rejection_threshold = threshold;
}

std::vector<int> DhmmClassifier::symbolise(const TimeSeries& series) const {
  const TimeSeries s = blockAverage(series, options_.downsample_factor);
  std::vector<int> out(s.length());
  for (int t = 0; t < s.length(); ++t) out[t] = quantiser_.quantise(s.frame(t));
  return out;
}

void DhmmClassifier::train(const GestureDataset& data) {
  checkGestureDataset(data, "DHMM", 1);
  if (data.dimension > kMaxDimension)
    throw std::invalid_argument("DHMM training: feature dimension too large");
  const int classes = static_cast<int>(data.class_names.size());
  std::vector<TimeSeries> smoothed(data.size());
  std::vector<double> frames;
  for (std::size_t i = 0; i < data.size(); ++i) {
    smoothed[i] = blockAverage(data.samples[i], options_.downsample_factor);
    frames.insert(frames.end(), smoothed[i].data.begin(), smoothed[i].data.end());
  }
  const int count = static_cast<int>(frames.size() / data.dimension);
  if (count < options_.symbols)
    throw std::invalid_argument("DHMM training: " + std::to_string(count) + " frames cannot fit " +
                                std::to_string(options_.symbols) + " symbols");
  KMeansQuantiser quantiser =
      KMeansQuantiser::train(frames.data(), count, data.dimension, options_.symbols, options_.seed);

  std::mt19937 rng(options_.seed);
  const int delta = options_.left_right ? options_.delta : 0;
  std::vector<DiscreteHmm> models;
  for (int c = 0; c < classes; ++c) {
    std::vector<std::vector<int>> sequences;
    for (int i : data.classSamples(c)) {
      std::vector<int> seq(smoothed[i].length());
      for (int t = 0; t < smoothed[i].length(); ++t)
        seq[t] = quantiser.quantise(smoothed[i].frame(t));
      sequences.push_back(std::move(seq));
    }
    DiscreteHmm best;
    double best_ll = -std::numeric_limits<double>::infinity();
    for (int r = 0; r < options_.random_restarts; ++r) {
      DiscreteHmm h = DiscreteHmm::random(options_.states, options_.symbols, delta, rng);
      const std::vector<double> history =
          h.train(sequences, std::min(kRestartIterations, options_.max_iterations),
                  options_.min_improvement, options_.emission_floor);
      if (r == 0 || history.back() > best_ll) {
        best_ll = history.back();
        best = h;
      }
    }
    best.train(sequences, options_.max_iterations, options_.min_improvement,
               options_.emission_floor);
    models.push_back(std::move(best));
  }
  class_names_ = data.class_names;
  feature_name_ = data.feature_name.empty() ? "unknown" : data.feature_name;
  dims_ = data.dimension;
  quantiser_ = std::move(quantiser);
  models_ = std::move(models);
}

DhmmPrediction DhmmClassifier::predict(const TimeSeries& query) const {
  DhmmWorkspace ws;
  return predict(query, &ws);
}

DhmmPrediction DhmmClassifier::predict(const TimeSeries& query, DhmmWorkspace* ws) const {
  if (!trained()) throw std::logic_error("DHMM: predict() before train() or load()");
  if (query.dims != dims_)
    throw std::invalid_argument("DHMM predict: query has " + std::to_string(query.dims) +
                                " values per frame, model " + std::to_string(dims_));
  if (query.length() == 0) throw std::invalid_argument("DHMM predict: empty query");
  if (!query.finite()) throw std::invalid_argument("DHMM predict: query has a non-finite value");
  blockAverage(query, options_.downsample_factor, &ws->smoothed_);
  const int T = ws->smoothed_.length();
  ws->symbols_.resize(T);
  for (int t = 0; t < T; ++t) ws->symbols_[t] = quantiser_.quantise(ws->smoothed_.frame(t));

  DhmmPrediction p;
  p.class_count = classCount();
  int best = 0;
  for (int c = 0; c < p.class_count; ++c) {
    p.class_log_likelihood[c] = models_[c].logLikelihood(ws->symbols_.data(), T, &ws->alpha_);
    if (p.class_log_likelihood[c] > p.class_log_likelihood[best]) best = c;
  }
  // Posteriors with equal priors, computed relative to the best (no underflow).
  const double top = p.class_log_likelihood[best];
  double sum = 0.0;
  for (int c = 0; c < p.class_count; ++c) {
    p.class_posterior[c] = top == -std::numeric_limits<double>::infinity()
                               ? 1.0
                               : std::exp(p.class_log_likelihood[c] - top);
    sum += p.class_posterior[c];
  }
  for (int c = 0; c < p.class_count; ++c) p.class_posterior[c] /= sum;
  p.label = best;
  p.log_likelihood = top;
  p.confidence = p.class_posterior[best];
  p.rejected = options_.null_rejection && !(p.confidence > options_.rejection_threshold);
  return p;
}

void DhmmClassifier::save(const std::string& path) const {
  if (!trained()) throw std::logic_error("DHMM: save() before train()");
  ModelFileWriter w(
      {"sign_hand dynamic gesture model: discrete HMMs, one per class (thesis 5.4.1)",
       "frames are block-averaged, quantised to the nearest [quantiser] centroid, then scored"});
  writeModelHeader(w, {kType, feature_name_, dims_, "", class_names_});
  w.beginSection("hmm");
  w.addInteger("states", options_.states);
  w.addInteger("symbols", options_.symbols);
  w.add("topology", options_.left_right ? "left_right" : "ergodic");
  w.addInteger("delta", options_.delta);
  w.addInteger("downsample_factor", options_.downsample_factor);
  w.beginSection("training");
  w.addInteger("max_iterations", options_.max_iterations);
  w.addNumber("min_improvement", options_.min_improvement);
  w.addInteger("random_restarts", options_.random_restarts);
  w.addNumber("emission_floor", options_.emission_floor);
  w.addInteger("seed", options_.seed);
  w.beginSection("rejection");
  w.addInteger("enabled", options_.null_rejection ? 1 : 0);
  w.addNumber("threshold", options_.rejection_threshold);
  writeRejectionCalibration(w, rejection_calibration_);
  w.beginSection("quantiser");
  for (int k = 0; k < quantiser_.clusters(); ++k)
    w.addNumbers("centroid_" + std::to_string(k),
                 std::vector<double>(quantiser_.centroid(k), quantiser_.centroid(k) + dims_));
  for (int c = 0; c < classCount(); ++c) {
    const DiscreteHmm& h = models_[c];
    w.beginSection("hmm_" + class_names_[c]);
    std::vector<double> pi(h.states());
    for (int i = 0; i < h.states(); ++i) pi[i] = h.pi(i);
    w.addNumbers("pi", pi);
    for (int i = 0; i < h.states(); ++i) {
      std::vector<double> a(h.states()), b(h.symbols());
      for (int j = 0; j < h.states(); ++j) a[j] = h.a(i, j);
      for (int k = 0; k < h.symbols(); ++k) b[k] = h.b(i, k);
      w.addNumbers("a_" + std::to_string(i), a);
      w.addNumbers("b_" + std::to_string(i), b);
    }
  }
  w.write(path);
}

DhmmClassifier DhmmClassifier::load(const std::string& path, const ModelExpectation& expect) {
  return load(ModelFileReader::read(path, {}), expect);
}

DhmmClassifier DhmmClassifier::load(const ModelFileReader& file, const ModelExpectation& expect) {
  ModelHeaderLimits limits;
  limits.max_dimension = kMaxDimension;
  limits.max_classes = kMaxGestureClasses;
  const ModelHeader header = readModelHeader(file, kType, limits, expect);
  const std::string& feature_name = header.feature_name;
  const int dims = header.feature_dimension;
  const std::vector<std::string>& names = header.class_names;
  const int count = static_cast<int>(names.size());

  DhmmOptions o;
  const ModelSection& hmm = file.section("hmm");
  o.states = static_cast<int>(hmm.integer("states", 1, kMaxStates));
  o.symbols = static_cast<int>(hmm.integer("symbols", 1, kMaxSymbols));
  const std::string topology = hmm.word("topology");
  if (topology != "left_right" && topology != "ergodic")
    hmm.fail(hmm.entry("topology").line,
             "topology must be left_right or ergodic, is '" + topology + "'");
  o.left_right = topology == "left_right";
  o.delta = static_cast<int>(hmm.integer("delta", o.left_right ? 1 : 0, std::max(1, o.states)));
  o.downsample_factor = static_cast<int>(hmm.integer("downsample_factor", 1, 1000));
  const ModelSection& training = file.section("training");
  o.max_iterations = static_cast<int>(training.integer("max_iterations", 0, 1000000));
  o.min_improvement = training.number("min_improvement");
  o.random_restarts = static_cast<int>(training.integer("random_restarts", 1, 1000));
  o.emission_floor = training.number("emission_floor");
  o.seed = static_cast<std::uint32_t>(training.integer("seed", 0, 0xffffffffLL));
  const ModelSection& rejection = file.section("rejection");
  o.null_rejection = rejection.integer("enabled", 0, 1) != 0;
  o.rejection_threshold = rejection.number("threshold");
  DhmmClassifier out;
  try {
    out = DhmmClassifier(o);
  } catch (const std::invalid_argument& e) {
    hmm.fail(hmm.line(), e.what());
  }

  const ModelSection& q = file.section("quantiser");
  std::vector<double> centroids;
  for (int k = 0; k < o.symbols; ++k) {
    const std::vector<double> c = q.numbers("centroid_" + std::to_string(k), dims);
    centroids.insert(centroids.end(), c.begin(), c.end());
  }
  if (q.has("centroid_" + std::to_string(o.symbols)))
    q.fail(q.entry("centroid_" + std::to_string(o.symbols)).line,
           "more centroids than the " + std::to_string(o.symbols) + " symbols");

  auto checkDistribution = [](const ModelSection& s, const std::string& key,
                              const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v) {
      if (x < 0.0) s.fail(s.entry(key).line, "'" + key + "' has a negative probability");
      sum += x;
    }
    if (std::fabs(sum - 1.0) > kRowTolerance)
      s.fail(s.entry(key).line, "'" + key + "' does not sum to 1");
  };
  std::vector<DiscreteHmm> models;
  for (int c = 0; c < count; ++c) {
    const ModelSection& s = file.section("hmm_" + names[c]);
    DiscreteHmm h(o.states, o.symbols);
    const std::vector<double> pi = s.numbers("pi", o.states);
    checkDistribution(s, "pi", pi);
    for (int i = 0; i < o.states; ++i) h.setPi(i, pi[i]);
    if (o.left_right && pi[0] != 1.0)
      s.fail(s.entry("pi").line, "a left-right model must start in state 0");
    for (int i = 0; i < o.states; ++i) {
      const std::string ak = "a_" + std::to_string(i), bk = "b_" + std::to_string(i);
      const std::vector<double> a = s.numbers(ak, o.states), b = s.numbers(bk, o.symbols);
      checkDistribution(s, ak, a);
      checkDistribution(s, bk, b);
      for (int j = 0; j < o.states; ++j) {
        if (o.left_right && (j < i || j > i + o.delta) && a[j] != 0.0)
          s.fail(s.entry(ak).line, "transition " + std::to_string(i) + " -> " + std::to_string(j) +
                                       " breaks the left-right structure (delta " +
                                       std::to_string(o.delta) + ")");
        h.setA(i, j, a[j]);
      }
      for (int k = 0; k < o.symbols; ++k) h.setB(i, k, b[k]);
    }
    models.push_back(std::move(h));
  }

  out.class_names_ = names;
  out.feature_name_ = feature_name;
  out.dims_ = dims;
  out.quantiser_ = KMeansQuantiser(dims, centroids);
  out.models_ = std::move(models);
  out.rejection_calibration_ = readRejectionCalibration(file);
  return out;
}

}  // namespace sign_hand::core
