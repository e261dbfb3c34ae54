// The N-dimensional DTW gesture classifier (thesis 5.4.2; GRT's DTW, made exact and fast).
//
// Training keeps, per class, either GRT's single template (the class medoid: the training
// sample with the least total DTW distance to the other samples of its class) or every
// training sample. Prediction returns the class of the nearest template under banded DTW.
//
// Distance. The local cost is the Euclidean distance of two frames (eq. 16); a path's cost is
// the sum of its local costs. Eq. 17 divides by the path length P, which would make the best
// path depend on the normalisation (min of an average is not a DP). Instead the default
// cost scale divides the optimal total by M + N, the longest possible path (eq. 14): a
// per-pair constant, so the DP stays exact, distances stay comparable across lengths, and
// every pruning bound is valid after the same division. "total" keeps the raw sum.
//
// Smoothing (thesis 5.6: factor 5). GRT's DTW smoothingFactor is block averaging: every k
// consecutive frames become their mean (time_series.h blockAverage), applied to templates
// and queries before matching. A 30-frame sample becomes 6 frames.
//
// Order of the per-sample transforms: resampling to a fixed length (resample_length > 0),
// then, as GRT, z-normalisation (or centring and scaling by the extent), then smoothing, then
// offsetting by the first (smoothed) frame.
//
// Pre-processing chosen from the data (choose_*): train() first picks the normalisation, the
// resampling length, the templates and the warping radius by cross-validation on its own
// training data (dtw_model_selection.h) among the candidates the options leave open, then
// trains with the pick. The model file stores the pick; the choice and its scores are kept
// (selection()).
//
// Rejection (thesis 5.6: "rejection threshold 0.25"). GRT computes, per class, the mean mu and
// standard deviation sigma of the training distances to the class template and rejects a
// prediction whose distance exceeds mu + gamma * sigma, gamma being its null-rejection
// coefficient; the thesis' 0.25 is that gamma (its GUI's only DTW rejection setting).
// With all samples as templates, mu and sigma are taken over each training sample's distance
// to its nearest other sample of the class (what a query of that class meets at prediction).
// confidence = 2^(-distance / threshold): 1 for a perfect match, 0.5 at the threshold.
//
// Exact pruning (DtwSearch::kPruned, the default): the templates with the lowest cheap
// block-averaged LB_Keogh keys are visited first, in key order, the rest after them; each is
// skipped when its LB_Keogh bound already exceeds the best distance so far, and its DP is
// abandoned as soon as a row proves it cannot win (dtw_distance.h explains why this is exact
// in floating point). The label and the distance
// are bit-identical to DtwSearch::kExhaustive; ties go to the lowest template index in both.
// Per-class distances of classes that never got close are lower bounds there (flagged).
//
// Large models (2000 templates x 66-D: a skeleton gesture set with every sample a template)
// first bound whole groups: the templates of one class in groups of up to 64, each group's
// envelope the per-row union of its members' envelopes, so one LB_Keogh bounds every member
// (a box containing the member's box is never farther, also in floating point). Groups are
// visited nearest first (query mean to the box of the members' means, an ordering only); a
// group's LB_Keogh stops as soon as it proves the group cannot win, and the group is skipped
// whole. Inside a group the members are visited nearest mean frame first, each then bounded
// by the DTW of the two series projected on their mean difference (projectedDtwBounds(): it
// sees the shift between two people's recordings that the +-25 % envelopes hide; none where
// the means coincide, as after centre_extent). Then a
// single-precision screen (dtw_screen.h: float columns, |q|^2 + |t|^2 - 2 q.t, a lower bound of
// the exact DP also in floating point) runs the DP, abandoned as soon as no path through a row
// can win (accumulated cost plus the projected bound of what follows each cell); only a
// template the screen cannot rule out gets the exact double DP, abandoned the same way. Still
// exact, and bit-identical to the exhaustive search.
// Models of centred samples (centre_extent, z-normalisation: no projection direction, and
// nearly every template of the query's class then needs most of its DP) screen each group in
// lane blocks instead: 16 templates side by side, one per vector lane
// (dtw_screen.h screenDtwLanes(); blocks built at load time from a nearest-mean chain of the
// group's members), nearest block first; what a block's screen cannot rule out gets the exact
// DP, lowest screen bound first.
// Models whose frame differences lie near a few directions (a hand skeleton's 22 joints move
// together; dtw_embedding.h) get an embedding stage before all of that, chosen at training and
// load time from the templates: the top 7 principal directions of the differences within a
// class and of the frames, plus the norm of the rest, 8 values per frame. Their templates are
// in embedded lane blocks by length (not by group), and every block's LB_Keogh of the embedded
// series comes first (screenKeoghLanes(), one envelope per length in the block); the template
// of the least bound is visited alone (a first best), then the blocks lowest lane bound first
// (the nearest templates first: a tight best early), each lane pruned by its LB_Keogh, then
// packed with the lanes of other blocks into full blocks for the lane screen of the embedded
// series, which also bounds each row by LB_Keogh's terms of the columns still to come; what is
// left goes on as above (projection bound, 66-D screen, exact DP). Each embedded bound less the
// embedding's rounding margin is a bound of the exact DP, so the results stay bit-identical.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "sign_hand/classify/posture_classifier.h"  // ModelExpectation
#include "sign_hand/dynamic/dtw_band.h"
#include "sign_hand/dynamic/dtw_distance.h"
#include "sign_hand/dynamic/dtw_embedding.h"
#include "sign_hand/dynamic/dtw_screen.h"
#include "sign_hand/dynamic/gesture_dataset.h"
#include "sign_hand/dynamic/time_series.h"

namespace sign_hand::core {

enum class DtwTemplateSelection { kClassMedoid, kAllSamples };
enum class DtwCostScale { kTotal, kTotalOverLengths };
enum class DtwSearch { kExhaustive, kPruned };

// One candidate of the pre-processing choice and its cross-validated accuracy.
struct DtwSelectionScore {
  SeriesNormalisation normalisation = SeriesNormalisation::kNone;
  int resample_length = 0;
  DtwTemplateSelection templates = DtwTemplateSelection::kClassMedoid;
  double radius = 0.25;   // Sakoe-Chiba radius
  double accuracy = 0.0;  // fraction of held-out samples right (no rejection)
  int held_out = 0;       // samples it was judged on
};
struct DtwSelection {
  std::string folds;  // "subject-wise, 5 folds" or "stratified 5-fold"; empty: no choice made
  int samples = 0;    // samples the cross-validation used
  std::vector<DtwSelectionScore> scores;  // every candidate, in the order tried
  int chosen = -1;                        // index into scores
  double margin = 0.0;  // how far below the best score the choice may be (one standard error)
  bool empty() const { return scores.empty(); }
  // "normalise=centre_extent resample=150 templates=all_samples radius=0.15 (cv subject-wise,
  // 5 folds: none/0/class_medoid/r0.25 0.163 ... centre_extent/150/all_samples/r0.25 0.845 of
  // 1954 ...)": each score "normalisation/length/templates/radius accuracy", "of n" where it
  // was judged on other held-out samples than the first.
  std::string str() const;
};

const char* dtwTemplateSelectionName(DtwTemplateSelection s);  // "class_medoid", "all_samples"
const char* dtwCostScaleName(DtwCostScale s);                  // "total", "total_over_lengths"

struct DtwOptions {
  double radius = 0.25;      // Sakoe-Chiba radius, fraction of the length (thesis 0.25)
  int smoothing_factor = 5;  // GRT block averaging before matching (thesis 5); 1 = off
  SeriesNormalisation normalisation = SeriesNormalisation::kNone;
  int resample_length = 0;  // frames every sample is resampled to first; 0 = off, else >= 2
  DtwTemplateSelection templates = DtwTemplateSelection::kClassMedoid;
  // train() picks normalisation / resample_length / templates by cross-validation
  // (dtw_model_selection.h) where choose_normalisation / choose_resampling / choose_templates
  // are set; the fields above are then ignored.
  bool choose_normalisation = false;
  bool choose_resampling = false;
  bool choose_templates = false;
  bool choose_radius = false;  // radius chosen by cross-validation (dtw_model_selection.h)
  DtwCostScale cost_scale = DtwCostScale::kTotalOverLengths;
  bool null_rejection = true;
  double rejection_gamma = 0.25;  // thesis "rejection threshold" = GRT null-rejection coefficient
};

struct DtwPrediction {
  int label = -1;  // index into classNames(); set even when rejected
  double distance = std::numeric_limits<double>::infinity();  // to the nearest template
  double threshold = 0.0;                                     // rejection threshold of `label`
  double confidence = 0.0;                                    // 2^(-distance / threshold)
  bool rejected = true;  // distance > threshold (and null rejection on)
  int class_count = 0;
  // Per class, the distance to its nearest template; where class_distance_exact is false
  // (pruned search only) a lower bound of it, and the class could not have won.
  std::array<double, kMaxGestureClasses> class_distance{};
  std::array<bool, kMaxGestureClasses> class_distance_exact{};
  // Search statistics: templates whose DP ran to the end, skipped by LB_Keogh, abandoned.
  int templates_computed = 0;
  int templates_pruned = 0;
  int templates_abandoned = 0;
};

// Scratch memory of one predicting thread: the prepared query, DP rows, and the templates'
// envelopes and bands per query length (kept for the last few lengths seen, rebuilt when the
// model changes). With one workspace per thread, predict() allocates nothing after the first
// call at a given query length.
class DtwWorkspace {
 public:
  DtwWorkspace() = default;

 private:
  friend class DtwClassifier;
  // What depends on the query length: bands and envelopes of every template.
  struct LengthData {
    int query_length = -1;
    std::uint64_t last_use = 0;
    std::vector<int> block_counts;        // query rows per block
    std::vector<DtwBand> bands;           // per template
    std::vector<double> envelopes;        // per template: its envelope in row groups
    std::vector<double> block_envelopes;  // per template: blocks x (lower, upper)
    std::vector<double> group_envelopes;  // per template group: the union of its envelopes
  };
  // Queries of real data vary in length (21..30 frames after pre-processing trims up to 30 %
  // of 30; any length on a spotting stream), and rebuilding cost more than the search: the
  // most recently used lengths are kept, enough for all of those lengths (a length costs
  // ~12 KB per 30-frame 21-D template: ~1.2 MB for 100 templates).
  static constexpr std::size_t kCachedLengths = 16;
  std::uint64_t model_id_ = 0;
  std::uint64_t uses_ = 0;
  std::vector<LengthData> lengths_;
  std::size_t current_ = 0;  // index into lengths_ of the current query's length
  TimeSeries normalised_, smoothed_;
  std::vector<double> query_;         // padded prepared query
  std::vector<double> block_means_;   // padded, one per block of query rows
  std::vector<double> query_groups_;  // the padded query in row groups (dtw_distance.h)
  std::vector<double> row_bounds_, suffix_bounds_;
  std::vector<std::pair<double, int>> order_;
  std::vector<std::pair<double, int>> group_order_;  // (group key, group)
  std::vector<double> query_mean_, query_half_mean_;
  std::vector<float> screen_query_, screen_query_norms_;  // the query in the screen's form
  std::vector<float> screen_query_columns_, scratch_f_;   // and in its column form
  ScreenBuffers screen_;
  LaneBuffers lanes_;
  std::vector<std::pair<double, int>> block_order_;  // (block key, lane block)
  std::vector<double> keys_;                         // per template, its ordering key
  std::vector<double> projections_;                  // u.q_i, then u.t_j (screenProject())
  std::vector<double> direction_;   // unit mean-difference direction (projectionRowBounds())
  double query_norm_max_ = 0.0;     // largest frame norm of the prepared query
  std::vector<double> cell_after_;  // per DP cell, a bound of the cost after it
  std::vector<double> embedded_;    // the prepared query embedded (dtw_embedding.h)
  std::vector<float> embed_query_, embed_query_norms_;  // and in the screen's form
  double embed_error_ = 0.0;                            // embedFrames()'s bound of the query
  double embed_norm_ = 0.0;                             // its largest embedded frame norm
  std::vector<double> block_keogh_;                     // per embedded block, its lanes' LB_Keogh
  // Embedded lanes packed for their screen (from several blocks; lane block layout).
  std::vector<float> pack_values_, pack_norms_;
  std::vector<float> pack_suffix_;  // per slot, its suffix sums (screenDtwLanes())
  // Per embedded block, its lanes' LB_Keogh column terms (embed_norms_'s layout), and the
  // kernel's output for one length.
  std::vector<float> block_terms_, keogh_terms_;
  std::vector<float> block_suffix_;  // one block's suffix sums of its terms
  int pack_count_ = 0;
  std::array<int, kScreenLanes> pack_members_{};
  std::array<double, kScreenLanes> pack_scale_{}, pack_slack_{};
  // Per template length, the query's embedded envelope per column (screenKeoghLanes()).
  std::vector<std::pair<int, std::vector<float>>> keogh_envelopes_;
  DtwRows rows_;
  std::vector<double> scratch_;
};

class DtwClassifier {
 public:
  static constexpr const char* kType = "nd_dtw";

  // Throws std::invalid_argument for options out of range.
  explicit DtwClassifier(DtwOptions options = {});

  // Replaces any previous model. Throws std::invalid_argument for unusable data (see
  // checkGestureDataset; every class needs at least 2 samples, to learn a threshold).
  // subjects (empty, or one per sample) makes the cross-validation of choose_* subject-wise.
  void train(const GestureDataset& data, const std::vector<std::string>& subjects = {});

  // query: query.dims == featureDimension(), at least one frame, finite (else
  // std::invalid_argument). Throws std::logic_error before training.
  DtwPrediction predict(const TimeSeries& query, DtwWorkspace* workspace,
                        DtwSearch search = DtwSearch::kPruned) const;
  // Convenience: a temporary workspace (allocates).
  DtwPrediction predict(const TimeSeries& query, DtwSearch search = DtwSearch::kPruned) const;

  // Writes the model file atomically (model_file.h). Throws std::logic_error before training.
  void save(const std::string& path) const;
  // Throws ModelFileError "<file>:<line>: why" for unreadable, corrupt, truncated or
  // mismatched (against `expect`) files.
  static DtwClassifier load(const std::string& path, const ModelExpectation& expect = {});
  // The same from a file already read (no raw sections).
  static DtwClassifier load(const ModelFileReader& file, const ModelExpectation& expect);

  // Re-derives every class threshold from the stored training statistics, one gamma for all
  // classes (replacing any per-class ones).
  void setRejectionGamma(double gamma);
  // One gamma per class (classCount() finite values; std::invalid_argument otherwise): the
  // spotting calibration's (eval/spotting_calibration.h), saved as [rejection] class_gamma.
  // train() and setRejectionGamma() drop them.
  void setClassRejectionGammas(const std::vector<double>& gamma);
  // Class c's gamma: its own where set, else options().rejection_gamma.
  double classRejectionGamma(int c) const;
  void setNullRejection(bool on) { options_.null_rejection = on; }
  // How the rejection knob was chosen (issue 10), saved in [rejection] after its keys as the
  // posture models save it (model_header.h: method, target_frr, heldout_frr, validation);
  // train() leaves it as set. Files written before read as method "fixed".
  const RejectionCalibration& rejectionCalibration() const { return rejection_calibration_; }
  void setRejectionCalibration(RejectionCalibration c) { rejection_calibration_ = std::move(c); }

  bool trained() const { return !class_names_.empty(); }
  // What the last train() chose by cross-validation (empty when nothing was chosen).
  const DtwSelection& selection() const { return selection_; }
  const DtwOptions& options() const { return options_; }
  const std::vector<std::string>& classNames() const { return class_names_; }
  int classCount() const { return static_cast<int>(class_names_.size()); }
  const std::string& featureName() const { return feature_name_; }
  int featureDimension() const { return dims_; }
  int templateCount() const { return static_cast<int>(template_labels_.size()); }
  int templateLabel(int t) const { return template_labels_[t]; }
  // The template as matched: normalised and smoothed, unpadded.
  TimeSeries templateSeries(int t) const;
  // For medoid templates, the training sample each was chosen from (dataset index).
  int templateSource(int t) const { return template_sources_[t]; }
  // The principal directions of the large search's embedding stage (dtw_embedding.h); 0 where
  // the model has none (small models, few dimensions, or differences not near a subspace).
  int embeddingDirections() const { return embedding_.k; }
  double classThreshold(int c) const { return thresholds_[c]; }
  double classMeanDistance(int c) const { return class_mu_[c]; }
  double classDistanceDeviation(int c) const { return class_sigma_[c]; }

  // The transforms applied to every series before matching (normalise, smooth, offset).
  TimeSeries prepare(const TimeSeries& series) const;

 private:
  // Mean of the first (length + 1) / 2 padded frames (stride_ apart) into out (stride_ values).
  void halfMean(const double* frames, int length, double* out) const;
  void prepareInto(const TimeSeries& series, TimeSeries* normalised, TimeSeries* smoothed) const;
  void adoptTemplates(const std::vector<TimeSeries>& prepared, std::vector<int> labels,
                      std::vector<int> sources);
  void recomputeThresholds();
  void refreshWorkspace(DtwWorkspace* ws, int query_length) const;
  double scaleFor(int query_length, int t) const;
  void checkOptions() const;

  DtwOptions options_;
  RejectionCalibration rejection_calibration_;
  std::uint64_t id_ = 0;  // identifies this model's templates to workspaces
  std::vector<std::string> class_names_;
  std::string feature_name_;
  int dims_ = 0;
  int stride_ = 0;
  // All templates' padded frames back to back; template t starts at offset_[t] * stride_.
  std::vector<double> frames_;
  std::vector<int> offset_, length_;
  // The same in the column layout (dtw_distance.h), what the DP reads; template t starts at
  // column_offset_[t], leading dimension columnStride(length_[t]).
  std::vector<double> columns_;
  std::vector<std::size_t> column_offset_;
  std::vector<int> template_labels_, template_sources_;
  // Large models (kGroupSearchTemplates or more): templates in groups of one class, each
  // searched as a whole first (see the top of this file); per template its mean
  // frame (padded), the key that orders a group's members.
  std::vector<std::vector<int>> groups_;
  std::vector<double> means_;
  std::vector<double> norm_max_;  // per template, its largest frame norm
  // Per group, the box of its members' mean frames (lower corner, upper corner): orders groups.
  std::vector<double> group_mean_boxes_;
  std::vector<double> half_means_;  // per template, halfMean() (padded): orders members
  // Per template, its screen form (dtw_screen.h): dims x screenStride(length) floats from
  // screen_offset_[t], and screenStride(length) squared norms from screen_offset_[t] / dims
  // (models of samples that are not centred; the others have lane blocks).
  std::vector<float> screen_columns_, screen_norms_;
  std::vector<std::size_t> screen_offset_;
  // Lane blocks (dtw_screen.h; models of centred samples): per group, its members in blocks of
  // up to kScreenLanes.
  struct LaneBlock {
    int count = 0;
    std::array<int, kScreenLanes> members{};
    std::size_t values = 0, norms = 0;  // offsets into lane_values_, lane_norms_
    std::size_t bytes = 0;              // floats of its values
  };
  std::vector<LaneBlock> lane_blocks_;
  std::vector<std::vector<int>> group_blocks_;
  std::vector<float> lane_values_, lane_norms_;
  // The embedding stage (dtw_embedding.h; large models whose frame differences lie near a few
  // directions, else empty): every template embedded, in lane blocks (the groups' chains as
  // above, by length), screened before anything reads a template's 66 values; per template the
  // bound of its embedding's rounding.
  DtwEmbedding embedding_;
  std::vector<LaneBlock> embed_blocks_;
  // Per group, its embedded blocks (models of samples that are not centred, whose groups'
  // means order and rule out groups); empty: the blocks are one list (predict()).
  std::vector<std::vector<int>> group_embed_blocks_;
  std::vector<float> embed_values_, embed_norms_;
  std::vector<double> embed_error_;
  std::vector<double> embed_norm_;  // per template, its largest embedded frame norm
  std::vector<double> class_mu_, class_sigma_, thresholds_;
  std::vector<double> class_gamma_;  // per class; empty: options_.rejection_gamma for all
  DtwSelection selection_;
};

}  // namespace sign_hand::core
