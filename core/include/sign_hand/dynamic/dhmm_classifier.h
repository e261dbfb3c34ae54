// The discrete-HMM gesture classifier (thesis 5.4.1), the comparison to the ND-DTW.
//
// Training: the frames of every training sample (optionally block-averaged first) are
// pooled to fit a k-means quantiser with `symbols` clusters; each sample becomes a symbol
// sequence; one HMM per class is trained on its class's sequences by Baum-Welch, from the
// best of `random_restarts` random starts (GRT: 5 starts, 10 iterations each, then the best
// is trained to convergence). Prediction: the class whose HMM gives the query's symbol
// sequence the highest log-likelihood (forward algorithm).
//
// Thesis 5.6 parameters and how they map here:
//  * type discrete, model left-right, delta 1: `left_right`, `delta`.
//  * downsampling factor 5 and sigma 20: in GRT both belong to the continuous HMM only
//    (ContinuousHiddenMarkovModel's downsampleFactor and the Gaussian observation sigma);
//    GRT's discrete HMM ignores them. They have no meaning for discrete emissions, so sigma
//    is not a parameter here; `downsample_factor` is offered (block averaging before
//    quantisation, as the DTW's smoothing) but defaults to 1, which is what GRT's discrete
//    HMM actually did with the thesis' settings.
//  * rejection threshold 0.2: GRT normalises the class likelihoods to posteriors
//    (P(O|class) / sum over classes, equal priors) and rejects when the best posterior is not
//    above its threshold. (GRT's discrete-HMM thresholds are in fact set to minus the mean
//    training log-likelihood, a log value compared against a probability, so GRT never
//    rejected; the 0.2 is applied here to the posterior, as the thesis describes it.)
//  * The thesis' "data alignment" to equal lengths is unnecessary: Baum-Welch here pools
//    sequences of any lengths.
// Defaults for states (10) and symbols (20) are GRT's.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sign_hand/classify/posture_classifier.h"  // ModelExpectation
#include "sign_hand/dynamic/discrete_hmm.h"
#include "sign_hand/dynamic/gesture_dataset.h"
#include "sign_hand/dynamic/kmeans_quantiser.h"
#include "sign_hand/dynamic/time_series.h"

namespace sign_hand::core {

struct DhmmOptions {
  int symbols = 20;               // k-means clusters (GRT numSymbols)
  int states = 10;                // per class (GRT numStates)
  bool left_right = true;         // thesis: left-right
  int delta = 1;                  // thesis: 1; furthest forward jump of a left-right model
  int downsample_factor = 1;      // block averaging before quantisation (see above)
  int max_iterations = 100;       // Baum-Welch (GRT maxNumEpochs)
  double min_improvement = 1e-5;  // of the total log-likelihood (GRT minChange)
  int random_restarts = 5;        // GRT numRandomTrainingIterations
  double emission_floor = 1e-4;   // no symbol is impossible in any state
  bool null_rejection = true;
  double rejection_threshold = 0.2;  // on the best class posterior (thesis 0.2)
  std::uint32_t seed = 1;
};

struct DhmmPrediction {
  int label = -1;                                                    // set even when rejected
  double log_likelihood = -std::numeric_limits<double>::infinity();  // of `label`'s model
  double confidence = 0.0;  // posterior of `label` among the classes (equal priors)
  bool rejected = true;     // confidence <= rejection threshold (and null rejection on)
  int class_count = 0;
  std::array<double, kMaxGestureClasses> class_log_likelihood{};
  std::array<double, kMaxGestureClasses> class_posterior{};
};

// Scratch memory of one predicting thread; predict() does not allocate once it has seen a
// query of the same length.
class DhmmWorkspace {
 private:
  friend class DhmmClassifier;
  TimeSeries smoothed_;
  std::vector<int> symbols_;
  std::vector<double> alpha_;
};

class DhmmClassifier {
 public:
  static constexpr const char* kType = "discrete_hmm";

  explicit DhmmClassifier(DhmmOptions options = {});  // std::invalid_argument when out of range

  // Throws std::invalid_argument for unusable data (checkGestureDataset; fewer frames than
  // symbols).
  void train(const GestureDataset& data);
  DhmmPrediction predict(const TimeSeries& query, DhmmWorkspace* workspace) const;
  DhmmPrediction predict(const TimeSeries& query) const;

  void save(const std::string& path) const;
  static DhmmClassifier load(const std::string& path, const ModelExpectation& expect = {});
  static DhmmClassifier load(const ModelFileReader& file, const ModelExpectation& expect);

  void setRejectionThreshold(double threshold);  // within [0, 1]
  void setNullRejection(bool on) { options_.null_rejection = on; }
  // How the rejection knob was chosen (issue 10), saved in [rejection] after its keys as the
  // posture models save it (model_header.h: method, target_frr, heldout_frr, validation);
  // train() leaves it as set. Files written before read as method "fixed".
  const RejectionCalibration& rejectionCalibration() const { return rejection_calibration_; }
  void setRejectionCalibration(RejectionCalibration c) { rejection_calibration_ = std::move(c); }

  bool trained() const { return !class_names_.empty(); }
  const DhmmOptions& options() const { return options_; }
  const std::vector<std::string>& classNames() const { return class_names_; }
  int classCount() const { return static_cast<int>(class_names_.size()); }
  const std::string& featureName() const { return feature_name_; }
  int featureDimension() const { return dims_; }
  const KMeansQuantiser& quantiser() const { return quantiser_; }
  const DiscreteHmm& model(int c) const { return models_[c]; }
  // The symbol sequence the models see for a series (block-averaged, then quantised).
  std::vector<int> symbolise(const TimeSeries& series) const;

 private:
  void checkOptions() const;

  DhmmOptions options_;
  RejectionCalibration rejection_calibration_;
  std::vector<std::string> class_names_;
  std::string feature_name_;
  int dims_ = 0;
  KMeansQuantiser quantiser_;
  std::vector<DiscreteHmm> models_;
};

}  // namespace sign_hand::core
