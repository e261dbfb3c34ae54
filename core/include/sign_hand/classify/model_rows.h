// Training rows stored in a model file (k-NN's whole model, ANBC's adaptive anchor): a raw
// block section whose lines are "<class index> <v1> ... <vN>".
#pragma once

#include <string>
#include <vector>

#include "sign_hand/classify/model_file.h"

namespace sign_hand::core {

// rows: labels.size() x dimension, row-major.
std::string formatModelRows(const std::vector<double>& rows, const std::vector<int>& labels,
                            int dimension);
// Parses a raw section written by formatModelRows; `expected_rows` < 0 accepts any count.
// Throws ModelFileError "<file>:<line>: [section] why" for a wrong value count, a class
// index outside [0, classes), a non-finite value or a row count that differs.
void parseModelRows(const ModelSection& section, int dimension, int classes,
                    long long expected_rows, std::vector<double>* rows, std::vector<int>* labels);

}  // namespace sign_hand::core
