// Enrolment from files (the `enrol` tool's ROS-free path, and what its node runs once the
// recording is done): a base model file and the signer's recording (a frame file, as the
// recorder writes it) in, the adapted model written beside the base, never over it.
//
// Base rows (enrolment.h): k-NN and ANBC models carry theirs. An SVM's are read from
// `base_train` or else from the training files its [provenance] names (train_files), looked
// up as given, then against the model's package root (the folder above config/models/), and
// pre-processed with the block and gate options the provenance records.
#pragma once

#include <string>
#include <vector>

#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/eval/enrolment.h"

namespace sign_hand::eval {

struct EnrolmentRequest {
  std::string model;                    // the base model file
  std::vector<std::string> recordings;  // the signer's frame files
  std::string name;                     // the signer: names the adapted model
  std::vector<std::string> base_train;  // SVM: its training files (empty: its provenance)
  std::string out;                      // empty: enrolledModelPath(model, name)
  core::PostureDatasetOptions signer_preprocessing;  // the training defaults
  EnrolmentOptions options;
};

struct EnrolmentReport {
  std::string out;                 // the model written
  std::vector<std::string> lines;  // what was read, dropped, weighted, calibrated; for logs
  EnrolmentResult result;
};

// Throws std::invalid_argument (bad request, no usable rows, the SVM's training data not
// found, an output path that is the base model) or ModelFileError / FrameFileError naming the
// file.
EnrolmentReport enrolFromFiles(const EnrolmentRequest& request);

// What can be checked before anyone signs (the node calls it at start): the name, the output
// path, the base model, and for an SVM that its training files are found. Returns the base
// model's classes. Throws as enrolFromFiles.
std::vector<std::string> checkEnrolmentRequest(const EnrolmentRequest& request);

}  // namespace sign_hand::eval
