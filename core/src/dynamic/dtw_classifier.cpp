#include "sign_hand/dynamic/dtw_classifier.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "sign_hand/classify/model_file.h"
#include "sign_hand/classify/model_header.h"
#include "sign_hand/dynamic/dtw_model_selection.h"
#include "sign_hand/dynamic/dtw_screen.h"

namespace sign_hand::core {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxDimension = 1024;
constexpr int kMaxFrames = 100000;
// Query rows per block of the ordering key. Coarse blocks make the key ~15x cheaper than
// LB_Keogh and still rank the nearest templates first; on the benchmark, 5-row blocks were
// ~20 % slower overall (the key cost more than the better order saved), 15 and 30 equal.
constexpr int kOrderBlockRows = 15;
// Templates visited in key order; the others follow in any order.
constexpr std::size_t kOrderedHead = 16;
// Models with at least this many templates are searched group by group (dtw_classifier.h).
// Below it the per-template keys are cheap enough and the groups would not pay for themselves.
constexpr int kGroupSearchTemplates = 256;
// Templates per group. Larger groups mean fewer group bounds for the classes far away, and
// looser envelopes for the near one. On bench_dtw's large case (30 frames, CPU time per query
// in one run): 32 -> 64 was 13 % faster without normalisation and 5 % slower with
// centre_extent; 128 was 17 % faster without and 15 % slower with it.
constexpr std::size_t kGroupSize = 64;
// Envelope memory a workspace keeps for the query lengths it has seen (refreshWorkspace()).
constexpr std::size_t kCacheBytes = std::size_t{256} << 20;

// Absolute slack of projectionRowBounds(), per unit of frame norm (dtw_distance.h: >= 1e-12).
constexpr double kProjectionMargin = 1e-10;
// The smallest mean difference, per unit of frame norm, worth a projection bound.
constexpr double kMinShift = 1e-6;
// float's unit roundoff: the error of the screen's projections (dtw_screen.h).
constexpr double kFloatRoundoff = 1.0 / (1 << 24);
// The embedding stage (dtw_embedding.h): principal directions kept (embedded frames have one
// more value), the least frame dimension it is built for (below it the screen is cheap
// enough), the least share of the difference variance the directions must hold (below it the
// stage rules out too little to pay for itself), and the difference vectors sampled for each
// covariance at training and load time.
constexpr int kEmbedDirections = 7;
constexpr int kMinEmbedDims = 24;
constexpr double kMinEmbedCaptured = 0.5;
constexpr std::size_t kEmbedSamples = 20000;

double frameNorm(const double* f, int stride) {
  double s = 0.0;
  for (int k = 0; k < stride; ++k) s += f[k] * f[k];
  return std::sqrt(s);
}

std::uint64_t nextModelId() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

double confidenceOf(double distance, double threshold) {
  if (threshold > 0.0) return std::exp2(-distance / threshold);
  return distance == 0.0 ? 1.0 : 0.0;
}

// The largest norm of the rows (width values each) of `rows`.
double maxRowNorm(const std::vector<double>& rows, int width) {
  double best = 0.0;
  for (std::size_t i = 0; i + width <= rows.size(); i += width) {
    double s = 0.0;
    for (int k = 0; k < width; ++k) s += rows[i + k] * rows[i + k];
    best = std::max(best, s);
  }
  return std::sqrt(best) * (1.0 + 1e-12);
}

// Adds v v' (dims values) to the upper triangle of c (dims x dims).
void addOuter(const double* v, int dims, double* c) {
  for (int a = 0; a < dims; ++a) {
    double* row = c + static_cast<std::size_t>(a) * dims;
    for (int b = a; b < dims; ++b) row[b] += v[a] * v[b];
  }
}

// c's upper triangle mirrored, divided by its trace (each covariance then weighs the same).
void finishCovariance(int dims, std::vector<double>* c) {
  double trace = 0.0;
  for (int a = 0; a < dims; ++a) trace += (*c)[static_cast<std::size_t>(a) * dims + a];
  for (int a = 0; a < dims; ++a)
    for (int b = a; b < dims; ++b) {
      const double v = trace > 0.0 ? (*c)[static_cast<std::size_t>(a) * dims + b] / trace : 0.0;
      (*c)[static_cast<std::size_t>(a) * dims + b] = v;
      (*c)[static_cast<std::size_t>(b) * dims + a] = v;
    }
}

// The embedding of a large model's templates (dtw_embedding.h), chosen on two covariances of
// equal weight: of the differences between two templates of one class (each and the next of
// its class, frames matched in proportion to their lengths: what separates a query from its
// own class's templates, the hard part of the search), and of the frames about their mean
// (what separates the classes). Empty where too little of their variance lies in the kept
// directions. Deterministic: the same templates give the same embedding at training and load.
DtwEmbedding chooseEmbedding(const std::vector<double>& frames, const std::vector<int>& offset,
                             const std::vector<int>& length, int stride, int dims,
                             const std::vector<std::vector<int>>& classes) {
  if (dims < kMinEmbedDims) return {};
  const int templates = static_cast<int>(length.size());
  std::size_t total_frames = 0;
  for (int n : length) total_frames += n;
  const std::size_t step = std::max<std::size_t>(1, total_frames / kEmbedSamples);
  auto frame = [&](int t, int i) {
    return frames.data() + static_cast<std::size_t>(offset[t] + i) * stride;
  };
  std::vector<double> mean(dims, 0.0);
  for (int t = 0; t < templates; ++t)
    for (int i = 0; i < length[t]; ++i)
      for (int k = 0; k < dims; ++k) mean[k] += frame(t, i)[k];
  for (double& v : mean) v /= static_cast<double>(total_frames);
  std::vector<double> between(static_cast<std::size_t>(dims) * dims, 0.0), within(between);
  std::vector<double> v(dims);
  std::size_t counter = 0;
  for (int t = 0; t < templates; ++t)
    for (int i = 0; i < length[t]; ++i)
      if (counter++ % step == 0) {
        for (int k = 0; k < dims; ++k) v[k] = frame(t, i)[k] - mean[k];
        addOuter(v.data(), dims, between.data());
      }
  counter = 0;
  for (const std::vector<int>& members : classes)
    for (std::size_t a = 0; a + 1 < members.size(); ++a) {
      const int s = members[a], t = members[a + 1];
      for (int i = 0; i < length[s]; ++i)
        if (counter++ % step == 0) {
          const int j =
              length[s] > 1
                  ? static_cast<int>(static_cast<long long>(i) * (length[t] - 1) / (length[s] - 1))
                  : 0;
          for (int k = 0; k < dims; ++k) v[k] = frame(s, i)[k] - frame(t, j)[k];
          addOuter(v.data(), dims, within.data());
        }
    }
  finishCovariance(dims, &between);
  finishCovariance(dims, &within);
  for (std::size_t k = 0; k < between.size(); ++k) between[k] += within[k];
  DtwEmbedding e = makeDtwEmbedding(between, mean, dims, std::min(kEmbedDirections, dims - 1));
  if (e.captured < kMinEmbedCaptured) return {};
  // The last value centred on the templates' mean residual (dtw_embedding.h: for the screen).
  std::vector<double> embedded;
  double residual = 0.0;
  for (int t = 0; t < templates; ++t) {
    embedFrames(e, frame(t, 0), length[t], stride, &embedded);
    for (int i = 0; i < length[t]; ++i)
      residual += embedded[static_cast<std::size_t>(i) * e.width() + e.k];
  }
  e.residual_offset = residual / static_cast<double>(total_frames);
  return e;
}

}  // namespace

const char* dtwTemplateSelectionName(DtwTemplateSelection s) {
  return s == DtwTemplateSelection::kClassMedoid ? "class_medoid" : "all_samples";
}

const char* dtwCostScaleName(DtwCostScale s) {
  return s == DtwCostScale::kTotal ? "total" : "total_over_lengths";
}

DtwClassifier::DtwClassifier(DtwOptions options) : options_(options) { checkOptions(); }

void DtwClassifier::checkOptions() const {
  if (!(options_.radius >= 0.0 && options_.radius <= 1.0))
    throw std::invalid_argument("DTW: radius must be within [0, 1]");
  if (options_.smoothing_factor < 1 || options_.smoothing_factor > 1000)
    throw std::invalid_argument("DTW: smoothing factor must be within 1..1000");
  if (!std::isfinite(options_.rejection_gamma))
    throw std::invalid_argument("DTW: rejection gamma must be finite");
  if (options_.resample_length != 0 &&
      (options_.resample_length < 2 || options_.resample_length > kMaxFrames))
    throw std::invalid_argument("DTW: resample length must be 0 (off) or within 2..100000");
}

static std::string fmtScore(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

static std::string fmtRadius(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string DtwSelection::str() const {
  if (empty()) return "";
  const DtwSelectionScore& c = scores[chosen];
  std::string s = std::string("normalise=") + seriesNormalisationName(c.normalisation) +
                  " resample=" + std::to_string(c.resample_length) +
                  " templates=" + dtwTemplateSelectionName(c.templates) +
                  " radius=" + fmtRadius(c.radius) + " (cv " + folds + ", " +
                  std::to_string(samples) + " samples, within " + fmtScore(margin) +
                  " of the best:";
  char buf[32];
  for (const DtwSelectionScore& x : scores) {
    std::snprintf(buf, sizeof buf, " %.3f", x.accuracy);
    s += std::string(" ") + seriesNormalisationName(x.normalisation) + "/" +
         std::to_string(x.resample_length) + "/" + dtwTemplateSelectionName(x.templates) +
         (x.radius != c.radius || &x == &c ? "/r" + fmtRadius(x.radius) : std::string()) + buf;
    if (x.held_out != scores.front().held_out) s += " of " + std::to_string(x.held_out);
  }
  return s + ")";
}

void DtwClassifier::prepareInto(const TimeSeries& series, TimeSeries* normalised,
                                TimeSeries* smoothed) const {
  if (options_.resample_length > 0) {
    resampleSeries(series, options_.resample_length, normalised);
  } else {
    normalised->dims = series.dims;
    normalised->data.assign(series.data.begin(), series.data.end());
  }
  if (options_.normalisation == SeriesNormalisation::kZNormalise ||
      options_.normalisation == SeriesNormalisation::kCentreExtent)
    normaliseSeries(options_.normalisation, normalised);
  blockAverage(*normalised, options_.smoothing_factor, smoothed);
  if (options_.normalisation == SeriesNormalisation::kOffsetFirstFrame)
    normaliseSeries(SeriesNormalisation::kOffsetFirstFrame, smoothed);
}

TimeSeries DtwClassifier::prepare(const TimeSeries& series) const {
  TimeSeries normalised, smoothed;
  prepareInto(series, &normalised, &smoothed);
  return smoothed;
}

double DtwClassifier::scaleFor(int query_length, int t) const {
  return options_.cost_scale == DtwCostScale::kTotal
             ? 1.0
             : static_cast<double>(query_length + length_[t]);
}

void DtwClassifier::adoptTemplates(const std::vector<TimeSeries>& prepared, std::vector<int> labels,
                                   std::vector<int> sources) {
  stride_ = paddedStride(dims_);
  frames_.clear();
  offset_.clear();
  length_.clear();
  columns_.clear();
  column_offset_.clear();
  std::vector<double> padded, columns;
  int frames = 0;
  for (const TimeSeries& s : prepared) {
    padFrames(s.data.data(), s.length(), dims_, &padded);
    frames_.insert(frames_.end(), padded.begin(), padded.end());
    offset_.push_back(frames);
    length_.push_back(s.length());
    frames += s.length();
    columnFrames(padded.data(), s.length(), stride_, dims_, &columns);
    column_offset_.push_back(columns_.size());
    columns_.insert(columns_.end(), columns.begin(), columns.end());
  }
  template_labels_ = std::move(labels);
  template_sources_ = std::move(sources);
  groups_.clear();
  means_.clear();
  norm_max_.clear();
  group_mean_boxes_.clear();
  half_means_.clear();
  screen_columns_.clear();
  screen_norms_.clear();
  screen_offset_.clear();
  lane_blocks_.clear();
  group_blocks_.clear();
  lane_values_.clear();
  lane_norms_.clear();
  embedding_ = {};
  embed_blocks_.clear();
  group_embed_blocks_.clear();
  embed_values_.clear();
  embed_norms_.clear();
  embed_error_.clear();
  embed_norm_.clear();
  if (templateCount() >= kGroupSearchTemplates) {
    // Per class, its templates in groups of up to kGroupSize, in template order.
    for (int c = 0; c < classCount(); ++c) {
      std::vector<int> members;
      for (int t = 0; t < templateCount(); ++t)
        if (template_labels_[t] == c) members.push_back(t);
      for (std::size_t first = 0; first < members.size(); first += kGroupSize)
        groups_.emplace_back(members.begin() + first,
                             members.begin() + std::min(members.size(), first + kGroupSize));
    }
    means_.assign(static_cast<std::size_t>(templateCount()) * stride_, 0.0);
    for (int t = 0; t < templateCount(); ++t) {
      double* mean = means_.data() + static_cast<std::size_t>(t) * stride_;
      for (int i = 0; i < length_[t]; ++i)
        for (int k = 0; k < dims_; ++k)
          mean[k] += frames_[static_cast<std::size_t>(offset_[t] + i) * stride_ + k];
      for (int k = 0; k < dims_; ++k) mean[k] /= length_[t];
    }
    // The first half's mean: with the whole mean, the key that orders a group's members (the
    // whole means coincide after centring).
    half_means_.assign(static_cast<std::size_t>(templateCount()) * stride_, 0.0);
    for (int t = 0; t < templateCount(); ++t)
      halfMean(frames_.data() + static_cast<std::size_t>(offset_[t]) * stride_, length_[t],
               half_means_.data() + static_cast<std::size_t>(t) * stride_);
    // Centred samples (centre_extent, z-normalisation) leave the projection bound no direction:
    // those models screen in lane blocks, the others one template at a time (see predict()),
    // and each keeps only its own form of the screen.
    const bool centred = options_.normalisation == SeriesNormalisation::kCentreExtent ||
                         options_.normalisation == SeriesNormalisation::kZNormalise;
    // With an embedding (dtw_embedding.h), its lane blocks come first, and what they leave is
    // screened one template at a time (few per block are left, and a block of 66-D lanes costs
    // as much for one as for 16).
    {
      std::vector<std::vector<int>> classes(classCount());
      for (int t = 0; t < templateCount(); ++t) classes[template_labels_[t]].push_back(t);
      embedding_ = chooseEmbedding(frames_, offset_, length_, stride_, dims_, classes);
    }
    const bool embedded = !embedding_.empty();
    const bool wide_lanes = centred && !embedded;
    std::vector<float> columns_f, norms_f;
    for (int t = 0; t < templateCount() && !wide_lanes; ++t) {
      screenColumns(frames_.data() + static_cast<std::size_t>(offset_[t]) * stride_, length_[t],
                    stride_, dims_, &columns_f, &norms_f);
      screen_offset_.push_back(screen_columns_.size());
      screen_columns_.insert(screen_columns_.end(), columns_f.begin(), columns_f.end());
      screen_norms_.insert(screen_norms_.end(), norms_f.begin(), norms_f.end());
    }
    // Lane blocks (dtw_screen.h): each group's members in chunks of kScreenLanes, in a greedy
    // nearest-mean chain so that a block holds similar templates (a block's screen stops only
    // when all its lanes have given up).
    std::vector<const double*> lane_frames(kScreenLanes);
    std::vector<int> lane_lengths(kScreenLanes);
    std::vector<std::vector<double>> embedded_frames(embedded ? templateCount() : 0);
    embed_error_.assign(embedded ? templateCount() : 0, 0.0);
    embed_norm_.assign(embedded ? templateCount() : 0, 0.0);
    for (int t = 0; t < templateCount() && embedded; ++t) {
      embed_error_[t] =
          embedFrames(embedding_, frames_.data() + static_cast<std::size_t>(offset_[t]) * stride_,
                      length_[t], stride_, &embedded_frames[t]);
      embed_norm_[t] = maxRowNorm(embedded_frames[t], embedding_.width());
    }
    std::vector<int> embed_chain;
    for (std::size_t g = 0; g < groups_.size() && (wide_lanes || embedded); ++g) {
      std::vector<int> chain, left = groups_[g];
      chain.push_back(left.front());
      left.erase(left.begin());
      while (!left.empty()) {
        const double* a = means_.data() + static_cast<std::size_t>(chain.back()) * stride_;
        std::size_t next = 0;
        double nearest = kInf;
        for (std::size_t k = 0; k < left.size(); ++k) {
          const double d = frameDistance(
              a, means_.data() + static_cast<std::size_t>(left[k]) * stride_, stride_);
          if (d < nearest) {
            nearest = d;
            next = k;
          }
        }
        chain.push_back(left[next]);
        left.erase(left.begin() + next);
      }
      // A chain in blocks of kScreenLanes: of the frames (width dims_, stride_ apart) or of
      // the embedded frames (width embedding_.width()).
      auto makeBlocks = [&](const std::vector<int>& chain, bool embedding,
                            std::vector<LaneBlock>* blocks, std::vector<float>* values,
                            std::vector<float>* norms) {
        std::vector<int> made;
        for (std::size_t first = 0; first < chain.size(); first += kScreenLanes) {
          LaneBlock block;
          block.count = static_cast<int>(std::min<std::size_t>(kScreenLanes, chain.size() - first));
          for (int lane = 0; lane < block.count; ++lane) {
            const int t = chain[first + lane];
            block.members[lane] = t;
            lane_frames[lane] =
                embedding ? embedded_frames[t].data()
                          : frames_.data() + static_cast<std::size_t>(offset_[t]) * stride_;
            lane_lengths[lane] = length_[t];
          }
          const int width = embedding ? embedding_.width() : dims_;
          screenLaneBlock(lane_frames.data(), lane_lengths.data(), block.count,
                          embedding ? width : stride_, width, &columns_f, &norms_f);
          block.values = values->size();
          block.bytes = columns_f.size();
          block.norms = norms->size();
          values->insert(values->end(), columns_f.begin(), columns_f.end());
          norms->insert(norms->end(), norms_f.begin(), norms_f.end());
          made.push_back(static_cast<int>(blocks->size()));
          blocks->push_back(block);
        }
        return made;
      };
      if (wide_lanes)
        group_blocks_.push_back(
            makeBlocks(chain, false, &lane_blocks_, &lane_values_, &lane_norms_));
      // Samples that are not centred: embedded blocks per group (predict() orders the groups
      // by their means and skips some whole). Centred: made after the last group (below).
      if (embedded && !centred)
        group_embed_blocks_.push_back(
            makeBlocks(chain, true, &embed_blocks_, &embed_values_, &embed_norms_));
      if (embedded && centred) embed_chain.insert(embed_chain.end(), chain.begin(), chain.end());
      if (embedded && centred && g + 1 == groups_.size()) {
        // All groups' chains, by length (stable: the chains stay together within a length):
        // the embedded blocks are searched as one list, not group by group (predict()), and
        // a block of one length has one LB_Keogh envelope (screenKeoghLanes()).
        std::stable_sort(embed_chain.begin(), embed_chain.end(),
                         [&](int a, int b) { return length_[a] < length_[b]; });
        makeBlocks(embed_chain, true, &embed_blocks_, &embed_values_, &embed_norms_);
      }
    }
    group_mean_boxes_.resize(groups_.size() * 2 * stride_);
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      double* lo = group_mean_boxes_.data() + g * 2 * stride_;
      std::fill(lo, lo + stride_, kInf);
      std::fill(lo + stride_, lo + 2 * stride_, -kInf);
      for (int t : groups_[g])
        for (int k = 0; k < stride_; ++k) {
          const double v = means_[static_cast<std::size_t>(t) * stride_ + k];
          lo[k] = std::min(lo[k], v);
          lo[stride_ + k] = std::max(lo[stride_ + k], v);
        }
    }
    norm_max_.assign(templateCount(), 0.0);
    for (int t = 0; t < templateCount(); ++t)
      for (int i = 0; i < length_[t]; ++i)
        norm_max_[t] =
            std::max(norm_max_[t],
                     frameNorm(frames_.data() + static_cast<std::size_t>(offset_[t] + i) * stride_,
                               stride_));
  }
  id_ = nextModelId();
}

void DtwClassifier::halfMean(const double* frames, int length, double* out) const {
  const int half = (length + 1) / 2;
  std::fill(out, out + stride_, 0.0);
  for (int i = 0; i < half; ++i)
    for (int k = 0; k < dims_; ++k) out[k] += frames[static_cast<std::size_t>(i) * stride_ + k];
  for (int k = 0; k < dims_; ++k) out[k] /= half;
}

TimeSeries DtwClassifier::templateSeries(int t) const {
  TimeSeries s(length_[t], dims_);
  for (int i = 0; i < length_[t]; ++i)
    std::copy_n(frames_.data() + static_cast<std::size_t>(offset_[t] + i) * stride_, dims_,
                s.frame(i));
  return s;
}

double DtwClassifier::classRejectionGamma(int c) const {
  return class_gamma_.empty() ? options_.rejection_gamma : class_gamma_[c];
}

void DtwClassifier::recomputeThresholds() {
  thresholds_.resize(class_mu_.size());
  for (std::size_t c = 0; c < class_mu_.size(); ++c)
    thresholds_[c] =
        std::max(0.0, class_mu_[c] + classRejectionGamma(static_cast<int>(c)) * class_sigma_[c]);
}

void DtwClassifier::setRejectionGamma(double gamma) {
  if (!std::isfinite(gamma)) throw std::invalid_argument("DTW: rejection gamma must be finite");
  options_.rejection_gamma = gamma;
  class_gamma_.clear();
  recomputeThresholds();
}

void DtwClassifier::setClassRejectionGammas(const std::vector<double>& gamma) {
  if (static_cast<int>(gamma.size()) != classCount())
    throw std::invalid_argument("DTW: " + std::to_string(gamma.size()) +
                                " class rejection gammas for " + std::to_string(classCount()) +
                                " classes");
  for (double g : gamma)
    if (!std::isfinite(g)) throw std::invalid_argument("DTW: rejection gamma must be finite");
  class_gamma_ = gamma;
  recomputeThresholds();
}

void DtwClassifier::train(const GestureDataset& data, const std::vector<std::string>& subjects) {
  checkGestureDataset(data, "DTW", 2);
  if (!subjects.empty() && subjects.size() != data.size())
    throw std::invalid_argument("DTW training: " + std::to_string(subjects.size()) +
                                " subject names for " + std::to_string(data.size()) + " samples");
  selection_ = {};
  if (options_.choose_normalisation || options_.choose_resampling || options_.choose_templates ||
      options_.choose_radius) {
    selection_ = selectDtwPreprocessing(data, subjects, options_);
    if (!selection_.empty()) {
      options_.normalisation = selection_.scores[selection_.chosen].normalisation;
      options_.resample_length = selection_.scores[selection_.chosen].resample_length;
      options_.templates = selection_.scores[selection_.chosen].templates;
      options_.radius = selection_.scores[selection_.chosen].radius;
    }
  }
  if (data.dimension > kMaxDimension)
    throw std::invalid_argument("DTW training: feature dimension too large");
  for (const TimeSeries& s : data.samples)
    if (s.length() > kMaxFrames)
      throw std::invalid_argument("DTW training: a sample is longer than 100000 frames");
  const int dims = data.dimension;
  const int stride = paddedStride(dims);
  const int classes = static_cast<int>(data.class_names.size());

  std::vector<TimeSeries> prepared(data.size());
  std::vector<std::vector<double>> padded(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    prepared[i] = prepare(data.samples[i]);
    padFrames(prepared[i].data.data(), prepared[i].length(), dims, &padded[i]);
  }
  auto distance = [&](int query, int tmpl, DtwBand* band, DtwRows* rows) {
    const int m = prepared[query].length(), n = prepared[tmpl].length();
    makeSakoeChibaBand(m, n, options_.radius, band);
    const double raw = dtwDistance(padded[query].data(), padded[tmpl].data(), stride, *band, rows);
    return options_.cost_scale == DtwCostScale::kTotal ? raw : raw / static_cast<double>(m + n);
  };

  std::vector<TimeSeries> templates;
  std::vector<int> labels, sources;
  std::vector<double> mu(classes, 0.0), sigma(classes, 0.0);
  DtwBand band;
  DtwRows rows;
  for (int c = 0; c < classes; ++c) {
    const std::vector<int> members = data.classSamples(c);
    const int n = static_cast<int>(members.size());
    // d[a][b]: member a matched as a query against member b as a template.
    std::vector<double> d(static_cast<std::size_t>(n) * n, 0.0);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        if (a != b) d[a * n + b] = distance(members[a], members[b], &band, &rows);
    if (options_.templates == DtwTemplateSelection::kClassMedoid) {
      int best = 0;
      double best_sum = kInf;
      for (int b = 0; b < n; ++b) {
        double sum = 0.0;
        for (int a = 0; a < n; ++a) sum += d[a * n + b];
        if (sum < best_sum) {
          best_sum = sum;
          best = b;
        }
      }
      mu[c] = best_sum / (n - 1);
      double var = 0.0;
      for (int a = 0; a < n; ++a)
        if (a != best) var += (d[a * n + best] - mu[c]) * (d[a * n + best] - mu[c]);
      sigma[c] = n > 2 ? std::sqrt(var / (n - 2)) : 0.0;  // sample deviation of the n - 1 distances
      templates.push_back(prepared[members[best]]);
      labels.push_back(c);
      sources.push_back(members[best]);
    } else {
      std::vector<double> nearest(n, kInf);
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          if (a != b) nearest[a] = std::min(nearest[a], d[a * n + b]);
      for (double v : nearest) mu[c] += v / n;
      double var = 0.0;
      for (double v : nearest) var += (v - mu[c]) * (v - mu[c]);
      sigma[c] = n > 1 ? std::sqrt(var / (n - 1)) : 0.0;
      for (int a = 0; a < n; ++a) {
        templates.push_back(prepared[members[a]]);
        labels.push_back(c);
        sources.push_back(members[a]);
      }
    }
  }

  class_names_ = data.class_names;
  feature_name_ = data.feature_name.empty() ? "unknown" : data.feature_name;
  dims_ = dims;
  class_mu_ = mu;
  class_sigma_ = sigma;
  class_gamma_.clear();
  recomputeThresholds();
  adoptTemplates(templates, labels, sources);
}

void DtwClassifier::refreshWorkspace(DtwWorkspace* ws, int m) const {
  if (ws->model_id_ != id_) {
    ws->lengths_.clear();
    ws->block_terms_.clear();  // its zeros past each lane's length are another model's
    ws->model_id_ = id_;
  }
  const int templates = templateCount();
  const int blocks = (m + kOrderBlockRows - 1) / kOrderBlockRows;
  ws->block_means_.resize(static_cast<std::size_t>(blocks) * stride_);
  ws->row_bounds_.resize(m);
  ws->suffix_bounds_.resize(m + 1);
  ws->order_.resize(templates);
  ++ws->uses_;
  for (std::size_t i = 0; i < ws->lengths_.size(); ++i)
    if (ws->lengths_[i].query_length == m) {
      ws->current_ = i;
      ws->lengths_[i].last_use = ws->uses_;
      return;
    }
  // A new length: a free slot, else the least recently used one. Large models keep fewer
  // lengths: at most kCacheBytes of envelopes (2000 templates x 66-D x 30 frames take ~65 MB
  // a length), at least one.
  // Embedded models of centred samples keep bands alone: their search reads no template
  // envelope (predict(); the others' group skip reads the groups').
  const bool envelopes = embed_blocks_.empty() || !group_embed_blocks_.empty();
  const std::size_t length_bytes =
      envelopes ? sizeof(double) * (static_cast<std::size_t>(rowGroups(m)) * dims_ * 2 *
                                        kDtwGroupRows * (templates + groups_.size()) +
                                    static_cast<std::size_t>(blocks) * 2 * stride_ * templates)
                : sizeof(int) * 2 * static_cast<std::size_t>(m) * templates;
  const std::size_t max_slots = std::clamp<std::size_t>(
      kCacheBytes / std::max<std::size_t>(1, length_bytes), 1, DtwWorkspace::kCachedLengths);
  std::size_t slot = ws->lengths_.size();
  if (slot < max_slots) {
    ws->lengths_.emplace_back();
  } else {
    slot = 0;
    for (std::size_t i = 1; i < ws->lengths_.size(); ++i)
      if (ws->lengths_[i].last_use < ws->lengths_[slot].last_use) slot = i;
  }
  DtwWorkspace::LengthData& l = ws->lengths_[slot];
  l.query_length = m;
  l.last_use = ws->uses_;
  ws->current_ = slot;
  const std::size_t env_size = static_cast<std::size_t>(rowGroups(m)) * dims_ * 2 * kDtwGroupRows;
  const std::size_t block_size = static_cast<std::size_t>(blocks) * 2 * stride_;
  l.bands.resize(templates);
  if (!envelopes) {
    // Per query length the envelopes cost more than the search (2000 templates x 66-D), and
    // queries of unresampled data come in many lengths.
    l.envelopes.clear();
    l.block_envelopes.clear();
    l.group_envelopes.clear();
    l.block_counts.clear();
    for (int t = 0; t < templates; ++t)
      makeSakoeChibaBand(m, length_[t], options_.radius, &l.bands[t]);
    return;
  }
  l.envelopes.resize(env_size * templates);
  l.block_envelopes.resize(block_size * templates);
  // Groups (large models): the per-row union of the members' envelopes, in the row layout
  // while it is gathered.
  const std::size_t row_env_size = static_cast<std::size_t>(m) * 2 * stride_;
  std::vector<double> group_rows(row_env_size * groups_.size());
  std::vector<int> group_of(templates, -1);
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    for (int t : groups_[g]) group_of[t] = static_cast<int>(g);
    for (int i = 0; i < m; ++i) {
      double* lo = group_rows.data() + row_env_size * g + static_cast<std::size_t>(i) * 2 * stride_;
      std::fill(lo, lo + stride_, kInf);
      std::fill(lo + stride_, lo + 2 * stride_, -kInf);
    }
  }
  std::vector<double> grouped;
  for (int t = 0; t < templates; ++t) {
    makeSakoeChibaBand(m, length_[t], options_.radius, &l.bands[t]);
    templateEnvelope(frames_.data() + static_cast<std::size_t>(offset_[t]) * stride_, stride_,
                     l.bands[t], &ws->scratch_);
    if (group_of[t] >= 0) {
      double* u = group_rows.data() + row_env_size * group_of[t];
      for (std::size_t i = 0; i < row_env_size; i += 2 * stride_)
        for (int k = 0; k < stride_; ++k) {
          u[i + k] = std::min(u[i + k], ws->scratch_[i + k]);
          u[i + stride_ + k] = std::max(u[i + stride_ + k], ws->scratch_[i + stride_ + k]);
        }
    }
    groupEnvelope(ws->scratch_.data(), m, stride_, dims_, &grouped);
    std::copy(grouped.begin(), grouped.end(), l.envelopes.begin() + env_size * t);
    // Block envelope: the union of its rows' boxes.
    double* block = l.block_envelopes.data() + block_size * t;
    for (int b = 0; b < blocks; ++b) {
      double* lo = block + static_cast<std::size_t>(b) * 2 * stride_;
      double* hi = lo + stride_;
      std::fill(lo, lo + stride_, kInf);
      std::fill(hi, hi + stride_, -kInf);
      for (int i = b * kOrderBlockRows; i < std::min(m, (b + 1) * kOrderBlockRows); ++i) {
        const double* rl = ws->scratch_.data() + static_cast<std::size_t>(i) * 2 * stride_;
        const double* rh = rl + stride_;
        for (int k = 0; k < stride_; ++k) {
          lo[k] = std::min(lo[k], rl[k]);
          hi[k] = std::max(hi[k], rh[k]);
        }
      }
    }
  }
  l.block_counts.resize(blocks);
  for (int b = 0; b < blocks; ++b)
    l.block_counts[b] = std::min(m, (b + 1) * kOrderBlockRows) - b * kOrderBlockRows;
  l.group_envelopes.resize(env_size * groups_.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    groupEnvelope(group_rows.data() + row_env_size * g, m, stride_, dims_, &grouped);
    std::copy(grouped.begin(), grouped.end(), l.group_envelopes.begin() + env_size * g);
  }
}

DtwPrediction DtwClassifier::predict(const TimeSeries& query, DtwSearch search) const {
  DtwWorkspace ws;
  return predict(query, &ws, search);
}

DtwPrediction DtwClassifier::predict(const TimeSeries& query, DtwWorkspace* ws,
                                     DtwSearch search) const {
  if (!trained()) throw std::logic_error("DTW: predict() before train() or load()");
  if (query.dims != dims_)
    throw std::invalid_argument("DTW predict: query has " + std::to_string(query.dims) +
                                " values per frame, model " + std::to_string(dims_));
  if (query.length() == 0) throw std::invalid_argument("DTW predict: empty query");
  if (query.length() > kMaxFrames)
    throw std::invalid_argument("DTW predict: query longer than 100000 frames");
  if (!query.finite()) throw std::invalid_argument("DTW predict: query has a non-finite value");

  prepareInto(query, &ws->normalised_, &ws->smoothed_);
  const int m = ws->smoothed_.length();
  refreshWorkspace(ws, m);
  // Pad the prepared query into the workspace (capacity reused).
  ws->query_.resize(static_cast<std::size_t>(m) * stride_);
  for (int i = 0; i < m; ++i) {
    double* row = ws->query_.data() + static_cast<std::size_t>(i) * stride_;
    std::copy_n(ws->smoothed_.frame(i), dims_, row);
    std::fill(row + dims_, row + stride_, 0.0);
  }
  const double* q = ws->query_.data();
  const DtwWorkspace::LengthData& l = ws->lengths_[ws->current_];
  const std::size_t env_size = static_cast<std::size_t>(rowGroups(m)) * dims_ * 2 * kDtwGroupRows;
  auto columns = [&](int t) { return columns_.data() + column_offset_[t]; };
  auto screenTemplate = [&](int t) { return screen_columns_.data() + screen_offset_[t]; };
  auto screenNormOffset = [&](int t) { return screen_offset_[t] / dims_; };
  // Asks the memory system for a template the search will visit next, while it works on the
  // current one: the templates (2000 x 66-D x 30 frames: 42 MB) do not stay in the cache
  // between queries, and a visit otherwise starts by waiting for its template.
  auto prefetchTemplate = [&](int t) {
    const char* first = reinterpret_cast<const char*>(screenTemplate(t));
    const std::size_t bytes = sizeof(float) * dims_ * screenStride(length_[t]);
    for (std::size_t b = 0; b < bytes; b += 64) __builtin_prefetch(first + b, 0, 3);
  };

  DtwPrediction p;
  p.class_count = classCount();
  for (int c = 0; c < p.class_count; ++c) {
    p.class_distance[c] = kInf;
    p.class_distance_exact[c] = true;
  }
  double best = kInf;
  int best_t = -1;
  auto consider_exact = [&](int t, double d) {
    ++p.templates_computed;
    const int c = template_labels_[t];
    if (d < p.class_distance[c] || (d == p.class_distance[c] && !p.class_distance_exact[c])) {
      p.class_distance[c] = d;
      p.class_distance_exact[c] = true;
    }
    if (d < best || (d == best && t < best_t)) {
      best = d;
      best_t = t;
    }
  };
  auto consider_bound = [&](int t, double bound) {
    const int c = template_labels_[t];
    if (bound < p.class_distance[c]) {
      p.class_distance[c] = bound;
      p.class_distance_exact[c] = false;
    }
  };

  // One template of the pruned search: its LB_Keogh, then the DP, abandoned when it cannot win.
  // One template of the pruned search. Large models: the DTW bound on the mean-difference
  // projection, then the DP, abandoned when a row proves it cannot win (dtw_distance.h). Else,
  // and where the means coincide: LB_Keogh, then the DP abandoned on LB_Keogh's suffix sums.
  auto visit = [&](int t) {
    const double scale = scaleFor(m, t);
    const int ld = columnStride(length_[t]);
    if (!means_.empty()) {
      // The projection bound's direction: the mean difference, a shift between query and
      // template (people hold their hands at different places), which LB_Keogh's wide
      // envelopes do not see. On the benchmark's data LB_Keogh of a member of a group that was
      // not skipped pruned nothing and cost as much as this bound. Where the means coincide
      // (centred samples) there is no direction, and the screen abandons on its rows' minima:
      // on the benchmark's centre_extent case that was 20 % faster than projecting on the
      // difference of the first halves' means (which ruled out too few to pay for itself).
      const double norm_sum = ws->query_norm_max_ + norm_max_[t];
      const bool screen = norm_sum < kScreenMaxNorm;
      double* u = ws->direction_.data();
      const double* mt = means_.data() + static_cast<std::size_t>(t) * stride_;
      double norm = 0.0;
      for (int k = 0; k < stride_; ++k) {
        u[k] = ws->query_mean_[k] - mt[k];
        norm += u[k] * u[k];
      }
      norm = std::sqrt(norm);
      const bool have_direction = norm > kMinShift * norm_sum;
      if (have_direction)
        for (int k = 0; k < stride_; ++k) u[k] /= norm;
      if (screen || have_direction) {
        const double* after = nullptr;
        if (have_direction) {
          double lb;
          const double margin = kProjectionMargin * norm_sum;
          if (screen) {
            ws->projections_.resize(static_cast<std::size_t>(m) + length_[t]);
            double* alpha = ws->projections_.data();
            double* beta = alpha + m;
            screenProject(ws->screen_query_columns_.data(), m, screenTemplate(t), length_[t], dims_,
                          u, alpha, beta);
            lb = projectedDtwBoundsFrom(alpha, beta, l.bands[t],
                                        margin + (dims_ + 4) * kFloatRoundoff * norm_sum, nullptr,
                                        &ws->cell_after_, &ws->scratch_);
          } else {
            lb = projectedDtwBounds(ws->query_groups_.data(), columns(t), ld, dims_, l.bands[t], u,
                                    margin, nullptr, &ws->cell_after_, &ws->scratch_);
          }
          if (provablyWorse(lb, best, scale)) {
            ++p.templates_pruned;
            consider_bound(t, lb / scale);
            return;
          }
          after = ws->cell_after_.data();
        }
        double bound = 0.0;
        if (screen) {
          // The single-precision screen (dtw_screen.h) rules out most of what is left; only
          // what it cannot rule out gets the exact DP.
          const double sb =
              screenDtw(ws->screen_query_.data(), ws->screen_query_norms_.data(), screenTemplate(t),
                        screen_norms_.data() + screenNormOffset(t), screenStride(length_[t]), dims_,
                        l.bands[t], after, best, scale, &ws->screen_, &bound);
          if (sb == kInf || provablyWorse(sb, best, scale)) {
            ++p.templates_abandoned;
            consider_bound(t, (sb == kInf ? bound : sb) / scale);
            return;
          }
        }
        const double raw =
            after ? dtwDistanceColumnsAbandoningCells(q, stride_, columns(t), ld, dims_, l.bands[t],
                                                      after, best, scale, &ws->rows_, &bound)
                  : dtwDistanceColumnsAbandoning(q, stride_, columns(t), ld, dims_, l.bands[t],
                                                 nullptr, best, scale, &ws->rows_, &bound);
        if (raw == kInf) {
          ++p.templates_abandoned;
          consider_bound(t, bound / scale);
          return;
        }
        consider_exact(t, raw / scale);
        return;
      }
    }
    if (l.envelopes.empty()) {
      // Embedded models keep no envelopes (refreshWorkspace()): the DP alone, abandoned on its
      // rows' minima (frames beyond the float screens' range only).
      double bound = 0.0;
      const double raw = dtwDistanceColumnsAbandoning(q, stride_, columns(t), ld, dims_, l.bands[t],
                                                      nullptr, best, scale, &ws->rows_, &bound);
      if (raw == kInf) {
        ++p.templates_abandoned;
        consider_bound(t, bound / scale);
        return;
      }
      consider_exact(t, raw / scale);
      return;
    }
    const double lb =
        lowerBoundKeoghGroups(ws->query_groups_.data(), l.envelopes.data() + env_size * t, dims_, m,
                              best, scale, ws->row_bounds_.data());
    if (provablyWorse(lb, best, scale)) {
      ++p.templates_pruned;
      consider_bound(t, lb / scale);
      return;
    }
    double* suffix = ws->suffix_bounds_.data();
    suffix[m] = 0.0;
    for (int i = m - 1; i >= 0; --i) suffix[i] = suffix[i + 1] + ws->row_bounds_[i];
    double bound = 0.0;
    const double raw = dtwDistanceColumnsAbandoning(q, stride_, columns(t), ld, dims_, l.bands[t],
                                                    suffix, best, scale, &ws->rows_, &bound);
    if (raw == kInf) {
      ++p.templates_abandoned;
      consider_bound(t, bound / scale);
      return;
    }
    consider_exact(t, raw / scale);
  };

  // One lane block of the large search (dtw_screen.h: 16 templates' screens at once): the
  // screen, then the exact DP of what it could not rule out, lowest screen bound first.
  auto visitBlock = [&](int b, int next) {
    const LaneBlock& block = lane_blocks_[b];
    const DtwBand* bands[kScreenLanes] = {};
    double scales[kScreenLanes], lb[kScreenLanes], at_abandon[kScreenLanes];
    for (int lane = 0; lane < block.count; ++lane) {
      const int t = block.members[lane];
      scales[lane] = scaleFor(m, t);
      if (ws->query_norm_max_ + norm_max_[t] < kScreenMaxNorm)
        bands[lane] = &l.bands[t];
      else
        visit(t);  // beyond float's range: the exact path alone
    }
    for (int lane = block.count; lane < kScreenLanes; ++lane) scales[lane] = 1.0;
    screenDtwLanes(ws->screen_query_.data(), ws->screen_query_norms_.data(),
                   lane_values_.data() + block.values, lane_norms_.data() + block.norms, dims_,
                   bands, best, scales, &ws->lanes_, lb, at_abandon,
                   next >= 0 ? lane_values_.data() + lane_blocks_[next].values : nullptr,
                   next >= 0 ? sizeof(float) * lane_blocks_[next].bytes : 0);
    int survivors = 0;
    std::pair<double, int> order[kScreenLanes];
    for (int lane = 0; lane < block.count; ++lane) {
      if (!bands[lane]) continue;
      const int t = block.members[lane];
      if (lb[lane] == kInf) {
        ++p.templates_abandoned;
        consider_bound(t, at_abandon[lane] / scales[lane]);
      } else {
        order[survivors++] = {lb[lane] / scales[lane], lane};
      }
    }
    std::sort(order, order + survivors);
    for (int k = 0; k < survivors; ++k) {
      const int lane = order[k].second, t = block.members[lane];
      if (provablyWorse(lb[lane], best, scales[lane])) {
        ++p.templates_abandoned;
        consider_bound(t, lb[lane] / scales[lane]);
        continue;
      }
      double bound = 0.0;
      const double raw =
          dtwDistanceColumnsAbandoning(q, stride_, columns(t), columnStride(length_[t]), dims_,
                                       l.bands[t], nullptr, best, scales[lane], &ws->rows_, &bound);
      if (raw == kInf) {
        ++p.templates_abandoned;
        consider_bound(t, std::max(bound, lb[lane]) / scales[lane]);
        continue;
      }
      consider_exact(t, raw / scales[lane]);
    }
  };

  // One lane block of embedded templates (dtw_embedding.h): the screen of their embeddings,
  // whose bounds, less the embeddings' rounding margin, are bounds of the templates' DTW; what
  // it cannot rule out goes on to visit(), lowest bound first.
  double embed_pad = 0.0;  // bounds the embedded frames' norms with the frames' (float range)
  if (!embedding_.empty()) {
    for (double v : embedding_.mean) embed_pad += v * v;
    embed_pad = 2.0 * (std::sqrt(embed_pad) + std::fabs(embedding_.residual_offset));
  }
  // The query's embedded envelope for templates of `length` frames (band: theirs): per column j,
  // the box of the query rows whose window holds j, in floats (screenKeoghLanes()).
  auto keoghEnvelope = [&](int length, const DtwBand& band) -> const std::vector<float>& {
    for (const auto& [n, envelope] : ws->keogh_envelopes_)
      if (n == length) return envelope;
    const int w = embedding_.width();
    ws->keogh_envelopes_.emplace_back(length,
                                      std::vector<float>(static_cast<std::size_t>(length) * 2 * w));
    std::vector<float>& out = ws->keogh_envelopes_.back().second;
    std::vector<double> lo(static_cast<std::size_t>(length) * w, kInf),
        hi(static_cast<std::size_t>(length) * w, -kInf);
    for (int i = 0; i < m; ++i) {
      const double* e = ws->embedded_.data() + static_cast<std::size_t>(i) * w;
      for (int j = band.lo[i]; j <= band.hi[i]; ++j)
        for (int k = 0; k < w; ++k) {
          lo[static_cast<std::size_t>(j) * w + k] =
              std::min(lo[static_cast<std::size_t>(j) * w + k], e[k]);
          hi[static_cast<std::size_t>(j) * w + k] =
              std::max(hi[static_cast<std::size_t>(j) * w + k], e[k]);
        }
    }
    for (int j = 0; j < length; ++j)
      for (int k = 0; k < w; ++k) {
        out[static_cast<std::size_t>(j) * 2 * w + k] =
            static_cast<float>(lo[static_cast<std::size_t>(j) * w + k]);
        out[static_cast<std::size_t>(j) * 2 * w + w + k] =
            static_cast<float>(hi[static_cast<std::size_t>(j) * w + k]);
      }
    return out;
  };
  // Per lane of an embedded block: its scale, and whether the float screens may take it
  // (else bands[lane] stays nullptr) with the embeddings' rounding margin of the DTW total
  // (every path has fewer than m + n cells, each within both frames' margins).
  auto laneSetUp = [&](const LaneBlock& block, const DtwBand** bands, double* scales,
                       double* slack) {
    for (int lane = 0; lane < kScreenLanes; ++lane) {
      bands[lane] = nullptr;
      scales[lane] = 1.0;
      slack[lane] = 0.0;
    }
    for (int lane = 0; lane < block.count; ++lane) {
      const int t = block.members[lane];
      scales[lane] = scaleFor(m, t);
      if (2.0 * (ws->query_norm_max_ + norm_max_[t]) + embed_pad < kScreenMaxNorm) {
        bands[lane] = &l.bands[t];
        slack[lane] = static_cast<double>(m + length_[t]) * (ws->embed_error_ + embed_error_[t]);
      }
    }
  };
  // LB_Keogh of an embedded block's lanes (screenKeoghLanes()), less their slack: out[lane].
  auto embedBlockKeogh = [&](int b, double* out) {
    const LaneBlock& block = embed_blocks_[b];
    const DtwBand* bands[kScreenLanes];
    double scales[kScreenLanes], slack[kScreenLanes];
    laneSetUp(block, bands, scales, slack);
    for (int lane = 0; lane < kScreenLanes; ++lane) out[lane] = 0.0;
    // Lanes without a bound (beyond float's range) keep no terms: never packed.
    float margin[kScreenLanes] = {};
    const double width_factor = 2.0 * std::sqrt(static_cast<double>(embedding_.width()));
    for (int lane = 0; lane < block.count; ++lane)
      if (bands[lane])
        margin[lane] =
            static_cast<float>(4.0 * kFloatRoundoff *
                               (embed_norm_[block.members[lane]] + width_factor * ws->embed_norm_));
    // One kernel call per length in the block (blocks are made by length: most have one): the
    // lanes of one length share one band, so one envelope; the other lanes' sums are not used.
    bool done[kScreenLanes] = {};
    for (int first = 0; first < block.count; ++first) {
      if (!bands[first] || done[first]) continue;
      const int length = length_[block.members[first]];
      const std::vector<float>& envelope = keoghEnvelope(length, *bands[first]);
      double keogh[kScreenLanes];
      // The lanes' column terms, for the suffix bounds of their screen (flushPack()): straight
      // into the block's where it has one length, else each lane's own from the kernel's.
      bool one_length = true;
      for (int lane = 0; lane < block.count; ++lane)
        one_length = one_length && length_[block.members[lane]] == length;
      float* terms = ws->block_terms_.data() + block.norms;
      ws->keogh_terms_.resize(static_cast<std::size_t>(length) * kScreenLanes);
      screenKeoghLanes(envelope.data(), embed_values_.data() + block.values, embedding_.width(),
                       length, margin, keogh, one_length ? terms : ws->keogh_terms_.data());
      for (int lane = first; lane < block.count; ++lane)
        if (bands[lane] && !done[lane] && length_[block.members[lane]] == length) {
          out[lane] = keogh[lane] - slack[lane];
          done[lane] = true;
          for (int j = 0; j < length && !one_length; ++j)
            terms[static_cast<std::size_t>(j) * kScreenLanes + lane] =
                ws->keogh_terms_[static_cast<std::size_t>(j) * kScreenLanes + lane];
        }
    }
  };
  // One lane block of embedded templates (dtw_embedding.h): the lanes its LB_Keogh (keogh, of
  // embedBlockKeogh()) cannot rule out get the screen of their embeddings, whose bounds, less
  // the embeddings' rounding margin, are bounds of the templates' DTW; what that cannot rule
  // out goes on to visit(), lowest bound first.
  // The embedded lanes that LB_Keogh leaves are packed, from whatever blocks they come from,
  // into full blocks of kScreenLanes (ws->pack_*): a block's screen costs as much for one live
  // lane as for 16. flushPack() screens the pack: the lane screen of the embedded series, whose
  // bounds, less the embeddings' rounding margin, are bounds of the templates' DTW; what it
  // cannot rule out goes on to visit(), lowest bound first.
  const int w = embedding_.width();
  int seed = -1;  // the embedded template visited before the others (below)
  auto flushPack = [&]() {
    const int count = ws->pack_count_;
    if (count == 0) return;
    ws->pack_count_ = 0;
    const DtwBand* bands[kScreenLanes] = {};
    double scales[kScreenLanes], slack[kScreenLanes], lb[kScreenLanes], at_abandon[kScreenLanes];
    for (int slot = 0; slot < kScreenLanes; ++slot) {
      scales[slot] = slot < count ? ws->pack_scale_[slot] : 1.0;
      slack[slot] = slot < count ? ws->pack_slack_[slot] : 0.0;
      if (slot < count) bands[slot] = &l.bands[ws->pack_members_[slot]];
    }
    screenDtwLanes(ws->embed_query_.data(), ws->embed_query_norms_.data(), ws->pack_values_.data(),
                   ws->pack_norms_.data(), w, bands, best, scales, &ws->lanes_, lb, at_abandon,
                   nullptr, 0, slack, ws->pack_suffix_.data());
    int survivors = 0;
    std::pair<double, int> order[kScreenLanes];
    for (int slot = 0; slot < count; ++slot) {
      const int t = ws->pack_members_[slot];
      if (lb[slot] == kInf) {
        ++p.templates_pruned;
        consider_bound(t, std::max(0.0, at_abandon[slot]) / scales[slot]);
      } else {
        order[survivors++] = {lb[slot] / scales[slot], slot};
      }
    }
    std::sort(order, order + survivors);
    for (int k = 0; k < survivors; ++k) {
      const int slot = order[k].second, t = ws->pack_members_[slot];
      if (provablyWorse(lb[slot], best, scales[slot])) {
        ++p.templates_pruned;
        consider_bound(t, std::max(0.0, lb[slot]) / scales[slot]);
        continue;
      }
      if (k + 1 < survivors) prefetchTemplate(ws->pack_members_[order[k + 1].second]);
      visit(t);
    }
  };
  // One lane block of embedded templates (dtw_embedding.h): each lane its LB_Keogh (keogh, of
  // embedBlockKeogh()) cannot rule out goes to the pack, with the suffix sums of its LB_Keogh
  // column terms (screenDtwLanes()), moved a vector of 16 lanes at a time (screenMoveLanes():
  // one lane at a time, the strided copies cost more than the pack's screen).
  auto visitEmbedBlock = [&](int b, const double* keogh) {
    const LaneBlock& block = embed_blocks_[b];
    const DtwBand* bands[kScreenLanes];
    double scales[kScreenLanes], slack[kScreenLanes];
    laneSetUp(block, bands, scales, slack);
    const std::size_t frames = block.bytes / (static_cast<std::size_t>(w) * kScreenLanes);
    int from[kScreenLanes];
    int moving = 0;
    bool suffix_done = false;
    auto move = [&]() {
      if (moving == 0) return;
      if (!suffix_done) {
        // Per lane, the sums from j of its column terms (0 from its length on: the terms are).
        const float* terms = ws->block_terms_.data() + block.norms;
        ws->block_suffix_.resize((frames + 1) * kScreenLanes);
        float* suffix = ws->block_suffix_.data();
        std::fill(suffix + frames * kScreenLanes, suffix + (frames + 1) * kScreenLanes, 0.0f);
        for (std::size_t j = frames; j-- > 0;)
          for (int lane = 0; lane < kScreenLanes; ++lane)
            suffix[j * kScreenLanes + lane] =
                suffix[(j + 1) * kScreenLanes + lane] + terms[j * kScreenLanes + lane];
        suffix_done = true;
      }
      screenMoveLanes(embed_values_.data() + block.values, ws->pack_values_.data(), frames * w,
                      from);
      screenMoveLanes(embed_norms_.data() + block.norms, ws->pack_norms_.data(), frames, from);
      screenMoveLanes(ws->block_suffix_.data(), ws->pack_suffix_.data(), frames + 1, from);
      moving = 0;
      if (ws->pack_count_ == kScreenLanes) flushPack();
    };
    std::fill(from, from + kScreenLanes, -1);
    for (int lane = 0; lane < block.count; ++lane) {
      const int t = block.members[lane];
      if (t == seed) continue;  // visited first
      if (!bands[lane]) {
        visit(t);  // beyond float's range: the exact path alone
        continue;
      }
      if (provablyWorse(keogh[lane], best, scales[lane])) {
        ++p.templates_pruned;
        consider_bound(t, std::max(0.0, keogh[lane]) / scales[lane]);
        continue;
      }
      // Into the next free slot (the pack's other values stay finite).
      const int slot = ws->pack_count_++;
      ws->pack_members_[slot] = t;
      ws->pack_scale_[slot] = scales[lane];
      ws->pack_slack_[slot] = slack[lane];
      from[slot] = lane;
      ++moving;
      if (ws->pack_count_ == kScreenLanes) {
        move();
        std::fill(from, from + kScreenLanes, -1);
      }
    }
    move();
  };

  const int templates = templateCount();
  if (search == DtwSearch::kPruned && !groups_.empty()) {
    groupRows(q, m, stride_, dims_, &ws->query_groups_);
    ws->query_mean_.assign(stride_, 0.0);
    for (int i = 0; i < m; ++i)
      for (int k = 0; k < dims_; ++k)
        ws->query_mean_[k] += q[static_cast<std::size_t>(i) * stride_ + k];
    for (int k = 0; k < dims_; ++k) ws->query_mean_[k] /= m;
    ws->query_half_mean_.resize(stride_);
    halfMean(q, m, ws->query_half_mean_.data());
    screenRows(q, m, stride_, dims_, &ws->screen_query_, &ws->screen_query_norms_);
    screenColumns(q, m, stride_, dims_, &ws->screen_query_columns_, &ws->scratch_f_);
    ws->direction_.assign(stride_, 0.0);
    ws->query_norm_max_ = 0.0;
    for (int i = 0; i < m; ++i)
      ws->query_norm_max_ = std::max(ws->query_norm_max_,
                                     frameNorm(q + static_cast<std::size_t>(i) * stride_, stride_));
    if (!embedding_.empty()) {
      ws->embed_error_ = embedFrames(embedding_, q, m, stride_, &ws->embedded_);
      ws->embed_norm_ = maxRowNorm(ws->embedded_, embedding_.width());
      ws->keogh_envelopes_.clear();
      screenRows(ws->embedded_.data(), m, embedding_.width(), embedding_.width(), &ws->embed_query_,
                 &ws->embed_query_norms_);
    }
    // Groups nearest (query mean to the box of the members' means) first: an ordering only,
    // cheap (one box per group) where the groups' LB_Keogh, which used to order them, reads
    // every row's envelope. Each group's LB_Keogh then stops as soon as it proves the group
    // cannot win (at its members' largest scale), mostly after the first rows.
    const std::size_t groups = groups_.size();
    ws->group_order_.resize(groups);
    for (std::size_t g = 0; g < groups; ++g) {
      const double* box = group_mean_boxes_.data() + g * 2 * stride_;
      ws->group_order_[g] = {boxDistance(ws->query_mean_.data(), box, box + stride_, stride_),
                             static_cast<int>(g)};
    }
    std::sort(ws->group_order_.begin(), ws->group_order_.end());
    // A group's LB_Keogh (66-D, on the union of its members' envelopes) against the best so
    // far; true, with every member pruned, where it rules out every member.
    auto skipGroup = [&](int g) {
      double max_scale = 0.0;
      for (int t : groups_[g]) max_scale = std::max(max_scale, scaleFor(m, t));
      const double lb =
          lowerBoundKeoghGroups(ws->query_groups_.data(), l.group_envelopes.data() + env_size * g,
                                dims_, m, best, max_scale, ws->row_bounds_.data());
      bool all_worse = true;
      for (int t : groups_[g]) all_worse = all_worse && provablyWorse(lb, best, scaleFor(m, t));
      if (!all_worse) return false;
      for (int t : groups_[g]) {
        ++p.templates_pruned;
        consider_bound(t, lb / scaleFor(m, t));
      }
      return true;
    };
    if (!embed_blocks_.empty()) {
      // Embedded models. Every block's LB_Keogh of the embeddings (cheap), then the blocks in
      // the order of their lowest lane bound (the nearest templates first: a tight best early),
      // each pruned by its bounds against the best so far. Centred samples not group by group:
      // after centre_extent every mean is zero, so the groups' order key is no order, and the
      // first group searched whole (for a best to skip the others by) was a random class; the
      // groups' 66-D LB_Keogh then skipped ~1 template in 1000 on bench_dtw's skeleton case.
      // Samples that are not centred keep the group order and skip (on bench_dtw's low-rank
      // case without them the search was ~25 % slower).
      const int blocks = static_cast<int>(embed_blocks_.size());
      ws->block_keogh_.resize(static_cast<std::size_t>(blocks) * kScreenLanes);
      ws->pack_count_ = 0;
      std::size_t pack_size = 0;
      for (const LaneBlock& block : embed_blocks_) pack_size = std::max(pack_size, block.bytes);
      if (ws->pack_values_.size() < pack_size) {
        ws->pack_values_.assign(pack_size, 0.0f);
        ws->pack_norms_.assign(pack_size / w, 0.0f);
        ws->pack_suffix_.assign(pack_size / w + kScreenLanes, 0.0f);
      }
      ws->block_terms_.resize(embed_norms_.size(), 0.0f);
      ws->block_order_.clear();
      if (!group_embed_blocks_.empty()) {
        // Samples that are not centred: the nearest group (by the key above) is searched
        // first, for a best to bound the others by; then each other group's LB_Keogh, and the
        // blocks of the groups it does not rule out, in the order of their lowest lane bound.
        auto visitInOrder = [&]() {
          std::sort(ws->block_order_.begin(), ws->block_order_.end());
          for (const auto& [key, b] : ws->block_order_) {
            (void)key;
            visitEmbedBlock(b,
                            ws->block_keogh_.data() + static_cast<std::size_t>(b) * kScreenLanes);
          }
          flushPack();
          ws->block_order_.clear();
        };
        for (std::size_t gi = 0; gi < ws->group_order_.size(); ++gi) {
          const int g = ws->group_order_[gi].second;
          if (gi > 0 && skipGroup(g)) continue;
          for (int b : group_embed_blocks_[g]) {
            double* keogh = ws->block_keogh_.data() + static_cast<std::size_t>(b) * kScreenLanes;
            embedBlockKeogh(b, keogh);
            double key = kInf;
            for (int lane = 0; lane < embed_blocks_[b].count; ++lane)
              key = std::min(key, keogh[lane] / scaleFor(m, embed_blocks_[b].members[lane]));
            ws->block_order_.emplace_back(key, b);
          }
          if (gi == 0) visitInOrder();
        }
      }
      for (int b = 0; b < blocks && group_embed_blocks_.empty(); ++b) {
        double* keogh = ws->block_keogh_.data() + static_cast<std::size_t>(b) * kScreenLanes;
        embedBlockKeogh(b, keogh);
        double key = kInf;
        for (int lane = 0; lane < embed_blocks_[b].count; ++lane)
          key = std::min(key, keogh[lane] / scaleFor(m, embed_blocks_[b].members[lane]));
        ws->block_order_.emplace_back(key, b);
      }
      std::sort(ws->block_order_.begin(), ws->block_order_.end());
      // The template of the least bound first, alone: a finite best before the first pack is
      // screened (else its 16 lanes all run to the end and all go on to visit()).
      if (!ws->block_order_.empty()) {
        const int b = ws->block_order_.front().second;
        const double* keogh = ws->block_keogh_.data() + static_cast<std::size_t>(b) * kScreenLanes;
        int lane = 0;
        for (int k = 1; k < embed_blocks_[b].count; ++k)
          if (keogh[k] / scaleFor(m, embed_blocks_[b].members[k]) <
              keogh[lane] / scaleFor(m, embed_blocks_[b].members[lane]))
            lane = k;
        seed = embed_blocks_[b].members[lane];
        visit(seed);
      }
      const std::size_t order = ws->block_order_.size();
      for (std::size_t k = 0; k < order; ++k) {
        // The next block's values asked for ahead where some lane of it may go to the pack
        // (they left the cache while every block's LB_Keogh was computed).
        if (k + 1 < order && ws->block_order_[k + 1].first < best) {
          const LaneBlock& next = embed_blocks_[ws->block_order_[k + 1].second];
          const char* first = reinterpret_cast<const char*>(embed_values_.data() + next.values);
          for (std::size_t b = 0; b < sizeof(float) * next.bytes; b += 64)
            __builtin_prefetch(first + b, 0, 3);
        }
        const int b = ws->block_order_[k].second;
        visitEmbedBlock(b, ws->block_keogh_.data() + static_cast<std::size_t>(b) * kScreenLanes);
      }
      flushPack();
      ws->group_order_.clear();  // searched
    }
    for (const auto& [key, g] : ws->group_order_) {
      (void)key;
      const std::vector<int>& members = groups_[g];
      // Skipped whole only if the bound beats `best` at every member's scale.
      if (skipGroup(g)) continue;
      // Members nearest mean frame first (an ordering only).
      ws->order_.resize(members.size());
      for (std::size_t k = 0; k < members.size(); ++k) {
        const double* a = means_.data() + static_cast<std::size_t>(members[k]) * stride_;
        const double* h = half_means_.data() + static_cast<std::size_t>(members[k]) * stride_;
        ws->order_[k] = {frameDistance(a, ws->query_mean_.data(), stride_) +
                             frameDistance(h, ws->query_half_mean_.data(), stride_),
                         members[k]};
      }
      // Lane blocks for centred samples (no projection direction: every template then needs
      // most of its DP, and 16 at once cost least); else one template at a time, each
      // abandoned at its own row by the projection bound (on bench_dtw's data with offsets,
      // blocks ran ~15 % slower: a block stops only when all 16 lanes have given up).
      if (group_blocks_.empty()) {
        std::sort(ws->order_.begin(), ws->order_.end());
        for (std::size_t k = 0; k < ws->order_.size(); ++k) {
          if (k + 1 < ws->order_.size()) prefetchTemplate(ws->order_[k + 1].second);
          visit(ws->order_[k].second);
        }
        continue;
      }
      // Lane blocks nearest first (their nearest member's key).
      ws->keys_.resize(templates);
      for (const auto& [key, t] : ws->order_) ws->keys_[t] = key;
      ws->block_order_.clear();
      for (int b : group_blocks_[g]) {
        double key = kInf;
        for (int lane = 0; lane < lane_blocks_[b].count; ++lane)
          key = std::min(key, ws->keys_[lane_blocks_[b].members[lane]]);
        ws->block_order_.emplace_back(key, b);
      }
      std::sort(ws->block_order_.begin(), ws->block_order_.end());
      for (std::size_t k = 0; k < ws->block_order_.size(); ++k)
        visitBlock(ws->block_order_[k].second,
                   k + 1 < ws->block_order_.size() ? ws->block_order_[k + 1].second : -1);
    }
  } else if (search == DtwSearch::kExhaustive) {
    for (int t = 0; t < templates; ++t) {
      const double raw = dtwDistanceColumns(q, stride_, columns(t), columnStride(length_[t]), dims_,
                                            l.bands[t], &ws->rows_);
      consider_exact(t, raw / scaleFor(m, t));
    }
  } else {
    // Ordering key: per block of rows, |rows| x distance of the rows' mean to the union of
    // their boxes. By convexity of the distance to a box it is a lower bound in exact
    // arithmetic; it only orders the search, so rounding cannot affect any result.
    const int blocks = (m + kOrderBlockRows - 1) / kOrderBlockRows;
    for (int b = 0; b < blocks; ++b) {
      double* mean = ws->block_means_.data() + static_cast<std::size_t>(b) * stride_;
      std::fill(mean, mean + stride_, 0.0);
      const int first = b * kOrderBlockRows, last = std::min(m, first + kOrderBlockRows);
      for (int i = first; i < last; ++i)
        for (int k = 0; k < stride_; ++k) mean[k] += q[static_cast<std::size_t>(i) * stride_ + k];
      for (int k = 0; k < stride_; ++k) mean[k] /= (last - first);
    }
    const std::size_t block_size = static_cast<std::size_t>(blocks) * 2 * stride_;
    for (int t = 0; t < templates; ++t) {
      const double key =
          blockBoundKey(ws->block_means_.data(), l.block_envelopes.data() + block_size * t,
                        l.block_counts.data(), blocks, stride_);
      ws->order_[t] = {key / scaleFor(m, t), t};
    }
    // Only the head of the order matters: once the nearest templates have set `best`, the
    // rest are pruned by their bounds in any order. Sorting all of them cost more (branch
    // mispredictions on random keys) than the bound computations it could save.
    const auto head = ws->order_.begin() + std::min<std::size_t>(ws->order_.size(), kOrderedHead);
    std::nth_element(ws->order_.begin(), head, ws->order_.end());
    std::sort(ws->order_.begin(), head);

    groupRows(q, m, stride_, dims_, &ws->query_groups_);
    for (const auto& [key, t] : ws->order_) {
      (void)key;
      visit(t);
    }
  }

  p.label = template_labels_[best_t];
  p.distance = best;
  p.threshold = thresholds_[p.label];
  p.confidence = confidenceOf(best, p.threshold);
  p.rejected = options_.null_rejection && best > p.threshold;
  return p;
}

// ---------------------------------------------------------------------------------------------
// Model file

void DtwClassifier::save(const std::string& path) const {
  if (!trained()) throw std::logic_error("DTW: save() before train()");
  ModelFileWriter w(
      {"sign_hand dynamic gesture model: N-dimensional DTW (thesis 5.4.2)",
       "templates are stored as matched: normalised, then smoothed (block-averaged)"});
  writeModelHeader(w, {kType, feature_name_, dims_, "", class_names_});
  w.beginSection("dtw");
  w.addNumber("radius", options_.radius);
  w.addInteger("smoothing_factor", options_.smoothing_factor);
  w.add("normalisation", seriesNormalisationName(options_.normalisation));
  w.addInteger("resample", options_.resample_length);
  w.add("templates", dtwTemplateSelectionName(options_.templates));
  w.add("cost_scale", dtwCostScaleName(options_.cost_scale));
  w.beginSection("rejection");
  w.addInteger("enabled", options_.null_rejection ? 1 : 0);
  w.addNumber("gamma", options_.rejection_gamma);
  if (!class_gamma_.empty()) w.addNumbers("class_gamma", class_gamma_);
  w.addNumbers("mean_distance", class_mu_);
  w.addNumbers("distance_deviation", class_sigma_);
  w.addNumbers("threshold", thresholds_);
  writeRejectionCalibration(w, rejection_calibration_);
  w.beginSection("templates");
  w.addInteger("count", templateCount());
  for (int t = 0; t < templateCount(); ++t) {
    w.beginSection("template_" + std::to_string(t));
    w.add("class", class_names_[template_labels_[t]]);
    w.addInteger("source_sample", template_sources_[t]);
    w.addInteger("length", length_[t]);
    w.addNumbers("frames", templateSeries(t).data);
  }
  w.write(path);
}

DtwClassifier DtwClassifier::load(const std::string& path, const ModelExpectation& expect) {
  return load(ModelFileReader::read(path, {}), expect);
}

DtwClassifier DtwClassifier::load(const ModelFileReader& file, const ModelExpectation& expect) {
  ModelHeaderLimits limits;
  limits.max_dimension = kMaxDimension;
  limits.max_classes = kMaxGestureClasses;
  const ModelHeader header = readModelHeader(file, kType, limits, expect);
  const std::string& feature_name = header.feature_name;
  const int dims = header.feature_dimension;
  const std::vector<std::string>& names = header.class_names;
  const int count = static_cast<int>(names.size());

  const ModelSection& dtw = file.section("dtw");
  DtwOptions options;
  options.radius = dtw.number("radius");
  if (!(options.radius >= 0.0 && options.radius <= 1.0))
    dtw.fail(dtw.entry("radius").line, "radius must be within [0, 1]");
  options.smoothing_factor = static_cast<int>(dtw.integer("smoothing_factor", 1, 1000));
  try {
    options.normalisation = parseSeriesNormalisation(dtw.word("normalisation"));
  } catch (const std::invalid_argument& e) {
    dtw.fail(dtw.entry("normalisation").line, e.what());
  }
  // Files written before resampling existed have no key: no resampling.
  if (dtw.has("resample")) {
    options.resample_length = static_cast<int>(dtw.integer("resample", 0, kMaxFrames));
    if (options.resample_length == 1)
      dtw.fail(dtw.entry("resample").line, "resample must be 0 (off) or at least 2 frames");
  }
  const std::string selection = dtw.word("templates");
  if (selection == dtwTemplateSelectionName(DtwTemplateSelection::kClassMedoid))
    options.templates = DtwTemplateSelection::kClassMedoid;
  else if (selection == dtwTemplateSelectionName(DtwTemplateSelection::kAllSamples))
    options.templates = DtwTemplateSelection::kAllSamples;
  else
    dtw.fail(dtw.entry("templates").line, "unknown template selection '" + selection + "'");
  const std::string scale = dtw.word("cost_scale");
  if (scale == dtwCostScaleName(DtwCostScale::kTotal))
    options.cost_scale = DtwCostScale::kTotal;
  else if (scale == dtwCostScaleName(DtwCostScale::kTotalOverLengths))
    options.cost_scale = DtwCostScale::kTotalOverLengths;
  else
    dtw.fail(dtw.entry("cost_scale").line, "unknown cost scale '" + scale + "'");

  const ModelSection& rejection = file.section("rejection");
  options.null_rejection = rejection.integer("enabled", 0, 1) != 0;
  options.rejection_gamma = rejection.number("gamma");
  const std::vector<double> mu = rejection.numbers("mean_distance", count);
  const std::vector<double> sigma = rejection.numbers("distance_deviation", count);
  const std::vector<double> threshold = rejection.numbers("threshold", count);
  // Per-class coefficients (calibrated on spotted windows, eval/spotting_calibration.h);
  // files without the key use `gamma` for every class.
  std::vector<double> class_gamma;
  if (rejection.has("class_gamma")) {
    class_gamma = rejection.numbers("class_gamma", count);
    for (double g : class_gamma)
      if (!std::isfinite(g))
        rejection.fail(rejection.entry("class_gamma").line, "class_gamma must be finite");
  }
  for (int c = 0; c < count; ++c) {
    if (mu[c] < 0.0 || sigma[c] < 0.0)
      rejection.fail(rejection.entry("mean_distance").line,
                     "distances and deviations must be non-negative");
    const double gamma = class_gamma.empty() ? options.rejection_gamma : class_gamma[c];
    const double expected = std::max(0.0, mu[c] + gamma * sigma[c]);
    if (std::fabs(threshold[c] - expected) > 1e-9 * std::max(1.0, std::fabs(expected)))
      rejection.fail(rejection.entry("threshold").line,
                     "threshold of class '" + names[c] + "' is not mean + gamma * deviation");
  }

  const ModelSection& templates = file.section("templates");
  const int template_count = static_cast<int>(templates.integer("count", count, 1000000));
  std::vector<TimeSeries> series;
  std::vector<int> labels, sources;
  std::vector<int> per_class(count, 0);
  for (int t = 0; t < template_count; ++t) {
    const ModelSection& s = file.section("template_" + std::to_string(t));
    const std::string cls = s.word("class");
    const auto it = std::find(names.begin(), names.end(), cls);
    if (it == names.end()) s.fail(s.entry("class").line, "unknown class '" + cls + "'");
    const int label = static_cast<int>(it - names.begin());
    const int source = static_cast<int>(s.integer("source_sample", 0, 1LL << 30));
    const int length = static_cast<int>(s.integer("length", 1, kMaxFrames));
    TimeSeries ts;
    ts.dims = dims;
    ts.data = s.numbers("frames", length * dims);
    series.push_back(std::move(ts));
    labels.push_back(label);
    sources.push_back(source);
    ++per_class[label];
  }
  for (int c = 0; c < count; ++c) {
    if (per_class[c] == 0)
      templates.fail(templates.line(), "class '" + names[c] + "' has no template");
    if (options.templates == DtwTemplateSelection::kClassMedoid && per_class[c] != 1)
      templates.fail(templates.line(),
                     "class_medoid models need exactly one template per class; '" + names[c] +
                         "' has " + std::to_string(per_class[c]));
  }

  DtwClassifier out(options);
  out.class_names_ = names;
  out.feature_name_ = feature_name;
  out.dims_ = dims;
  out.class_mu_ = mu;
  out.class_sigma_ = sigma;
  out.thresholds_ = threshold;
  out.class_gamma_ = class_gamma;
  out.rejection_calibration_ = readRejectionCalibration(file);
  out.adoptTemplates(series, labels, sources);
  return out;
}

}  // namespace sign_hand::core
