// The stripe's row on a calibration target, and the samples file that keeps it.
#include "core/laser/target_row.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "calibration/samples_file.h"
#include "tests/support/temp_dir.h"

namespace lintel {
namespace {

StripeProfile Profile(int width) {
  StripeProfile p;
  p.row.assign(size_t(width), std::nanf(""));
  p.status.assign(size_t(width), StripeStatus::kNone);
  p.confidence.assign(size_t(width), 0);
  p.peak.assign(size_t(width), 0);
  return p;
}

void Put(StripeProfile* p, int x, float row) {
  p->row[size_t(x)] = row;
  p->status[size_t(x)] = StripeStatus::kFound;
}

TEST(TargetRow, TheWidestFlatRunIsTheTargetTrimmedAtItsCorners) {
  StripeProfile p = Profile(640);
  for (int x = 0; x < 100; ++x)
    Put(&p, x, 300 + 0.5f * float(x));              // a side wall: sloped, 0.5 px a column
  for (int x = 100; x < 110; ++x) Put(&p, x, 260);  // a short flat bit
  for (int x = 200; x < 400; ++x) Put(&p, x, 312.0f + 0.1f * float(x % 3));  // the target
  const auto span = WidestFlatRun(p, 0.3);
  ASSERT_TRUE(span);
  EXPECT_EQ(span->first, 220);
  EXPECT_EQ(span->last, 379);
  const TargetRow r = MeasureTargetRow(p, std::nullopt);
  EXPECT_TRUE(r.error.empty()) << r.error;
  EXPECT_NEAR(r.row, 312.1, 1e-4);
  EXPECT_EQ(r.columns, 160);
  // Columns given by hand win, and too few stripe columns there is an error that says so.
  const TargetRow small = MeasureTargetRow(p, ColumnSpan{100, 115});
  EXPECT_NE(small.error.find("found in 10 of columns 100-115"), std::string::npos) << small.error;
  EXPECT_NE(MeasureTargetRow(Profile(640), std::nullopt).error.find("no flat laser stripe"),
            std::string::npos);
}

TEST(TargetRow, PairsCombineByMedianWhenMostOfThemGaveARow) {
  TargetRow bad;
  bad.error = "no stripe";
  auto good = [](double row, int columns) {
    TargetRow r;
    r.row = row;
    r.columns = columns;
    return r;
  };
  const CombinedRow c = CombinePairRows({good(310, 150), bad, good(312, 140), good(311.5, 160)});
  EXPECT_TRUE(c.error.empty());
  EXPECT_DOUBLE_EQ(c.row, 311.5);
  EXPECT_EQ(c.columns, 140);
  EXPECT_EQ(c.valid, 3);
  const CombinedRow half = CombinePairRows({good(310, 150), bad});
  EXPECT_NE(half.error.find("1 of 2 laser pairs gave a row: no stripe"), std::string::npos)
      << half.error;
}

TEST(SamplesFile, RoundTripsWithItsFramesAndRefusesABadOneNamingTheSample) {
  namespace fs = std::filesystem;
  const test::TempDir tmp("samples");
  const fs::path& dir = tmp.path();
  const std::string path = (dir / "s.json").string();
  calibration::SamplesFile f;
  calibration::StoredSample s;
  s.sample = {1.2, 375.25, 180};
  s.span_first = 230;
  s.span_last = 410;
  s.sonar_m = 1.21;
  s.source = "sim:calibration";
  cv::Mat off(480, 640, CV_8UC3, cv::Scalar(10, 20, 30)), on = off.clone();
  on.row(375).setTo(cv::Scalar(0, 0, 255));
  std::string error;
  ASSERT_TRUE(calibration::SavePairFrames(path, 1, {{off, on}}, &s, &error)) << error;
  s.pairs[0].row = 375.25;
  f.samples.push_back(s);
  ASSERT_TRUE(calibration::SaveSamplesFile(path, f, &error)) << error;
  const auto back = calibration::LoadSamplesFile(path, false, &error);
  ASSERT_TRUE(back) << error;
  ASSERT_EQ(back->samples.size(), 1u);
  const calibration::StoredSample& b = back->samples[0];
  EXPECT_EQ(b.sample.distance_m, 1.2);
  EXPECT_EQ(b.sample.row, 375.25);
  EXPECT_EQ(b.span_first, 230);
  EXPECT_EQ(b.sonar_m, 1.21);
  ASSERT_EQ(b.pairs.size(), 1u);
  EXPECT_EQ(b.pairs[0].on, "s.json.frames/s01-p1-on.png");
  const cv::Mat read = calibration::LoadStoredFrame(path, b.pairs[0].on);
  ASSERT_FALSE(read.empty());
  EXPECT_EQ(cv::norm(read, on, cv::NORM_INF), 0);
  // A second sample's frames never overwrite the first one's.
  calibration::StoredSample t;
  ASSERT_TRUE(calibration::SavePairFrames(path, 1, {{off, on}}, &t, &error)) << error;
  EXPECT_EQ(t.pairs[0].on, "s.json.frames/s02-p1-on.png");
  // A missing file is empty only for appending; a bad sample is named.
  EXPECT_FALSE(calibration::LoadSamplesFile((dir / "none.json").string(), false, &error));
  EXPECT_TRUE(calibration::LoadSamplesFile((dir / "none.json").string(), true, &error));
  std::ofstream(dir / "bad.json")
      << R"({"samples": [{"distance_m": 1.0, "row": 300}, {"row": 290}]})";
  EXPECT_FALSE(calibration::LoadSamplesFile((dir / "bad.json").string(), false, &error));
  EXPECT_NE(error.find("sample 2"), std::string::npos) << error;
}

}  // namespace
}  // namespace lintel
