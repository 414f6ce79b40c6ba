// Ceres calibration of the laser model from samples of the synthetic world, whose true
// parameters are known: accuracy, honest uncertainty, gates and bad samples.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/laser_calibration.h"
#include "core/laser/laser_frame.h"
#include "core/params/param_table.h"
#include "core/simlab/sim_capture.h"
#include "core/util/angles.h"

namespace lintel {
namespace {

constexpr double kDeg = DegToRad(1);
const std::vector<double> kDistances(std::begin(kSimCalibrationDistances),
                                     std::end(kSimCalibrationDistances));

calibration::Report CalibrateSim(unsigned first_seed) {
  std::vector<LaserCalibration::Sample> samples;
  std::string error;
  for (size_t i = 0; i < kDistances.size(); ++i)
    samples.push_back(*CaptureSimSample(kDistances[i], first_seed + unsigned(i),
                                        MakePreset(Preset::kDefault).stripe, &error));
  calibration::Options o;
  o.initial = SimTrueModel();
  o.initial.theta = 0;   // the nominal mount
  o.initial.fy *= 1.05;  // a rough focal length
  return calibration::Calibrate(samples, o);
}

TEST(Calibration, RecoversTheRenderersParametersWithinTheirUncertainty) {
  const calibration::Report r = CalibrateSim(100);
  ASSERT_TRUE(r.accepted) << r.Text();
  const LaserModel truth = SimTrueModel();
  const auto& c = r.calibration;
  EXPECT_LE(std::abs(c.model.fy - truth.fy), 2 * std::sqrt(c.covariance[0])) << r.Text();
  EXPECT_LE(std::abs(c.model.cy - truth.cy), 2 * std::sqrt(c.covariance[4])) << r.Text();
  EXPECT_LE(std::abs(c.model.theta - truth.theta), 2 * std::sqrt(c.covariance[8])) << r.Text();
  EXPECT_EQ(c.model.baseline, 0.305);  // measured, never fitted
  EXPECT_LT(c.rms_px, 0.5);
  EXPECT_EQ(r.loo_error_mm.size(), kDistances.size());
  EXPECT_FALSE(r.hint.empty());
}

TEST(Calibration, RangeWithinOnePercentFromOneToThreeMetres) {
  const calibration::Report r = CalibrateSim(100);
  ASSERT_TRUE(r.accepted);
  double sq = 0;
  int n = 0;
  std::string error;
  for (double z = 1.0; z <= 3.001; z += 0.25) {
    const auto s =
        CaptureSimSample(z, 500 + unsigned(n), MakePreset(Preset::kDefault).stripe, &error);
    const auto p = r.calibration.model.Point(r.calibration.model.cx, s->row);
    ASSERT_TRUE(p);
    sq += std::pow(((*p)[1] - z) / z, 2);
    ++n;
  }
  EXPECT_LT(std::sqrt(sq / n), 0.01);
}

TEST(Calibration, ReportedSigmaMatchesTheActualErrorOverManyCalibrations) {
  // 20 calibrations from independent noise: the true range at 2 m should fall within the
  // reported 1 sigma about 68% of the time, and the true parameters likewise.
  int within = 0, params_within = 0, params = 0;
  const LaserModel truth = SimTrueModel();
  const int runs = 20;
  for (int k = 0; k < runs; ++k) {
    const calibration::Report r = CalibrateSim(1000 + unsigned(k) * 17);
    ASSERT_TRUE(r.solved);
    const auto& c = r.calibration;
    const auto p = c.model.Point(c.model.cx, truth.Row(2.0));
    within += std::abs((*p)[1] - 2.0) <= c.SigmaZ(2.0);
    params_within += std::abs(c.model.fy - truth.fy) <= std::sqrt(c.covariance[0]);
    params_within += std::abs(c.model.cy - truth.cy) <= std::sqrt(c.covariance[4]);
    params_within += std::abs(c.model.theta - truth.theta) <= std::sqrt(c.covariance[8]);
    params += 3;
  }
  std::printf("range at 2 m within 1 sigma: %d of %d; parameters within 1 sigma: %d of %d\n",
              within, runs, params_within, params);
  EXPECT_GE(within, 8);  // 68% of 20 is 13.6; a binomial 95% band is about 9 to 18
  EXPECT_LE(within, 19);
  EXPECT_GE(params_within, 28);  // of 60
  // (the marginal sigmas of the correlated cy and theta are conservative: more than 68% within)
}

TEST(Calibration, BadSamplesAreExplainedAndGatesSayWhatIsMissing) {
  std::vector<LaserCalibration::Sample> ok = {{1.0, 375.0, 100}};
  EXPECT_NE(calibration::SampleProblem({0.0, 300, 100}, ok)->find("outside 0.3 to 10 m"),
            std::string::npos);
  EXPECT_NE(calibration::SampleProblem({100.0, 300, 100}, ok)->find("typed in cm or mm"),
            std::string::npos);
  EXPECT_NE(calibration::SampleProblem({2.0, std::nan(""), 0}, ok)->find("no laser stripe"),
            std::string::npos);
  EXPECT_NE(calibration::SampleProblem({1.002, 375.1, 100}, ok)->find("exists already"),
            std::string::npos);
  EXPECT_FALSE(calibration::SampleProblem({2.0, 319.0, 100}, ok));
  // Four samples over a short span: it fits, but the gates refuse it and say why.
  std::vector<LaserCalibration::Sample> few;
  std::string error;
  for (double z : {1.0, 1.2, 1.4, 1.6})
    few.push_back(*CaptureSimSample(z, 7, MakePreset(Preset::kDefault).stripe, &error));
  calibration::Options o;
  o.initial = SimTrueModel();
  const calibration::Report r = calibration::Calibrate(few, o);
  EXPECT_TRUE(r.solved);
  EXPECT_FALSE(r.accepted);
  const std::string text = r.Text();
  EXPECT_NE(text.find("FAIL  samples: 4 distances (need 6)"), std::string::npos) << text;
  EXPECT_NE(text.find("FAIL  span"), std::string::npos) << text;
  EXPECT_NE(r.hint.find("sample next at about"), std::string::npos) << r.hint;
  // The hint never names a distance already sampled (4.2 m was, "about 4.0 m" was the old
  // advice), nor a gain too small to see.
  std::vector<LaserCalibration::Sample> full;
  for (double z : kSimCalibrationDistances)
    full.push_back(*CaptureSimSample(z, 7, MakePreset(Preset::kDefault).stripe, &error));
  const calibration::Report all = calibration::Calibrate(full, o);
  ASSERT_TRUE(all.accepted);
  const auto at = all.hint.find("about ");
  if (at != std::string::npos) {
    const double z = std::stod(all.hint.substr(at + 6));
    for (double d : kSimCalibrationDistances) EXPECT_GE(std::abs(z - d), 0.15) << all.hint;
  } else {
    EXPECT_NE(all.hint.find("cover 1-3 m well"), std::string::npos) << all.hint;
  }
  EXPECT_EQ(all.hint.find("from 0.1 to 0.1 mm"), std::string::npos) << all.hint;
  EXPECT_FALSE(calibration::Calibrate({}, o).solved);
}

TEST(Calibration, CancelStopsTheSolver) {
  std::vector<LaserCalibration::Sample> samples;
  std::string error;
  for (double z : kDistances)
    samples.push_back(*CaptureSimSample(z, 3, MakePreset(Preset::kDefault).stripe, &error));
  calibration::Options o;
  o.initial = SimTrueModel();
  o.initial.fy = 800;  // far away, so it takes more than one iteration
  o.progress = [](int iteration) { return iteration < 1; };
  const calibration::Report r = calibration::Calibrate(samples, o);
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.accepted);
}

}  // namespace
}  // namespace lintel
