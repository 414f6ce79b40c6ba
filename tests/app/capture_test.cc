// `calibrate --capture` end to end: the real binary in a child process captures laser pairs
// of the synthetic target through its controller on a pty (the simulated devices run here, so
// the test reads the simulated laser's own state), appends the samples with their frames, and
// `calibrate --samples` fits and saves them.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "core/laser/laser_frame.h"
#include "core/protocol/controller_protocol.h"
#include "core/record/recording.h"
#include "core/sim/calibration_target.h"
#include "core/sim/device_server.h"
#include "core/simlab/sim_capture.h"
#include "core/sources/sim_source.h"
#include "tests/support/run_binary.h"
#include "tests/support/temp_dir.h"

namespace lintel {
namespace {

namespace fs = std::filesystem;

using test::Outcome;
using test::ReadFile;

class CaptureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    tmp_.emplace("capture");
    dir_ = tmp_->path();
    samples_ = (dir_ / "samples.json").string();
  }
  void TearDown() override { tmp_.reset(); }

  Outcome Lintel(const std::vector<std::string>& args) { return test::RunLintel(args, dir_); }

  // The simulated controller on a pty, its sonars facing the target at `distance_m`.
  std::unique_ptr<sim::DeviceServer> Devices(double distance_m, const std::string& name) {
    std::string error;
    auto server = sim::DeviceServer::Start(
        {(dir_ / name).string(), sim::CalibrationTargetScene(distance_m), {}, ""}, &error);
    EXPECT_TRUE(server) << error;
    return server;
  }

  Outcome Capture(double distance_m, const sim::DeviceServer& server, int pairs) {
    return Lintel({"--no-gui", "calibrate", "--capture", "--distance", std::to_string(distance_m),
                   "--append", samples_, "--pairs", std::to_string(pairs), "--source",
                   "sim:calibration", "--sim-link", server.link_dir()});
  }

  std::optional<test::TempDir> tmp_;  // removed with the test
  fs::path dir_;
  std::string samples_;
};

TEST_F(CaptureTest, EightDistancesCapturedThroughTheControllerFitTheTrueCamera) {
  const double distances[] = {0.8, 1.2, 1.6, 2.0, 2.5, 3.0, 3.6, 4.2};
  constexpr int kPairs = 3;
  int n = 0;
  for (double d : distances) {
    auto server = Devices(d, "dev" + std::to_string(n++));
    ASSERT_TRUE(server);
    const Outcome c = Capture(d, *server, kPairs);
    ASSERT_EQ(c.exit_code, 0) << c.out << c.err;
    EXPECT_NE(c.out.find("appended to"), std::string::npos) << c.out;
    // The simulated laser itself: lit once per pair, briefly, and off between pairs and at the end.
    const auto spans = server->LaserSpans();
    EXPECT_EQ(spans.size(), size_t(kPairs)) << "at " << d << " m";
    for (const auto& [on, off] : spans) {
      EXPECT_GE(off, on) << "the laser is still on after the capture at " << d << " m";
      EXPECT_LT(off - on, 0.7) << "a pair kept the laser on for " << off - on << " s";
    }
    EXPECT_FALSE(server->Rig().laser_on);
    // The front sonar agrees with the typed distance: no warning.
    EXPECT_EQ(c.err.find("front sonar"), std::string::npos) << c.err;
  }
  const auto file = nlohmann::json::parse(ReadFile(samples_));
  ASSERT_EQ(file["samples"].size(), 8u);
  // Each sample keeps its pairs' rows and frames: an on frame that differs from its off frame.
  const auto& first = file["samples"][0];
  ASSERT_EQ(first["pairs"].size(), size_t(kPairs));
  EXPECT_NEAR(first["sonar_m"].get<double>(), 0.8, 0.03);
  const cv::Mat on = cv::imread((dir_ / first["pairs"][0]["on"].get<std::string>()).string());
  const cv::Mat off = cv::imread((dir_ / first["pairs"][0]["off"].get<std::string>()).string());
  ASSERT_FALSE(on.empty());
  ASSERT_EQ(on.size(), off.size());
  EXPECT_GT(cv::norm(on, off, cv::NORM_L1), 1000.0);

  const std::string config = (dir_ / "chair.json").string();
  const Outcome fit =
      Lintel({"--no-gui", "calibrate", "--samples", samples_, "--save-calibration", config});
  ASSERT_EQ(fit.exit_code, 0) << fit.out << fit.err;
  const auto model = nlohmann::json::parse(ReadFile(config))["calibration"]["model"];
  const LaserModel truth = SimTrueModel();
  EXPECT_NEAR(model["fy"].get<double>(), truth.fy, 0.005 * truth.fy);
  EXPECT_NEAR(model["cy"].get<double>(), truth.cy, 2.0);
}

// Issue 29, item 8: two captures appending to one samples file at once both land, each with
// its own frames (the file is locked, and read again, for the append).
TEST_F(CaptureTest, TwoCapturesAtOnceBothAppend) {
  auto near = Devices(1.2, "near");
  auto far = Devices(2.0, "far");
  ASSERT_TRUE(near && far);
  // Two captures, two simulated controllers and this test on a 2-core machine that may be
  // running other tests: a controller's confirmation of the laser can take longer than the
  // default pair's 250 ms (seen: "did not confirm the laser on within 250 ms"). That limit is
  // loop.verify_timeout_ms; this test is about the appends, so it allows 1.5 s.
  auto start = [&](double d, const sim::DeviceServer& server, const std::string& sub) {
    fs::create_directories(dir_ / sub);
    return test::StartLintel(
        {"--no-gui", "--set", "loop.verify_timeout_ms=1500", "calibrate", "--capture", "--distance",
         std::to_string(d), "--append", samples_, "--pairs", "2", "--source", "sim:calibration",
         "--sim-link", server.link_dir()},
        dir_ / sub);
  };
  const pid_t a = start(1.2, *near, "a"), b = start(2.0, *far, "b");
  EXPECT_EQ(test::WaitExit(a), 0) << ReadFile(dir_ / "a" / "stderr.txt");
  EXPECT_EQ(test::WaitExit(b), 0) << ReadFile(dir_ / "b" / "stderr.txt");
  const auto j = nlohmann::json::parse(ReadFile(samples_));
  ASSERT_EQ(j["samples"].size(), 2u) << j.dump();
  std::set<std::string> frames;
  for (const auto& s : j["samples"])
    for (const auto& p : s["pairs"]) {
      frames.insert(p["off"].get<std::string>());
      EXPECT_TRUE(fs::exists(dir_ / p["off"].get<std::string>()));
    }
  EXPECT_EQ(frames.size(), 4u) << "each sample's frames are its own";
}

TEST_F(CaptureTest, AControllerThatNeverConfirmsTheLaserGivesNoSampleAndAMessage) {
  auto server = Devices(1.2, "dev");
  ASSERT_TRUE(server);
  ASSERT_EQ(Capture(1.2, *server, 1).exit_code, 0);
  const std::string before = ReadFile(samples_);
  server->SetLaserDead(true);
  const Outcome c = Capture(2.0, *server, 2);
  EXPECT_EQ(c.exit_code, 4) << c.out << c.err;
  EXPECT_NE(c.err.find("did not confirm the laser on"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("is unchanged"), std::string::npos) << c.err;
  EXPECT_EQ(ReadFile(samples_), before);
  EXPECT_EQ(server->LaserSpans().size(), 1u);  // only the first capture's pair lit it
}

// A pan/tilt unit left off ahead (manual driving) refuses the sample and says so; --centre
// drives it ahead and level first, and the sample is taken.
TEST_F(CaptureTest, AUnitNotFacingAheadAndLevelRefusesTheSampleUnlessCentred) {
  auto server = Devices(1.2, "dev");
  ASSERT_TRUE(server);
  const auto pan = protocol::Encode(protocol::PanFixed(202));
  server->InjectTowardsController({pan.begin(), pan.end()});  // as the devices panel would
  // Until the simulated servo has got there (22 deg left of ahead), polled, not slept on.
  for (int i = 0; i < 1000 && std::abs(server->Rig().pan_deg - 22) > 0.5; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_NEAR(server->Rig().pan_deg, 22, 0.5);
  Outcome c = Capture(1.2, *server, 1);
  EXPECT_EQ(c.exit_code, 4) << c.out << c.err;
  EXPECT_NE(c.err.find("is at pan 202, tilt 90 deg"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("--centre drives it there"), std::string::npos) << c.err;
  EXPECT_EQ(ReadFile(samples_), "");
  EXPECT_TRUE(server->LaserSpans().empty());  // the laser never lit
  c = Lintel({"--no-gui", "calibrate", "--capture", "--centre", "--distance", "1.2", "--append",
              samples_, "--pairs", "1", "--source", "sim:calibration", "--sim-link",
              server->link_dir()});
  EXPECT_EQ(c.exit_code, 0) << c.out << c.err;
  EXPECT_NE(ReadFile(samples_).find("\"distance_m\""), std::string::npos);
}

TEST_F(CaptureTest, ASamplesFileThatCannotBeReadIsNeverReplaced) {
  std::ofstream(samples_) << "{\"samples\": [{\"distance_m\": 1.0, \"row\": }";
  const std::string before = ReadFile(samples_);
  auto server = Devices(1.2, "dev");
  ASSERT_TRUE(server);
  const Outcome c = Capture(1.2, *server, 1);
  EXPECT_EQ(c.exit_code, 2) << c.out << c.err;
  EXPECT_NE(c.err.find("samples.json"), std::string::npos) << c.err;
  EXPECT_NE(c.err.find("line 1"), std::string::npos) << c.err;
  EXPECT_EQ(ReadFile(samples_), before);
  EXPECT_TRUE(server->LaserSpans().empty());  // refused before the laser was touched
}

TEST_F(CaptureTest, ARecordingWithLaserPairsCalibratesLikeTheLiveCapture) {
  // The bench's laser pairs mode records each pair this way: off frame, the laser reported on
  // settle_ms before the on frame, the on frame, the laser off. A frame with the laser on but
  // not yet settled, and one with no off frame before it, are not pairs.
  const std::string rec = (dir_ / "target.rec").string();
  std::string error;
  auto writer = loop::RecordingWriter::Open(rec, &error);
  ASSERT_TRUE(writer) << error;
  writer->Header({"{}", 0.5, "sim:calibration"});
  SimSource target(sim::CalibrationTargetScene(1.6), {});
  int index = 0;
  auto step = [&](double t, bool laser, bool frame) {
    loop::StepInput in;
    in.now_s = t;
    in.devices.controller_ok = true;
    in.devices.laser_on = laser;
    in.devices.last_report_s = t;
    if (frame)
      in.frame = loop::CameraFrame{t, index, target.RenderFrame(index, laser, nullptr)}, ++index;
    writer->Step(in);
  };
  double t = 1;
  step(t, true, true);  // on, with no off frame before it
  step(t += 0.1, false, false);
  for (int k = 0; k < 3; ++k) {
    step(t += 0.05, false, true);  // off frame
    step(t += 0.03, true, false);  // reported on
    step(t += 0.005, true, true);  // not settled (10 ms): not the partner
    step(t += 0.03, true, true);   // the on frame
    step(t += 0.002, false, false);
  }
  ASSERT_TRUE(writer->Close(&error)) << error;

  const Outcome c = Lintel({"--no-gui", "calibrate", "--capture", "--distance", "1.6", "--append",
                            samples_, "--source", rec});
  ASSERT_EQ(c.exit_code, 0) << c.out << c.err;
  EXPECT_NE(c.out.find("3 laser pairs in"), std::string::npos) << c.out;
  const auto file = nlohmann::json::parse(ReadFile(samples_));
  ASSERT_EQ(file["samples"].size(), 1u);
  std::string e;
  const auto live = CaptureSimSample(1.6, 1, StripeParams{}, &e);
  ASSERT_TRUE(live) << e;
  EXPECT_NEAR(file["samples"][0]["row"].get<double>(), live->row, 0.05);
  EXPECT_EQ(file["samples"][0]["pairs"].size(), 3u);
  // A recording without pairs gives no sample and says so.
  auto empty = loop::RecordingWriter::Open((dir_ / "none.rec").string(), &error);
  ASSERT_TRUE(empty);
  empty->Header({"{}", 0.5, "x"});
  ASSERT_TRUE(empty->Close(&error));
  const Outcome none = Lintel({"--no-gui", "calibrate", "--capture", "--distance", "2.0",
                               "--append", samples_, "--source", (dir_ / "none.rec").string()});
  EXPECT_EQ(none.exit_code, 4);
  EXPECT_NE(none.err.find("no laser pairs"), std::string::npos) << none.err;
}

}  // namespace
}  // namespace lintel
