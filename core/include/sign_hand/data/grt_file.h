// Data files of the Gesture Recognition Toolkit (GRT, N. Gillian), which the thesis used:
// read and write them so that feature sets made elsewhere can be trained and tested on, and
// ours used in GRT. Formats as GRT's ClassificationData / TimeSeriesClassificationData
// save and load them:
//
//   GRT_LABELLED_CLASSIFICATION_DATA_FILE_V1.0
//   DatasetName: <one word>
//   InfoText: <free text to the end of the line>
//   NumDimensions: <N>
//   TotalNumExamples: <M>              (older files: TotalNumTrainingExamples:)
//   NumberOfClasses: <K>
//   ClassIDsAndCounters:
//   <label>\t<count>\t<class name>     (K lines; GRT's default name is NOT_SET)
//   UseExternalRanges: 0|1
//   <min>\t<max>                       (N lines, only if 1)
//   Data:                              (older files: LabelledTrainingData:)
//   <label>\t<v1>\t...\t<vN>           (M lines)
//
//   GRT_LABELLED_TIME_SERIES_CLASSIFICATION_DATA_FILE_V1.0
//   DatasetName, InfoText, NumDimensions as above
//   TotalNumTrainingExamples: <M>
//   NumberOfClasses: <K>
//   ClassIDsAndCounters:
//   <label>\t<count>                   (K lines; this format has no class names)
//   UseExternalRanges: 0|1  (+ N range lines)
//   LabelledTimeSeriesTrainingData:
//   then per sample:
//   ************TIME_SERIES************
//   ClassID: <label>
//   TimeSeriesLength: <T>
//   TimeSeriesData:
//   <v1>\t...\t<vN>                    (T lines)
//
// CSV forms (GRT's saveDatasetToCSVFile / loadDatasetFromCSVFile; no header row):
//   classification: label,v1,...,vN per row;
//   time series:    sampleIndex,label,v1,...,vN per frame, a new sample whenever the index
//                   changes (GRT writes indices from 1).
//
// Labels are GRT's unsigned class IDs, 0 being GRT's null class. Our datasets name classes;
// the conversions keep a name table: writing a dataset gives class i the label i + 1 and its
// name; reading takes the file's names, or the label number as the name where the file has
// none (NOT_SET, time series, CSV). The time-series format has no name column, so the writer
// also puts "sign_hand_class_names: <label>=<name> ..." at the end of InfoText, which GRT
// reads as plain info text and this reader uses as the name table.
//
// Numbers are written in the shortest form that reads back to the same double. Reading is
// line-based and strict: a wrong header, a missing or misspelt key, a row with the wrong
// number of values, a non-numeric, NaN or infinite value, a negative or non-integer label, a
// truncated file, or counts that disagree with the data throw GrtFileError
// "<file>:<line>: why".
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sign_hand/dynamic/time_series.h"

namespace sign_hand::core {

struct PostureDataset;
struct GestureDataset;

class GrtFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr const char* kGrtClassificationHeader = "GRT_LABELLED_CLASSIFICATION_DATA_FILE_V1.0";
constexpr const char* kGrtTimeSeriesHeader =
    "GRT_LABELLED_TIME_SERIES_CLASSIFICATION_DATA_FILE_V1.0";
constexpr const char* kGrtNotSet = "NOT_SET";

struct GrtClass {
  unsigned label = 0;
  std::string name;  // "" when the file gives none (or NOT_SET)
};

struct GrtRange {
  double min = 0.0, max = 0.0;
};

struct GrtClassificationData {
  std::string dataset_name = kGrtNotSet;
  std::string info_text;
  int dimension = 0;
  std::vector<GrtClass> classes;  // in file order (GRT writes them sorted by label)
  bool use_external_ranges = false;
  std::vector<GrtRange> external_ranges;  // dimension entries when used
  std::vector<unsigned> labels;           // per sample
  std::vector<double> features;           // samples x dimension, row-major

  std::size_t size() const { return labels.size(); }
};

struct GrtTimeSeriesData {
  std::string dataset_name = kGrtNotSet;
  std::string info_text;
  int dimension = 0;
  std::vector<GrtClass> classes;
  bool use_external_ranges = false;
  std::vector<GrtRange> external_ranges;
  std::vector<unsigned> labels;     // per sample
  std::vector<TimeSeries> samples;  // each dimension wide

  std::size_t size() const { return labels.size(); }
};

// GRT's own text formats. Writers throw GrtFileError when the file cannot be written, and
// std::invalid_argument for inconsistent data (label count != rows, a width != dimension,
// non-finite values, a label missing from `classes`).
GrtClassificationData readGrtClassificationFile(const std::string& path);
void writeGrtClassificationFile(const std::string& path, const GrtClassificationData& data);
GrtTimeSeriesData readGrtTimeSeriesFile(const std::string& path);
void writeGrtTimeSeriesFile(const std::string& path, const GrtTimeSeriesData& data);

// GRT's CSV forms. Read: classes in ascending label order, names from the labels.
GrtClassificationData readGrtClassificationCsv(const std::string& path);
void writeGrtClassificationCsv(const std::string& path, const GrtClassificationData& data);
GrtTimeSeriesData readGrtTimeSeriesCsv(const std::string& path);
void writeGrtTimeSeriesCsv(const std::string& path, const GrtTimeSeriesData& data);

// As GRT's load()/save(): the CSV form for a name ending in ".csv", else the GRT format.
GrtClassificationData loadGrtClassification(const std::string& path);
void saveGrtClassification(const std::string& path, const GrtClassificationData& data);
GrtTimeSeriesData loadGrtTimeSeries(const std::string& path);
void saveGrtTimeSeries(const std::string& path, const GrtTimeSeriesData& data);

// Conversions (see the name table above). To our datasets: class order = the file's class
// order; `feature_name` names the feature (GRT files do not), units "unknown"; subjects are
// "grt". Throws std::invalid_argument for class names that repeat or contain whitespace.
PostureDataset toPostureDataset(const GrtClassificationData& data,
                                const std::string& feature_name = "grt_features");
GrtClassificationData fromPostureDataset(const PostureDataset& data,
                                         const std::string& dataset_name = kGrtNotSet,
                                         const std::string& info_text = "");
GestureDataset toGestureDataset(const GrtTimeSeriesData& data,
                                const std::string& feature_name = "grt_features");
GrtTimeSeriesData fromGestureDataset(const GestureDataset& data,
                                     const std::string& dataset_name = kGrtNotSet,
                                     const std::string& info_text = "");

// Class names for a GRT class table: the name, or the label number where there is none.
std::vector<std::string> grtClassNames(const std::vector<GrtClass>& classes);

}  // namespace sign_hand::core
