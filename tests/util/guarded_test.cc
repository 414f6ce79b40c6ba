// Workers that turn an exception into a visible message and stay up (issue 16): the helper
// itself, then each Qt-free worker with a fault injected inside it.
#include "core/util/guarded.h"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <opencv2/core.hpp>
#include <thread>

#include "core/record/recording.h"
#include "core/rig/frame_grabber.h"
#include "core/sim/device_server.h"
#include "core/sim/scene_json.h"
#include "core/sources/sim_source.h"
#include "tests/support/temp_dir.h"

namespace lintel {
namespace {

TEST(Guarded, AnExceptionBecomesAMessageNamingTheWorker) {
  std::string message;
  EXPECT_FALSE(RunGuarded(
      "stage", [] { CV_Error(cv::Error::StsBadArg, "bad size"); },
      [&](const std::string& m) { message = m; }));
  EXPECT_NE(message.find("stage: "), std::string::npos) << message;
  EXPECT_NE(message.find("bad size"), std::string::npos) << message;
  message.clear();
  EXPECT_FALSE(RunGuarded(
      "odd", [] { throw 42; }, [&](const std::string& m) { message = m; }));
  EXPECT_EQ(message, "odd: unknown exception");
  EXPECT_TRUE(RunGuarded(
      "clean", [] {}, [&](const std::string&) { ADD_FAILURE(); }));
  // A sink that throws is swallowed too: nothing escapes.
  EXPECT_FALSE(RunGuarded(
      "x", [] { throw std::runtime_error("a"); },
      [](const std::string&) { throw std::runtime_error("b"); }));
}

TEST(Guarded, AThreadReportsAndCanBeJoined) {
  std::string message;
  std::thread t = GuardedThread(
      "worker", [] { throw std::logic_error("broken"); },
      [&](const std::string& m) { message = m; });
  t.join();
  EXPECT_EQ(message, "worker: broken");
}

TEST(Guarded, AnArmedFaultFiresOnceAtItsOwnPoint) {
  ArmFault("a");
  EXPECT_NO_THROW(FaultPoint("b"));
  EXPECT_THROW(FaultPoint("a"), std::runtime_error);
  EXPECT_NO_THROW(FaultPoint("a"));
}

// Waits for `done` with a generous bound: the bound only stops a hang.
template <typename Pred>
bool Eventually(Pred done) {
  for (int i = 0; i < 2000 && !done(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return done();
}

TEST(GuardedWorkers, TheRecordingWriterFailsTheCloseAndReplacesNothing) {
  test::TempDir dir("guarded");
  const std::string path = dir / "session.rec";
  {
    std::string error;
    auto good = loop::RecordingWriter::Open(path, &error);
    ASSERT_TRUE(good) << error;
    good->Header({"{}", 0, "sim:corridor"});
    ASSERT_TRUE(good->Close(&error)) << error;
  }
  const std::string before = test::ReadFile(path);
  std::string error;
  auto w = loop::RecordingWriter::Open(path, &error);
  ASSERT_TRUE(w) << error;
  ArmFault("recording writer");
  loop::StepInput in;
  in.frame = loop::CameraFrame{0.0, 0, cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 90, 90))};
  w->Step(in);
  EXPECT_FALSE(w->Close(&error));
  EXPECT_NE(error.find("recording writer: injected fault"), std::string::npos) << error;
  EXPECT_EQ(test::ReadFile(path), before);  // the good recording is still there, unchanged
}

TEST(GuardedWorkers, TheFrameGrabberEndsTheCameraWithTheMessage) {
  const sim::SceneLoad load = sim::ResolveScene("corridor");
  ASSERT_TRUE(load.scene);
  SimSource source(*load.scene, {});
  loop::FrameGrabber grabber(&source, false);
  ArmFault("frame grabber");
  grabber.Start();
  // Take waits on the grabber's own condition: it wakes when the thread ends.
  for (int i = 0; i < 100 && !grabber.ended(); ++i) grabber.Take(100);
  ASSERT_TRUE(grabber.ended());
  EXPECT_NE(grabber.error().find("frame grabber: injected fault"), std::string::npos)
      << grabber.error();
}

TEST(GuardedWorkers, TheSimulatedDevicesStopAnsweringAndSayWhy) {
  test::TempDir dir("guarded");
  ArmFault("simulated devices");
  std::string error;
  auto server = sim::DeviceServer::Start({dir.path().string(), sim::Scene{}, {}, ""}, &error);
  ASSERT_TRUE(server) << error;
  ASSERT_TRUE(Eventually([&] { return !server->failure().empty(); }));
  EXPECT_NE(server->failure().find("simulated devices: injected fault"), std::string::npos);
}

}  // namespace
}  // namespace lintel
