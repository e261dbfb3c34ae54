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

// The pair of sections a classifier that keeps its training rows writes last:
//   [training] samples <N>     then the raw [rows] block (formatModelRows).
void writeTrainingRows(ModelFileWriter& writer, const std::vector<double>& rows,
                       const std::vector<int>& labels, int dimension);
// Reads them back: `samples` at least `min_samples`, exactly that many rows, and at least
// `min_per_class` rows for every class (a class without its rows could never be predicted,
// or ANBC's adaptive refit has nothing to start from). Throws ModelFileError naming the file,
// the line and the class.
void readTrainingRows(const ModelFileReader& file, int dimension,
                      const std::vector<std::string>& class_names, long long min_samples,
                      int min_per_class, std::vector<double>* rows, std::vector<int>* labels);

}  // namespace sign_hand::core
