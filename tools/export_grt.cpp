// export_grt: writes the project's data sets as GRT data files (data/grt_file.h), for GRT
// itself or any tool that reads its formats.
//
//   rosrun sign_hand export_grt --postures a.csv[,b.csv] --out hri.grt
//       [--feature sightline_pose_35d] [--classes 0,1,...] [--block 10] [--max-speed 0.010]
//   rosrun sign_hand export_grt --gestures g.csv[,h.csv] --out gestures.grt [--classes yes,no]
//       [--name DatasetName] [--info "free text"]
//
// --postures: frame files through the static pipeline (validation, velocity gate, block
// averaging, the selected feature: buildPostureDataset), one GRT classification sample per
// refined frame. --gestures: gesture frame files through the gesture pre-processing
// (prepareGestures), one GRT time series per recording. An --out name ending in .csv writes
// GRT's CSV form instead (without class names). Class i gets GRT label i + 1; the names go
// into the file's class table (time series: into InfoText).
// Exit status: 0 success, 1 bad usage, 2 unreadable input or no usable data.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sign_hand/classify/model_file.h"
#include "sign_hand/data/frame_file.h"
#include "sign_hand/data/gesture_samples.h"
#include "sign_hand/data/grt_file.h"
#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/dynamic/gesture_dataset.h"
#include "tool_cli.h"

using namespace sign_hand::core;
namespace tools = sign_hand::tools;

namespace {

struct Args {
  std::vector<std::string> postures, gestures, classes;
  std::string out, name = kGrtNotSet, info;
  PostureDatasetOptions dataset;
};

void addOptions(CLI::App& app, Args& a) {
  const std::string data = "Data set";
  CLI::Option* postures =
      tools::addList(app, "--postures", &a.postures, "frame files through the static pipeline")
          ->group(data);
  CLI::Option* gestures = tools::addList(app, "--gestures", &a.gestures,
                                         "gesture frame files, one time series per recording")
                              ->group(data);
  postures->excludes(gestures);
  tools::addList(app, "--classes", &a.classes, "classes to export (default: every label)")
      ->group(data);
  tools::addPostureOptions(app, &a.dataset);
  app.add_option("--out", a.out, "GRT file to write (ending in .csv: GRT's CSV form)")->required();
  app.add_option("--name", a.name, "the data set's name in the file")->capture_default_str();
  app.add_option("--info", a.info, "the file's info text (default: the feature)");
}

void check(const Args& a) {
  if (a.postures.empty() == a.gestures.empty())
    throw tools::UsageError("give exactly one of --postures and --gestures");
}

std::vector<LabelledFrame> readFrames(const std::vector<std::string>& paths) {
  std::vector<LabelledFrame> all;
  for (const std::string& path : paths) {
    FrameFileReadOptions options;
    options.max_errors = 10;
    FrameFileReadResult r = readFrameFile(path, options);
    std::printf("%s: %zu rows, %zu frames, %zu rows dropped\n", path.c_str(), r.rows_read,
                r.frames.size(), r.rows_dropped);
    for (const std::string& e : r.errors) std::printf("  dropped: %s\n", e.c_str());
    all.insert(all.end(), std::make_move_iterator(r.frames.begin()),
               std::make_move_iterator(r.frames.end()));
  }
  return all;
}

int run(const Args& a) {
  const std::vector<LabelledFrame> frames =
      readFrames(a.postures.empty() ? a.gestures : a.postures);
  if (!a.postures.empty()) {
    PostureDatasetReport report;
    const PostureDataset data = buildPostureDataset(frames, a.classes, a.dataset, &report);
    std::printf("pre-processing: %s\n", report.summary().c_str());
    if (data.size() == 0) {
      std::fprintf(stderr, "export_grt: the frame files yield no usable rows\n");
      return 2;
    }
    const std::string info = a.info.empty() ? "sign_hand postures, feature " + data.feature_name +
                                                  " (" + data.feature_units + ")"
                                            : a.info;
    saveGrtClassification(a.out, fromPostureDataset(data, a.name, info));
    std::printf("wrote %s: %zu samples, %d dimensions, %zu classes\n", a.out.c_str(), data.size(),
                data.dimension, data.class_names.size());
    return 0;
  }
  const PreparedGestures p = prepareGestures(groupGestureRecordings(frames), a.classes, {}, 10);
  std::printf("pre-processing: %zu recordings -> %zu samples, %zu dropped\n", p.recordings,
              p.data.size(), p.droppedTotal());
  for (const std::string& m : p.messages) std::printf("  dropped: %s\n", m.c_str());
  if (p.data.size() == 0) {
    std::fprintf(stderr, "export_grt: the gesture files yield no usable samples\n");
    return 2;
  }
  const std::string info =
      a.info.empty() ? "sign_hand gestures, feature " + p.data.feature_name : a.info;
  saveGrtTimeSeries(a.out, fromGestureDataset(p.data, a.name, info));
  std::printf("wrote %s: %zu time series, %d dimensions, %zu classes\n", a.out.c_str(),
              p.data.size(), p.data.dimension, p.data.class_names.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("export_grt: the project's data sets as GRT data files (data/grt_file.h)",
               "export_grt");
  tools::configureApp(app);
  Args args;
  addOptions(app, args);
  return tools::runTool(
      app, argc, argv, [&] { check(args); }, [&] { return run(args); });
}
