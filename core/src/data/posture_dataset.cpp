#include "sign_hand/data/posture_dataset.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <memory>
#include <stdexcept>
#include <tuple>

#include "sign_hand/features/posture_feature.h"
#include "sign_hand/preprocess/frame_average.h"
#include "sign_hand/preprocess/static_gate.h"

namespace sign_hand::core {
namespace {

bool isInteger(const std::string& s) {
  if (s.empty() || s.size() > 18) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

bool hasSpace(const std::string& s) {
  return s.empty() || std::any_of(s.begin(), s.end(), [](char c) {
           return std::isspace(static_cast<unsigned char>(c));
         });
}

// PostureFeature does not carry units; the model file records them for the reader.
std::string featureUnits(const std::string& feature) {
  if (feature == "thesis_distances_9d") return "m";
  if (feature == "scaled_distances_9d") return "hand_size";  // distances / middle-finger length
  if (feature == "flexion_angles_20d") return "rad";         // features/flexion_angle_feature.h
  if (feature == "oriented_pose_35d" || feature == "sightline_pose_35d")
    return "rad,hand_size,unit";  // oriented_pose_feature.h
  return "unknown";
}

}  // namespace

void PostureDataset::add(const double* feature, int label, const std::string& subject) {
  features.insert(features.end(), feature, feature + dimension);
  labels.push_back(label);
  subjects.push_back(subject);
}

std::vector<std::size_t> PostureDataset::classCounts() const {
  std::vector<std::size_t> counts(class_names.size(), 0);
  for (int l : labels)
    if (l >= 0 && static_cast<std::size_t>(l) < counts.size()) ++counts[l];
  return counts;
}

std::string PostureDatasetReport::summary() const {
  return "frames=" + std::to_string(frames_in) + " groups=" + std::to_string(groups) + " invalid(" +
         defects.summary() + ") unknown_label=" + std::to_string(frames_unknown_label) +
         " moving=" + std::to_string(frames_moving) +
         " side_flipped=" + std::to_string(frames_side_flipped) +
         " averaged=" + std::to_string(frames_averaged) +
         " incomplete_block=" + std::to_string(frames_incomplete_block) +
         " partial_blocks_kept=" + std::to_string(partial_blocks_kept) +
         " rows=" + std::to_string(rows);
}

std::vector<std::string> naturalClassOrder(std::vector<std::string> names) {
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    const bool ia = isInteger(a), ib = isInteger(b);
    if (ia != ib) return ia;
    if (ia) {
      const long long va = std::stoll(a), vb = std::stoll(b);
      if (va != vb) return va < vb;
    }
    return a < b;
  });
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

RefinedPostureFrames refinePostureFrames(const std::vector<LabelledFrame>& frames,
                                         const std::vector<std::string>& class_names,
                                         const PostureDatasetOptions& options,
                                         PostureDatasetReport* report) {
  PostureDatasetReport local;
  PostureDatasetReport& rep = report ? *report : local;
  rep = PostureDatasetReport{};
  rep.frames_in = frames.size();

  RefinedPostureFrames out;
  if (class_names.empty()) {
    std::vector<std::string> present;
    for (const LabelledFrame& f : frames)
      if (!f.label.empty()) present.push_back(f.label);
    out.class_names = naturalClassOrder(present);
  } else {
    out.class_names = class_names;
  }
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < out.class_names.size(); ++i) {
    if (hasSpace(out.class_names[i]))
      throw std::invalid_argument("class name '" + out.class_names[i] +
                                  "' is empty or contains whitespace");
    if (!index.emplace(out.class_names[i], static_cast<int>(i)).second)
      throw std::invalid_argument("class '" + out.class_names[i] + "' is listed twice");
  }

  // Group by (subject, label, position, sample), groups in order of first appearance.
  using Key = std::tuple<std::string, std::string, std::string, int>;
  std::map<Key, std::size_t> group_of;
  std::vector<std::vector<const LabelledFrame*>> groups;
  for (const LabelledFrame& f : frames) {
    if (!index.count(f.label)) {
      ++rep.frames_unknown_label;
      continue;
    }
    const Key key{f.subject, f.label, f.position, f.sample};
    auto [it, inserted] = group_of.emplace(key, groups.size());
    if (inserted) groups.emplace_back();
    groups[it->second].push_back(&f);
  }
  rep.groups = groups.size();

  if (!(options.block_seconds >= 0.0) || !std::isfinite(options.block_seconds))
    throw std::invalid_argument("block_seconds must be finite and >= 0");
  if (!(options.min_partial_block >= 0.0 && options.min_partial_block <= 1.0))
    throw std::invalid_argument("min_partial_block must be within [0, 1]");
  const bool by_time = options.block_seconds > 0.0;
  const std::size_t block_frames = std::max<std::size_t>(options.block_size, 1);
  const StaticGate gate{options.max_speed};
  std::vector<HandFrame> block;
  for (const auto& group : groups) {
    StreamOrder order;
    block.clear();
    // The recording's hand type: the side most of its valid frames report (ties: the first
    // valid frame's). Unknown sides are neither counted nor dropped.
    std::size_t left = 0, right = 0;
    HandSide first_side = HandSide::kUnknown;
    for (const LabelledFrame* lf : group) {
      if (!lf->frame.valid) continue;
      if (first_side == HandSide::kUnknown) first_side = lf->frame.side;
      left += lf->frame.side == HandSide::kLeft;
      right += lf->frame.side == HandSide::kRight;
    }
    const HandSide side = left > right   ? HandSide::kLeft
                          : right > left ? HandSide::kRight
                                         : first_side;
    double first_stamp = 0.0, last_stamp = 0.0;
    std::size_t accepted = 0;  // frames past the gate: the group's mean interval
    const int label = index.at(group.front()->label);
    const std::string& subject = group.front()->subject;
    auto emit = [&] {
      out.frames.push_back(averageFrames(block.begin(), block.end()));
      out.labels.push_back(label);
      out.subjects.push_back(subject);
      rep.frames_averaged += block.size();
      block.clear();
    };
    for (const LabelledFrame* lf : group) {
      // Validation first: an invalid frame (a NaN stamp) must not become the stream's "last".
      const FrameDefect defect = validateFrame(lf->frame, options.validation);
      if (defect != FrameDefect::kNone) {
        rep.defects.add(defect);
        continue;
      }
      if (!order.accept(lf->frame)) {
        rep.defects.add(FrameDefect::kTimeBackwards);
        continue;
      }
      if (!gate.isStill(lf->frame)) {
        ++rep.frames_moving;
        continue;
      }
      if (lf->frame.side != side && lf->frame.side != HandSide::kUnknown &&
          side != HandSide::kUnknown) {
        ++rep.frames_side_flipped;
        continue;
      }
      if (accepted++ == 0) first_stamp = lf->frame.stamp;
      last_stamp = lf->frame.stamp;
      // By time, a frame beyond the block's span closes the block and opens the next.
      if (by_time && !block.empty() &&
          lf->frame.stamp - block.front().stamp >= options.block_seconds * (1.0 - 1e-9))
        emit();
      block.push_back(lf->frame);
      if (!by_time && block.size() >= block_frames) emit();
    }
    if (block.empty()) continue;
    double filled;
    if (by_time) {
      const double span = block.back().stamp - block.front().stamp;
      const double interval =
          block.size() > 1
              ? span / static_cast<double>(block.size() - 1)
              : (accepted > 1 ? (last_stamp - first_stamp) / static_cast<double>(accepted - 1)
                              : 0.0);
      filled = (span + interval) / options.block_seconds;
    } else {
      filled = static_cast<double>(block.size()) / static_cast<double>(block_frames);
    }
    if (filled >= options.min_partial_block && filled > 0.0) {
      ++rep.partial_blocks_kept;
      emit();
    } else {
      rep.frames_incomplete_block += block.size();
    }
  }
  rep.rows = out.frames.size();
  return out;
}

PostureDataset buildPostureDataset(const std::vector<LabelledFrame>& frames,
                                   const std::vector<std::string>& class_names,
                                   const PostureDatasetOptions& options,
                                   PostureDatasetReport* report) {
  const std::unique_ptr<PostureFeature> feature = makePostureFeature(options.feature);
  const RefinedPostureFrames refined = refinePostureFrames(frames, class_names, options, report);
  PostureDataset out;
  out.feature_name = feature->name();
  out.feature_units = featureUnits(feature->name());
  out.dimension = feature->dimension();
  out.class_names = refined.class_names;
  out.features.resize(refined.frames.size() * static_cast<std::size_t>(out.dimension));
  for (std::size_t i = 0; i < refined.frames.size(); ++i)
    feature->compute(refined.frames[i],
                     out.features.data() + i * static_cast<std::size_t>(out.dimension));
  out.labels = refined.labels;
  out.subjects = refined.subjects;
  return out;
}

}  // namespace sign_hand::core
