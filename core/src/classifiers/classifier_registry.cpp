#include "sign_hand/classifiers/classifier_registry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sign_hand/classify/anbc_classifier.h"
#include "sign_hand/classify/knn_classifier.h"
#include "sign_hand/classify/svm_classifier.h"

namespace sign_hand::core {
namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::unique_ptr<PostureClassifier> posture(AnyClassifier&& c) {
  return std::move(std::get<std::unique_ptr<PostureClassifier>>(c));
}

// The keys every row takes for the self-calibrating rejection (calibrated training lives in
// eval/frr_calibration.h; the factory's make() ignores them).
std::string calibrationKeyOf(const std::string& row) {
  return row == "dtw" ? "gamma" : row == "hmm" ? "threshold" : "reject";
}

void addCalibrationKeys(ClassifierSpec& s) {
  const std::string key = calibrationKeyOf(s.name);  // not through the table: it is being built
  s.keys.push_back({"rejection", std::string(kRejectionCalibrated),
                    oneOf({kRejectionCalibrated, kRejectionThesis}),
                    "calibrated: the rejection threshold (" + key +
                        ") from held-out predictions on the training data (whole subjects held "
                        "out), aiming at target_frr; thesis: the thesis' fixed threshold. A "
                        "value given for " +
                        key + " is used as it is"});
  s.keys.push_back({"target_frr", kDefaultTargetFrr, inRange(0.0, 0.5),
                    "false-reject rate (fraction of known held-out samples) the calibration "
                    "aims at"});
}

// ---- the rows. Defaults are the option structs' (the thesis'/GRT's), never restated here.

ClassifierSpec svmRow() {
  const SvmTrainingOptions d;
  ClassifierSpec s;
  s.name = "svm";
  s.model_type = SvmPostureClassifier::kType;
  s.report_name = "SVM";
  s.kind = ClassifierKind::kPosture;
  s.keys = {
      {"C", d.C, positive(), "soft-margin cost (thesis: 1)"},
      {"kernel", std::string("linear"), oneOf({"linear", "rbf"}),
       "linear (the thesis', folded into w.x+b), or rbf (evaluation only: no model file)"},
      {"gamma", 0.0, nonNegative(), "rbf kernel width; 0: 1/dimension (kernel=rbf only)"},
      {"reject", d.rejection_threshold, inRange(0.0, 1.0),
       "probability below which a prediction is rejected"},
      {"seed", static_cast<int>(d.seed), inRange(0, 0x7fffffff),
       "libsvm's probability cross-validation folds"},
  };
  s.raw_sections = {"libsvm"};
  addCalibrationKeys(s);
  return s;
}

ClassifierSpec knnRow() {
  const KnnOptions d;
  ClassifierSpec s;
  s.name = "knn";
  s.model_type = KnnClassifier::kType;
  s.report_name = "k-NN";
  s.kind = ClassifierKind::kPosture;
  s.keys = {
      {"k", d.k, inRange(1, kKnnMaxK), "neighbours that vote"},
      {"scaling", d.scaling, {}, "scale features to [-1, 1] first"},
      {"null_rejection", d.null_rejection, {}, "reject beyond mu + null_coeff sigma"},
      {"null_coeff", d.null_coeff, nonNegative(), "the null-rejection coefficient"},
      {"reject", d.rejection_threshold, inRange(0.0, 1.0),
       "vote fraction below which a prediction is rejected"},
  };
  s.raw_sections = {"rows"};
  addCalibrationKeys(s);
  return s;
}

ClassifierSpec anbcRow() {
  const AnbcOptions d;
  ClassifierSpec s;
  s.name = "anbc";
  s.model_type = AnbcClassifier::kType;
  s.report_name = "ANBC";
  s.kind = ClassifierKind::kPosture;
  s.keys = {
      {"gamma", d.gamma, nonNegative(), "null rejection below mu - gamma sigma"},
      {"null_rejection", d.null_rejection, {}, "per-class log-likelihood thresholds"},
      {"scaling", d.scaling, {}, "scale features to [-1, 1] first"},
      {"buffer", d.buffer_size, inRange(0, 1 << 24), "adaptive buffer size; 0: not adaptive"},
      {"adapt_every", d.adapt_every, inRange(0, 1 << 24), "refit after this many; 0: never"},
      {"reject", d.rejection_threshold, inRange(0.0, 1.0),
       "posterior below which a prediction is rejected"},
  };
  s.raw_sections = {"rows"};
  addCalibrationKeys(s);
  return s;
}

ClassifierSpec dtwRow() {
  const DtwOptions d;
  ClassifierSpec s;
  s.name = "dtw";
  s.model_type = DtwClassifier::kType;
  s.report_name = "ND-DTW";
  s.kind = ClassifierKind::kGesture;
  s.keys = {
      {"radius", -1.0, inRange(-1.0, 1.0),
       "Sakoe-Chiba band, fraction of the length; -1: chosen by cross-validation (0.1, 0.15 or "
       "0.25)"},
      {"smoothing", d.smoothing_factor, atLeast(1), "block averaging factor; 1: off"},
      {"normalise", std::string("auto"),
       oneOf({"auto", "none", "offset", "znorm", "centre_extent", "offset_first_frame",
              "z_normalise"}),
       "per-sample normalisation: none, offset (first frame), znorm, centre_extent (mean and "
       "extent), or auto: chosen by cross-validation on the training set"},
      {"resample", -1, inRange(-1, 100000),
       "resample every sample to this many frames first; 0: off; -1: chosen by "
       "cross-validation (0 or 30 x smoothing: 30 frames as matched)"},
      {"templates", std::string("auto"), oneOf({"auto", "medoid", "all"}),
       "one medoid per class, every training sample, or auto: chosen by cross-validation on "
       "the training set"},
      {"gamma", d.rejection_gamma, nonNegative(), "null rejection beyond mu + gamma sigma"},
      {"null_rejection", d.null_rejection, {}, "reject beyond the class threshold"},
  };
  addCalibrationKeys(s);
  return s;
}

ClassifierSpec hmmRow() {
  const DhmmOptions d;
  ClassifierSpec s;
  s.name = "hmm";
  s.aliases = {"dhmm"};  // train_gestures' --classifier spelling before the registry
  s.model_type = DhmmClassifier::kType;
  s.report_name = "DHMM";
  s.kind = ClassifierKind::kGesture;
  s.keys = {
      {"states", d.states, {}, "states per class"},
      {"symbols", d.symbols, {}, "k-means symbols"},
      {"threshold", d.rejection_threshold, inRange(0.0, 1.0),
       "posterior below which a prediction is rejected"},
      {"delta", d.delta, {}, "furthest forward jump of the left-right model"},
      {"downsample", d.downsample_factor, {}, "block averaging before quantisation"},
      {"restarts", d.random_restarts, {}, "random Baum-Welch restarts"},
      {"seed", static_cast<int>(d.seed), nonNegative(), "random initialisation"},
      {"null_rejection", d.null_rejection, {}, "reject below the threshold"},
  };
  addCalibrationKeys(s);
  return s;
}

// make / load. make reads the row's own keys, looking the row up when it runs (the table is
// complete by then).
void bind(ClassifierSpec& s) {
  if (s.name == "svm") {
    s.make = [n = s.name](const ClassifierParams& p) -> AnyClassifier {
      const ClassifierSpec* row = &findClassifier(n);
      row->checkKeys(p);
      const std::string kernel = row->word(p, "kernel");
      if (kernel != "linear")
        throw std::invalid_argument("svm: kernel '" + kernel +
                                    "' unsupported (only 'linear': the thesis' kernel, which "
                                    "the allocation-free prediction path relies on)");
      if (p.has("gamma")) throw std::invalid_argument("svm: gamma applies to kernel=rbf only");
      SvmTrainingOptions o;
      o.C = row->number(p, "C");
      o.rejection_threshold = row->number(p, "reject");
      o.seed = static_cast<unsigned>(row->integer(p, "seed"));
      return std::unique_ptr<PostureClassifier>(std::make_unique<SvmPostureClassifier>(o));
    };
    s.load = [](const ModelFileReader& f, const ModelExpectation& e) -> AnyClassifier {
      return std::unique_ptr<PostureClassifier>(SvmPostureClassifier::load(f, e));
    };
  } else if (s.name == "knn") {
    s.make = [n = s.name](const ClassifierParams& p) -> AnyClassifier {
      const ClassifierSpec* row = &findClassifier(n);
      row->checkKeys(p);
      KnnOptions o;
      o.k = row->integer(p, "k");
      o.scaling = row->flag(p, "scaling");
      o.null_rejection = row->flag(p, "null_rejection");
      o.null_coeff = row->number(p, "null_coeff");
      o.rejection_threshold = row->number(p, "reject");
      return std::unique_ptr<PostureClassifier>(std::make_unique<KnnClassifier>(o));
    };
    s.load = [](const ModelFileReader& f, const ModelExpectation& e) -> AnyClassifier {
      return std::unique_ptr<PostureClassifier>(KnnClassifier::load(f, e));
    };
  } else if (s.name == "anbc") {
    s.make = [n = s.name](const ClassifierParams& p) -> AnyClassifier {
      const ClassifierSpec* row = &findClassifier(n);
      row->checkKeys(p);
      AnbcOptions o;
      o.gamma = row->number(p, "gamma");
      o.null_rejection = row->flag(p, "null_rejection");
      o.scaling = row->flag(p, "scaling");
      o.buffer_size = row->integer(p, "buffer");
      o.adapt_every = row->integer(p, "adapt_every");
      o.rejection_threshold = row->number(p, "reject");
      return std::unique_ptr<PostureClassifier>(std::make_unique<AnbcClassifier>(o));
    };
    s.load = [](const ModelFileReader& f, const ModelExpectation& e) -> AnyClassifier {
      return std::unique_ptr<PostureClassifier>(AnbcClassifier::load(f, e));
    };
  } else if (s.name == "dtw") {
    s.make = [n = s.name](const ClassifierParams& p) -> AnyClassifier {
      const ClassifierSpec* row = &findClassifier(n);
      row->checkKeys(p);
      DtwOptions o;
      const double radius = row->number(p, "radius");
      o.choose_radius = radius < 0.0;
      if (!o.choose_radius)
        o.radius = radius;
      else if (radius != -1.0)
        throw std::invalid_argument("dtw: parameter 'radius' = " + std::to_string(radius) +
                                    ": must be -1 (chosen) or within [0, 1]");
      o.smoothing_factor = row->integer(p, "smoothing");
      const std::string n = row->word(p, "normalise");
      o.choose_normalisation = n == "auto";
      if (!o.choose_normalisation)
        o.normalisation = parseSeriesNormalisation(n == "offset"  ? "offset_first_frame"
                                                   : n == "znorm" ? "z_normalise"
                                                                  : n);
      const int resample = row->integer(p, "resample");
      o.choose_resampling = resample < 0;
      o.resample_length = std::max(0, resample);
      if (o.resample_length == 1)
        throw std::invalid_argument("dtw: parameter 'resample' = 1: must be 0 (off) or >= 2");
      const std::string templates = row->word(p, "templates");
      o.choose_templates = templates == "auto";
      o.templates = templates == "all" ? DtwTemplateSelection::kAllSamples
                                       : DtwTemplateSelection::kClassMedoid;
      o.rejection_gamma = row->number(p, "gamma");
      o.null_rejection = row->flag(p, "null_rejection");
      return DtwClassifier(o);
    };
    s.load = [](const ModelFileReader& f, const ModelExpectation& e) -> AnyClassifier {
      return DtwClassifier::load(f, e);
    };
  } else {
    s.make = [n = s.name](const ClassifierParams& p) -> AnyClassifier {
      const ClassifierSpec* row = &findClassifier(n);
      row->checkKeys(p);
      DhmmOptions o;
      o.states = row->integer(p, "states");
      o.symbols = row->integer(p, "symbols");
      o.rejection_threshold = row->number(p, "threshold");
      o.delta = row->integer(p, "delta");
      o.downsample_factor = row->integer(p, "downsample");
      o.random_restarts = row->integer(p, "restarts");
      o.seed = static_cast<std::uint32_t>(row->integer(p, "seed"));
      o.null_rejection = row->flag(p, "null_rejection");
      return DhmmClassifier(o);
    };
    s.load = [](const ModelFileReader& f, const ModelExpectation& e) -> AnyClassifier {
      return DhmmClassifier::load(f, e);
    };
  }
}

std::vector<std::string> allRawSections() {
  std::vector<std::string> out;
  for (const ClassifierSpec& s : classifierRegistry())
    for (const std::string& r : s.raw_sections)
      if (std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
  return out;
}

}  // namespace

const ClassifierKey* ClassifierSpec::key(const std::string& k) const {
  for (const ClassifierKey& x : keys)
    if (x.name == k) return &x;
  return nullptr;
}

ParamValue ClassifierSpec::value(const ClassifierParams& p, const std::string& k) const {
  const ClassifierKey* def = key(k);
  if (!def) throw std::logic_error(name + ": no key '" + k + "' in the registry");
  ParamValue v = def->default_value;
  if (p.has(k)) {
    const std::string prefix = name + ": ";
    try {
      if (std::holds_alternative<bool>(v)) {
        v = p.flag(k, false);
      } else if (std::holds_alternative<int>(v)) {
        const long long i = p.integer(k, 0);
        if (i < -2147483647LL || i > 2147483647LL)
          throw std::invalid_argument("parameter '" + k + "' = " + p.text(k, "") +
                                      " is out of range");
        v = static_cast<int>(i);
      } else if (std::holds_alternative<double>(v)) {
        v = p.number(k, 0.0);
      } else {
        v = p.text(k, "");
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(prefix + e.what());
    }
  }
  if (def->check) {
    const std::string why = def->check(v);
    if (!why.empty())
      throw std::invalid_argument(name + ": parameter '" + k + "' = " + formatParamValue(v) + ": " +
                                  why);
  }
  return v;
}

double ClassifierSpec::number(const ClassifierParams& p, const std::string& k) const {
  const ParamValue v = value(p, k);
  if (const int* i = std::get_if<int>(&v)) return *i;
  return std::get<double>(v);
}

int ClassifierSpec::integer(const ClassifierParams& p, const std::string& k) const {
  return std::get<int>(value(p, k));
}

bool ClassifierSpec::flag(const ClassifierParams& p, const std::string& k) const {
  return std::get<bool>(value(p, k));
}

std::string ClassifierSpec::word(const ClassifierParams& p, const std::string& k) const {
  return std::get<std::string>(value(p, k));
}

void ClassifierSpec::checkKeys(const ClassifierParams& p) const {
  for (const auto& [k, v] : p.values) {
    if (key(k)) continue;
    std::vector<std::string> known;
    for (const ClassifierKey& x : keys) known.push_back(x.name);
    std::sort(known.begin(), known.end());
    throw std::invalid_argument(name + ": unknown parameter '" + k + "' (known: " + join(known) +
                                ")");
  }
}

const std::vector<ClassifierSpec>& classifierRegistry() {
  static const std::vector<ClassifierSpec> rows = [] {
    std::vector<ClassifierSpec> r{svmRow(), knnRow(), anbcRow(), dtwRow(), hmmRow()};
    for (ClassifierSpec& s : r) bind(s);
    return r;
  }();
  return rows;
}

const ClassifierSpec& findClassifier(const std::string& name) {
  for (const ClassifierSpec& s : classifierRegistry()) {
    if (s.name == name) return s;
    for (const std::string& a : s.aliases)
      if (a == name) return s;
  }
  throw std::invalid_argument("unknown classifier '" + name +
                              "' (known: " + join(classifierNames()) + ")");
}

const ClassifierSpec* findClassifierByModelType(const std::string& model_type) {
  for (const ClassifierSpec& s : classifierRegistry())
    if (s.model_type == model_type) return &s;
  return nullptr;
}

std::vector<std::string> classifierNames() {
  std::vector<std::string> out;
  for (const ClassifierSpec& s : classifierRegistry()) out.push_back(s.name);
  return out;
}

std::vector<std::string> classifierNames(ClassifierKind kind) {
  std::vector<std::string> out;
  for (const ClassifierSpec& s : classifierRegistry())
    if (s.kind == kind) out.push_back(s.name);
  return out;
}

std::string joinClassifierNames(const std::vector<std::string>& names) { return join(names); }

std::string describeClassifierKeys(const std::string& name) {
  std::string out;
  for (const ClassifierSpec& s : classifierRegistry()) {
    if (!name.empty() && s.name != name) continue;
    out += s.name + " (" + s.report_name + (s.dynamic() ? ", gestures" : ", postures");
    for (const std::string& a : s.aliases) out += ", also '" + a + "'";
    out += "):\n";
    for (const ClassifierKey& k : s.keys) {
      std::string lhs = "  " + k.name + "=" + formatParamValue(k.default_value);
      if (lhs.size() < 24) lhs.resize(24, ' ');
      out += lhs + " " + k.doc + "\n";
    }
  }
  if (out.empty()) findClassifier(name);  // throws, naming the known ones
  return out;
}

std::string classifierReportName(const std::string& name) {
  for (const ClassifierSpec& s : classifierRegistry())
    if (s.name == name) return s.report_name;
  return name;
}

std::string rejectionCalibrationKey(const std::string& classifier) {
  return calibrationKeyOf(findClassifier(classifier).name);
}

RejectionPolicy rejectionPolicy(const std::string& classifier, const ClassifierParams& params) {
  const ClassifierSpec& s = findClassifier(classifier);
  RejectionPolicy p;
  p.key = rejectionCalibrationKey(s.name);
  p.target_frr = s.number(params, "target_frr");
  p.calibrated = s.word(params, "rejection") == kRejectionCalibrated && !params.has(p.key);
  return p;
}

std::size_t minRowsPerClass(const std::string& classifier) {
  return findClassifier(classifier).name == "anbc" ? AnbcClassifier::kMinRowsPerClass : 1;
}

std::vector<std::string> postureClassifierNames() {
  return classifierNames(ClassifierKind::kPosture);
}

std::vector<std::string> postureClassifierParamKeys(const std::string& name) {
  const ClassifierSpec& s = findClassifier(name);
  if (s.dynamic()) throw std::invalid_argument("'" + name + "' classifies gestures, not postures");
  std::vector<std::string> out;
  for (const ClassifierKey& k : s.keys)
    if (!(s.name == "svm" && k.name == "gamma")) out.push_back(k.name);  // rbf: eval only
  std::sort(out.begin(), out.end());
  return out;
}

std::unique_ptr<PostureClassifier> makePostureClassifier(const std::string& name,
                                                         const ClassifierParams& params) {
  const ClassifierSpec& s = findClassifier(name);
  if (s.dynamic())
    throw std::invalid_argument("'" + name + "' classifies gestures, not postures (known: " +
                                join(postureClassifierNames()) + ")");
  return posture(s.make(params));
}

std::unique_ptr<PostureClassifier> loadPostureClassifier(const std::string& path,
                                                         const ModelExpectation& expect) {
  // One parse, with every raw section any classifier writes; the row of the file's type then
  // validates the same parsed file completely.
  static const std::vector<std::string> raw = allRawSections();
  const ModelFileReader file = ModelFileReader::read(path, raw);
  const ModelSection& model = file.section("model");
  const std::string type = model.word("type");
  const ClassifierSpec* s = findClassifierByModelType(type);
  if (!s || s->dynamic()) {
    std::vector<std::string> known;
    for (const ClassifierSpec& r : classifierRegistry())
      if (!r.dynamic()) known.push_back(r.model_type);
    model.fail(model.entry("type").line,
               (s ? "model type '" + type + "' is a gesture model, not a posture model"
                  : "unknown model type '" + type + "'") +
                   " (known: " + join(known) + ")");
  }
  return posture(s->load(file, expect));
}

}  // namespace sign_hand::core
