// Owning libsvm models and their text form.
//
// libsvm's svm_load_model trusts its input (a corrupt file can crash it), so models are read
// by parseLibsvmModel instead: a strict parser of exactly what svm_save_model writes for the
// models this package trains (C-SVC, linear kernel, probability information), which builds
// the svm_model in the same memory layout svm_load_model does, so libsvm's own predict and
// free functions work on it.
#pragma once

#include <memory>
#include <string>
#include <vector>

struct svm_model;
struct svm_node;

namespace sign_hand::core {

struct LibsvmModelDeleter {
  void operator()(svm_model* model) const;
};
using LibsvmModelPtr = std::unique_ptr<svm_model, LibsvmModelDeleter>;

// libsvm's own text of a model (svm_save_model through a temporary file).
// Throws std::runtime_error if the temporary file cannot be written.
std::string libsvmModelText(const svm_model& model);

// Parses svm_save_model text (`lines`, the first at line `first_line` of `path`) of a C-SVC,
// linear-kernel model with probability estimates over `class_count` classes labelled
// 0..class_count-1 and `dimension` features. Throws ModelFileError "<path>:<line>: why".
LibsvmModelPtr parseLibsvmModel(const std::vector<std::string>& lines, int first_line,
                                const std::string& path, int dimension, int class_count);

// Writes x[0..dimension) as libsvm nodes 1..dimension plus the -1 terminator:
// nodes must hold dimension + 1 entries. Zeros are kept (a dense vector).
void toLibsvmNodes(const double* x, int dimension, svm_node* nodes);

// Routes libsvm's progress chatter (printed to stdout by default) to nowhere.
void silenceLibsvm();

}  // namespace sign_hand::core
