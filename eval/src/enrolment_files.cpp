#include "sign_hand/eval/enrolment_files.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "sign_hand/classifiers/classifier_registry.h"
#include "sign_hand/classify/svm_classifier.h"
#include "sign_hand/data/frame_file.h"

namespace sign_hand::eval {
namespace {

namespace fs = std::filesystem;

std::vector<core::LabelledFrame> readAll(const std::vector<std::string>& paths, const char* role,
                                         std::vector<std::string>* lines) {
  std::vector<core::LabelledFrame> all;
  for (const std::string& path : paths) {
    const core::FrameFileReadResult r = core::readFrameFile(path);
    lines->push_back(std::string(role) + " " + path + ": " + std::to_string(r.frames.size()) +
                     " frames, " + std::to_string(r.rows_dropped) + " rows dropped");
    for (const std::string& e : r.errors) lines->push_back("  dropped: " + e);
    all.insert(all.end(), r.frames.begin(), r.frames.end());
  }
  return all;
}

std::string provenanceValue(const core::SvmPostureClassifier& svm, const std::string& key) {
  for (const auto& [k, v] : svm.provenance())
    if (k == key) return v;
  return "";
}

// The SVM's training files: as given, else its provenance's, found as given or against the
// package root above config/models/.
std::vector<std::string> svmTrainingFiles(const core::SvmPostureClassifier& svm,
                                          const EnrolmentRequest& req) {
  if (!req.base_train.empty()) return req.base_train;
  std::istringstream in(provenanceValue(svm, "train_files"));
  std::vector<std::string> out;
  const fs::path root = fs::absolute(req.model).parent_path().parent_path().parent_path();
  for (std::string f; in >> f;) {
    if (fs::exists(f)) {
      out.push_back(f);
    } else if (fs::exists(root / f)) {
      out.push_back((root / f).string());
    } else {
      throw std::invalid_argument(
          "enrol: " + req.model + " is an SVM, whose file keeps only support vectors: its " +
          "training set is needed, and the file it names (" + f + ") is found neither as " +
          "given nor under " + root.string() +
          " (scripts/generate_datasets.sh makes the simulated sets; or give --base-train)");
    }
  }
  if (out.empty())
    throw std::invalid_argument("enrol: " + req.model +
                                " is an SVM without train_files provenance: give --base-train");
  return out;
}

core::PostureDatasetOptions provenanceOptions(const core::SvmPostureClassifier& svm,
                                              core::PostureDatasetOptions o) {
  auto number = [&](const char* key, double* v) {
    const std::string s = provenanceValue(svm, key);
    if (!s.empty()) *v = std::stod(s);
  };
  number("block_seconds", &o.block_seconds);
  number("min_partial_block", &o.min_partial_block);
  number("max_speed", &o.max_speed);
  const std::string n = provenanceValue(svm, "block_size");
  if (!n.empty()) o.block_size = static_cast<std::size_t>(std::stoul(n));
  o.feature = svm.featureName();
  return o;
}

bool samePath(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

std::string outputPath(const EnrolmentRequest& req) {
  const std::string beside = enrolledModelPath(req.model, req.name);  // checks the name
  const std::string out = req.out.empty() ? beside : req.out;
  if (samePath(out, req.model))
    throw std::invalid_argument("enrol: " + out +
                                " is the base model; the adapted model never replaces it");
  return out;
}

}  // namespace

std::vector<std::string> checkEnrolmentRequest(const EnrolmentRequest& req) {
  outputPath(req);
  const std::unique_ptr<core::PostureClassifier> base = core::loadPostureClassifier(req.model);
  if (auto* svm = dynamic_cast<const core::SvmPostureClassifier*>(base.get()))
    for (const std::string& f : svmTrainingFiles(*svm, req))
      if (!fs::exists(f))
        throw std::invalid_argument("enrol: base training file " + f + " not found");
  return base->classNames();
}

EnrolmentReport enrolFromFiles(const EnrolmentRequest& req) {
  if (req.recordings.empty()) throw std::invalid_argument("enrol: no recording given");
  EnrolmentReport report;
  report.out = outputPath(req);
  const std::unique_ptr<core::PostureClassifier> base = core::loadPostureClassifier(req.model);
  std::vector<std::string>& lines = report.lines;
  lines.push_back("base model " + req.model + ": " + base->type() + ", " +
                  std::to_string(base->classCount()) + " classes, " + base->featureName() +
                  ", reject below " + std::to_string(base->rejectionThreshold()));

  core::PostureDataset base_rows;
  if (!modelTrainingRows(*base, &base_rows)) {
    const auto& svm = dynamic_cast<const core::SvmPostureClassifier&>(*base);
    const std::vector<core::LabelledFrame> frames =
        readAll(svmTrainingFiles(svm, req), "base training file", &lines);
    core::PostureDatasetReport r;
    base_rows = core::buildPostureDataset(frames, base->classNames(),
                                          provenanceOptions(svm, req.signer_preprocessing), &r);
    lines.push_back("base training rows: " + r.summary());
  } else {
    lines.push_back("base training rows from the model file: " + std::to_string(base_rows.size()));
  }

  core::PostureDatasetOptions pre = req.signer_preprocessing;
  pre.feature = base->featureName();
  const std::vector<core::LabelledFrame> frames = readAll(req.recordings, "recording", &lines);
  core::PostureDatasetReport r;
  const core::PostureDataset signer =
      core::buildPostureDataset(frames, base->classNames(), pre, &r);
  lines.push_back("signer rows: " + r.summary());
  if (signer.size() == 0)
    throw std::invalid_argument(
        "enrol: the recording yields no usable rows of the model's "
        "classes (" +
        std::to_string(frames.size()) + " frames read)");

  report.result = enrolSigner(*base, base_rows, signer, req.name, req.options);
  for (const std::string& n : report.result.notes) lines.push_back(n);
  report.result.model->save(report.out);
  lines.push_back("adapted model written to " + report.out + " (the base " + req.model +
                  " is unchanged)");
  return report;
}

}  // namespace sign_hand::eval
