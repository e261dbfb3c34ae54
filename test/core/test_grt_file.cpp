// GRT data files (grt_file.h): literal files as GRT writes them are read; write-then-read
// round trips are exact for both formats and both CSV forms; conversions to and from our
// datasets keep class names; malformed input fails with the exact "<file>:<line>: why".
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <sstream>

#include "sign_hand/data/grt_file.h"
#include "sign_hand/data/posture_dataset.h"
#include "sign_hand/dynamic/gesture_dataset.h"
#include "test_util.h"

using namespace sign_hand::core;
using sign_hand::test::replaced;
using sign_hand::test::tempPath;
using sign_hand::test::writeAll;

namespace {

// As GRT's ClassificationData::saveDatasetToFile writes it (tabs; "InfoText: " and
// "ClassIDsAndCounters: " with their trailing space).
const char* kClassificationText =
    "GRT_LABELLED_CLASSIFICATION_DATA_FILE_V1.0\n"  // 1
    "DatasetName: Postures\n"                       // 2
    "InfoText: recorded with the Leap \n"           // 3
    "NumDimensions: 3\n"                            // 4
    "TotalNumExamples: 4\n"                         // 5
    "NumberOfClasses: 2\n"                          // 6
    "ClassIDsAndCounters: \n"                       // 7
    "1\t2\tA\n"                                     // 8
    "2\t2\tNOT_SET\n"                               // 9
    "UseExternalRanges: 0\n"                        // 10
    "Data:\n"                                       // 11
    "1\t0.1\t0.2\t0.3\n"                            // 12
    "2\t1.5\t-2\t3e-05\n"                           // 13
    "1\t0.11\t0.21\t0.31\n"                         // 14
    "2\t1.4\t-2.1\t0\n";                            // 15

// As TimeSeriesClassificationData::saveDatasetToFile writes it.
const char* kTimeSeriesText =
    "GRT_LABELLED_TIME_SERIES_CLASSIFICATION_DATA_FILE_V1.0\n"  // 1
    "DatasetName: NOT_SET\n"                                    // 2
    "InfoText: \n"                                              // 3
    "NumDimensions: 2\n"                                        // 4
    "TotalNumTrainingExamples: 2\n"                             // 5
    "NumberOfClasses: 2\n"                                      // 6
    "ClassIDsAndCounters: \n"                                   // 7
    "1\t1\n"                                                    // 8
    "3\t1\n"                                                    // 9
    "UseExternalRanges: 0\n"                                    // 10
    "LabelledTimeSeriesTrainingData:\n"                         // 11
    "************TIME_SERIES************\n"                     // 12
    "ClassID: 3\n"                                              // 13
    "TimeSeriesLength: 3\n"                                     // 14
    "TimeSeriesData: \n"                                        // 15
    "1\t2\n"                                                    // 16
    "3\t4\n"                                                    // 17
    "5\t6\n"                                                    // 18
    "************TIME_SERIES************\n"                     // 19
    "ClassID: 1\n"                                              // 20
    "TimeSeriesLength: 2\n"                                     // 21
    "TimeSeriesData: \n"                                        // 22
    "-1\t0.5\n"                                                 // 23
    "0\t0\n";                                                   // 24

std::string classificationError(const std::string& text) {
  const std::string path = tempPath("bad.grt");
  writeAll(path, text);
  try {
    readGrtClassificationFile(path);
  } catch (const GrtFileError& e) {
    return e.what();
  }
  return "";
}

std::string timeSeriesError(const std::string& text) {
  const std::string path = tempPath("bad_ts.grt");
  writeAll(path, text);
  try {
    readGrtTimeSeriesFile(path);
  } catch (const GrtFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(GrtFile, ReadsAClassificationFileAsGrtWritesIt) {
  const std::string path = tempPath("postures.grt");
  writeAll(path, kClassificationText);
  const GrtClassificationData d = readGrtClassificationFile(path);
  EXPECT_EQ(d.dataset_name, "Postures");
  EXPECT_EQ(d.info_text, "recorded with the Leap");
  EXPECT_EQ(d.dimension, 3);
  ASSERT_EQ(d.classes.size(), 2u);
  EXPECT_EQ(d.classes[0].label, 1u);
  EXPECT_EQ(d.classes[0].name, "A");
  EXPECT_EQ(d.classes[1].name, "");  // NOT_SET
  EXPECT_EQ(d.labels, (std::vector<unsigned>{1, 2, 1, 2}));
  EXPECT_EQ(d.features,
            (std::vector<double>{0.1, 0.2, 0.3, 1.5, -2, 3e-05, 0.11, 0.21, 0.31, 1.4, -2.1, 0}));
  // Names: the file's, or the label number where it has none.
  const PostureDataset p = toPostureDataset(d, "thesis_distances_9d");
  EXPECT_EQ(p.class_names, (std::vector<std::string>{"A", "2"}));
  EXPECT_EQ(p.labels, (std::vector<int>{0, 1, 0, 1}));
  EXPECT_EQ(p.dimension, 3);
  EXPECT_EQ(p.feature_name, "thesis_distances_9d");
  EXPECT_DOUBLE_EQ(p.row(1)[2], 3e-05);
}

TEST(GrtFile, ReadsATimeSeriesFileAsGrtWritesIt) {
  const std::string path = tempPath("gestures.grt");
  writeAll(path, kTimeSeriesText);
  const GrtTimeSeriesData d = readGrtTimeSeriesFile(path);
  EXPECT_EQ(d.dimension, 2);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d.labels, (std::vector<unsigned>{3, 1}));
  EXPECT_EQ(d.samples[0].length(), 3);
  EXPECT_EQ(d.samples[0].data, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(d.samples[1].data, (std::vector<double>{-1, 0.5, 0, 0}));
  const GestureDataset g = toGestureDataset(d);
  EXPECT_EQ(g.class_names, (std::vector<std::string>{"1", "3"}));
  EXPECT_EQ(g.labels, (std::vector<int>{1, 0}));
}

TEST(GrtFile, OlderKeysAreAccepted) {
  const std::string path = tempPath("old.grt");
  writeAll(path,
           replaced(replaced(kClassificationText, "TotalNumExamples:", "TotalNumTrainingExamples:"),
                    "Data:", "LabelledTrainingData:"));
  EXPECT_EQ(readGrtClassificationFile(path).size(), 4u);
}

TEST(GrtFile, ClassificationRoundTripIsExact) {
  PostureDataset p;
  p.feature_name = "f";
  p.dimension = 4;  // any number of dimensions
  p.class_names = {"0", "9", "B"};
  const double rows[5][4] = {{0.0123456789012345, -1e-300, 1e300, 0},
                             {1, 2, 3, 4},
                             {-0.5, 0.25, 1.0 / 3.0, 2.0 / 7.0},
                             {5, 6, 7, 8},
                             {0.1, 0.2, 0.3, 0.4}};
  const int labels[5] = {2, 0, 1, 2, 0};
  for (int i = 0; i < 5; ++i) p.add(rows[i], labels[i], "s1");
  GrtClassificationData d = fromPostureDataset(p, "my data", "two\nlines");
  d.use_external_ranges = true;
  d.external_ranges = {{0, 1}, {-1, 1}, {0, 10}, {2, 3}};
  for (const std::string name : {"round.grt", "round.csv"}) {
    const std::string path = tempPath(name);
    saveGrtClassification(path, d);
    const GrtClassificationData back = loadGrtClassification(path);
    EXPECT_EQ(back.labels, d.labels);
    EXPECT_EQ(back.features, d.features);
    EXPECT_EQ(back.dimension, 4);
    if (name == "round.grt") {
      EXPECT_EQ(back.dataset_name, "my_data");
      EXPECT_EQ(back.info_text, "two lines");
      EXPECT_TRUE(back.use_external_ranges);
      EXPECT_EQ(back.external_ranges[2].max, 10);
      const PostureDataset q = toPostureDataset(back, "f");
      EXPECT_EQ(q.class_names, p.class_names);
      EXPECT_EQ(q.labels, p.labels);
      EXPECT_EQ(q.features, p.features);
    } else {
      // CSV carries no names: the labels (1..3) name the classes.
      EXPECT_EQ(grtClassNames(back.classes), (std::vector<std::string>{"1", "2", "3"}));
    }
  }
}

TEST(GrtFile, TimeSeriesRoundTripKeepsNamesThroughInfoText) {
  GestureDataset g;
  g.feature_name = "gesture_directions_21d";
  g.dimension = 3;
  g.class_names = {"hello", "no", "yes"};
  for (int s = 0; s < 4; ++s) {
    TimeSeries t(0, 3);
    for (int f = 0; f < 2 + s; ++f) {
      const double v[3] = {s + 0.1 * f, -f / 3.0, 1e-7 * s};
      t.append(v);
    }
    g.add(t, s % 3);
  }
  const GrtTimeSeriesData d = fromGestureDataset(g, "gestures", "simulated");
  for (const std::string name : {"ts.grt", "ts.csv"}) {
    const std::string path = tempPath(name);
    saveGrtTimeSeries(path, d);
    const GrtTimeSeriesData back = loadGrtTimeSeries(path);
    ASSERT_EQ(back.size(), 4u);
    EXPECT_EQ(back.labels, d.labels);
    for (int s = 0; s < 4; ++s) EXPECT_EQ(back.samples[s].data, d.samples[s].data);
    if (name == "ts.grt") {
      EXPECT_EQ(back.info_text, "simulated");
      const GestureDataset h = toGestureDataset(back, g.feature_name);
      EXPECT_EQ(h.class_names, g.class_names);
      EXPECT_EQ(h.labels, g.labels);
    }
  }
}

TEST(GrtFile, ReadsGrtCsvForms) {
  const std::string c = tempPath("plain.csv");
  writeAll(c, "2,0.5,1\n1,0.25,-1\n\n2,1,1\n");
  const GrtClassificationData d = readGrtClassificationCsv(c);
  EXPECT_EQ(d.dimension, 2);
  EXPECT_EQ(d.labels, (std::vector<unsigned>{2, 1, 2}));
  EXPECT_EQ(grtClassNames(d.classes), (std::vector<std::string>{"1", "2"}));
  const std::string t = tempPath("series.csv");
  writeAll(t, "1,4,0.1,0.2\n1,4,0.3,0.4\n2,1,9,9\n");
  const GrtTimeSeriesData s = readGrtTimeSeriesCsv(t);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s.samples[0].length(), 2);
  EXPECT_EQ(s.labels, (std::vector<unsigned>{4, 1}));
}

TEST(GrtFile, MalformedClassificationFilesNameFileAndLine) {
  const std::string p = tempPath("bad.grt");
  const std::string text = kClassificationText;
  EXPECT_EQ(classificationError(text), "");
  EXPECT_EQ(classificationError(
                replaced(text, "GRT_LABELLED_CLASSIFICATION", "GRT_LABELED_CLASSIFICATION")),
            p + ":1: not a GRT file: expected 'GRT_LABELLED_CLASSIFICATION_DATA_FILE_V1.0', found "
                "'GRT_LABELED_CLASSIFICATION_DATA_FILE_V1.0'");
  EXPECT_EQ(classificationError(replaced(text, "NumberOfClasses:", "NumClasses:")),
            p + ":6: expected 'NumberOfClasses:', found 'NumClasses: 2'");
  EXPECT_EQ(classificationError(replaced(text, "NumDimensions: 3", "NumDimensions: three")),
            p + ":4: NumDimensions: 'three' is not an integer");
  EXPECT_EQ(classificationError(replaced(text, "2\t1.5\t-2\t3e-05", "2\t1.5\t-2")),
            p + ":13: data row needs a label and 3 values, has 3 words");
  EXPECT_EQ(classificationError(replaced(text, "0.21", "nan")),
            p + ":14: value 2: 'nan' is not a finite number");
  EXPECT_EQ(classificationError(replaced(text, "0.21", "0.2x")),
            p + ":14: value 2: '0.2x' is not a finite number");
  EXPECT_EQ(classificationError(replaced(text, "1\t0.11", "7\t0.11")),
            p + ":14: class label 7 is not in ClassIDsAndCounters");
  EXPECT_EQ(classificationError(replaced(text, "1\t0.11", "-1\t0.11")),
            p + ":14: class label -1 is outside [0, 4294967295]");
  // Truncated: the last row missing.
  EXPECT_EQ(classificationError(replaced(text, "2\t1.4\t-2.1\t0\n", "")),
            p + ":14: truncated: 4 samples announced, the file ends after 3");
  // Truncated in the header.
  EXPECT_EQ(classificationError(text.substr(0, text.find("UseExternalRanges"))),
            p + ":9: truncated: file ends where 'UseExternalRanges:' was expected");
  // One row too many.
  EXPECT_EQ(classificationError(text + "1\t0\t0\t0\n"),
            p + ":16: more data rows than TotalNumExamples (4)");
  // Per-class counts that disagree with the data.
  EXPECT_EQ(classificationError(replaced(text, "1\t2\tA", "1\t3\tA")),
            p + ":8: class 1 announces 3 samples, the data holds 2");
  EXPECT_EQ(classificationError(replaced(text, "2\t2\tNOT_SET", "1\t2\tNOT_SET")),
            p + ":9: class label 1 is listed twice");
  EXPECT_EQ(classificationError(""), p + ": empty file (not a GRT data file)");
}

TEST(GrtFile, MalformedTimeSeriesFilesNameFileAndLine) {
  const std::string p = tempPath("bad_ts.grt");
  const std::string text = kTimeSeriesText;
  EXPECT_EQ(timeSeriesError(text), "");
  EXPECT_EQ(timeSeriesError(replaced(text, "TimeSeriesLength: 3", "TimeSeriesLength: 4")),
            p + ":19: time series row needs 2 values, has 1 (the series is shorter than its "
                "TimeSeriesLength)");
  EXPECT_EQ(timeSeriesError(replaced(text, "3\t4\n", "3\t4\t5\n")),
            p + ":17: time series row needs 2 values, has 3");
  EXPECT_EQ(timeSeriesError(replaced(text, "5\t6", "5\tinf")),
            p + ":18: value 2: 'inf' is not a finite number");
  EXPECT_EQ(timeSeriesError(replaced(text, "ClassID: 1", "ClassId: 1")),
            p + ":20: expected 'ClassID:', found 'ClassId: 1'");
  EXPECT_EQ(
      timeSeriesError(replaced(text, "TotalNumTrainingExamples: 2", "TotalNumTrainingExamples: 3")),
      p + ":24: truncated: 3 time series announced, the file ends after 2");
  EXPECT_EQ(timeSeriesError(replaced(text, "3\t1\n", "3\t2\n")),
            p + ":9: class 3 announces 2 samples, the data holds 1");
  EXPECT_EQ(timeSeriesError(kClassificationText),
            p + ":1: not a GRT file: expected "
                "'GRT_LABELLED_TIME_SERIES_CLASSIFICATION_DATA_FILE_V1.0', found "
                "'GRT_LABELLED_CLASSIFICATION_DATA_FILE_V1.0'");
}

TEST(GrtFile, MalformedCsvNamesFileAndLine) {
  const std::string p = tempPath("bad.csv");
  auto error = [&](const std::string& text, bool series) -> std::string {
    writeAll(p, text);
    try {
      if (series)
        readGrtTimeSeriesCsv(p);
      else
        readGrtClassificationCsv(p);
    } catch (const GrtFileError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error("1,0.5,1\n2,0.5\n", false), p + ":2: row has 2 fields, the first row 3");
  EXPECT_EQ(error("1,0.5,1\nx,0.5,2\n", false),
            p + ":2: class label 'x' is not an unsigned integer");
  EXPECT_EQ(error("1,0.5,1\n1,,2\n", false), p + ":2: value 1: '' is not a finite number");
  EXPECT_EQ(error("1,0.5\n1,nan\n", false), p + ":2: value 1: 'nan' is not a finite number");
  EXPECT_EQ(error("\n\n", false), p + ": no data rows");
  EXPECT_EQ(error("1,2,0.5\n1,3,0.5\n", true), p + ":2: class label changes within sample 1");
  EXPECT_EQ(error("1,2\n", true),
            p + ":1: a row needs a sample index, a label and at least one value, has 2 fields");
}

TEST(GrtFile, WritersRefuseInconsistentData) {
  GrtClassificationData d;
  d.dimension = 2;
  d.classes = {{1, "A"}};
  d.labels = {1, 2};
  d.features = {0, 0, 1, 1};
  EXPECT_THROW(writeGrtClassificationFile(tempPath("x.grt"), d), std::invalid_argument);
  d.labels = {1};
  EXPECT_THROW(writeGrtClassificationFile(tempPath("x.grt"), d), std::invalid_argument);
  d.labels = {1, 1};
  d.features[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(writeGrtClassificationFile(tempPath("x.grt"), d), std::invalid_argument);
}
