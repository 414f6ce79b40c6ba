// Runs inside a QEMU virtual machine against the kernel's virtual video test driver, vivid
// (scripts/vivid-vm.sh builds the VM and runs this as its init's test). Not part of ctest:
// the host has no vivid. Every wait here is bounded: a hang is a failure, not a stall.
#include <gtest/gtest.h>
#include <linux/videodev2.h>

#include <cstdlib>
#include <numeric>

#include "core/camera/controls_json.h"
#include "core/camera/v4l2_camera.h"
#include "core/sources/frame_source.h"

namespace lintel::camera {
namespace {

std::string VividPath() {
  for (const auto& d : ListCameras())
    if (d.driver == "vivid") return d.path;
  return "";
}

// Reads until n frames arrived or `budget` reads were used; returns the frames' grabs.
std::vector<Grab> ReadFrames(V4l2Camera& cam, int n, int budget = 60) {
  std::vector<Grab> frames;
  for (int i = 0; i < budget && int(frames.size()) < n; ++i) {
    Grab g = cam.Read(2000);
    if (!g.message.empty()) std::printf("  [%s] %s\n", StatusName(g.status), g.message.c_str());
    if (g.status == GrabStatus::kFrame) frames.push_back(std::move(g));
  }
  return frames;
}

class Vivid : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = VividPath();
    ASSERT_FALSE(path_.empty()) << "no vivid capture device";
  }
  std::string path_;
};

TEST_F(Vivid, ListsEveryControlWithItsType) {
  V4l2Camera cam;
  ASSERT_TRUE(cam.Open(path_)) << cam.error();
  const auto controls = cam.QueryControls();
  std::map<ControlInfo::Type, int> types;
  for (const auto& c : controls) {
    ++types[c.type];
    std::printf("  %-40s %-12s %lld..%lld step %lld value %lld%s%s\n", c.key.c_str(),
                TypeName(c.type), (long long)c.minimum, (long long)c.maximum, (long long)c.step,
                (long long)c.value, c.inactive ? " inactive" : "", c.read_only ? " read-only" : "");
  }
  // The real list, for the host's controls-panel test (scripts/vivid-vm.sh extracts it).
  std::printf("LINTEL_CONTROLS_JSON=%s\n", ControlsToJson(controls).c_str());
  EXPECT_GT(types[ControlInfo::Type::kInteger], 0);
  EXPECT_GT(types[ControlInfo::Type::kBoolean], 0);
  EXPECT_GT(types[ControlInfo::Type::kMenu], 0);
  EXPECT_GT(types[ControlInfo::Type::kButton], 0);
  auto brightness = cam.FindControl("brightness");
  ASSERT_TRUE(brightness);
  EXPECT_EQ(brightness->type, ControlInfo::Type::kInteger);
  auto menu = std::find_if(controls.begin(), controls.end(),
                           [](const ControlInfo& c) { return c.type == ControlInfo::Type::kMenu; });
  ASSERT_NE(menu, controls.end());
  EXPECT_FALSE(menu->menu.empty()) << menu->name;
}

TEST_F(Vivid, CapturesYuyv640x480WithDriverTimestamps) {
  V4l2Camera cam;
  ASSERT_TRUE(cam.Open(path_, {.formats = {kYuyv}, .width = 640, .height = 480, .fps = 30}))
      << cam.error();
  std::printf("  negotiated %s\n", cam.format().Text().c_str());
  EXPECT_EQ(cam.format().fourcc, kYuyv);
  EXPECT_EQ(cam.format().width, 640);
  EXPECT_EQ(cam.format().height, 480);
  // vivid's webcam input, like many USB cameras, gives at most 25 fps at 640x480: the
  // request is for 30, and the negotiated rate and the note say what it really is.
  ASSERT_GT(cam.format().fps, 0);
  if (cam.format().fps != 30) {
    std::printf("  adjusted: %s\n", cam.format().adjusted.c_str());
    EXPECT_NE(cam.format().adjusted.find("asked 30 fps"), std::string::npos);
  }
  const auto frames = ReadFrames(cam, 10);
  ASSERT_EQ(frames.size(), 10u);
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(frames[i].image.cols, 640);
    EXPECT_EQ(frames[i].image.rows, 480);
    EXPECT_EQ(frames[i].image.type(), CV_8UC3);
    if (i > 0) {
      EXPECT_GT(frames[i].timestamp_ms, frames[i - 1].timestamp_ms);
      EXPECT_GT(frames[i].sequence, frames[i - 1].sequence);
    }
  }
  // vivid draws a test pattern (colour bars by default): a real image, not a blank buffer.
  cv::Scalar mean, stddev;
  cv::meanStdDev(frames.back().image, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 30.0);
  // The driver stamps frames about a frame period apart (it paces by its own clock). The bound
  // is generous: an emulated VM on a loaded machine stretches the kernel's clock, but a
  // driver stamping nonsense (zero, or wall time in the wrong unit) is far outside it.
  const double per_frame = (frames.back().timestamp_ms - frames.front().timestamp_ms) /
                           double(frames.back().sequence - frames.front().sequence);
  const double period_ms = 1000.0 / cam.format().fps;
  EXPECT_GT(per_frame, 0.5 * period_ms);
  EXPECT_LT(per_frame, 2.0 * period_ms);
}

TEST_F(Vivid, Negotiates15FpsAndFallsBackFromMjpeg) {
  V4l2Camera cam;
  ASSERT_TRUE(cam.Open(path_, {.formats = {kMjpeg, kYuyv}, .fps = 15})) << cam.error();
  // vivid offers no compressed capture format: MJPEG is asked first, YUYV is what it gives.
  EXPECT_EQ(cam.format().fourcc, kYuyv);
  EXPECT_NEAR(cam.format().fps, 15, 0.5);
  const auto frames = ReadFrames(cam, 4);
  ASSERT_EQ(frames.size(), 4u);
  const double per_frame = (frames.back().timestamp_ms - frames.front().timestamp_ms) /
                           double(frames.back().sequence - frames.front().sequence);
  EXPECT_GT(per_frame, 0.5 * 1000.0 / 15);  // generous, as above
  EXPECT_LT(per_frame, 2.0 * 1000.0 / 15);

  V4l2Camera only_mjpeg;
  EXPECT_FALSE(only_mjpeg.Open(path_, {.formats = {kMjpeg}}));
  EXPECT_NE(only_mjpeg.error().find("offers none of MJPG"), std::string::npos)
      << only_mjpeg.error();
  EXPECT_NE(only_mjpeg.error().find("YUYV"), std::string::npos) << only_mjpeg.error();
}

TEST_F(Vivid, SetsControlsAndAnnouncesInactiveGainUnderAutoGain) {
  V4l2Camera cam;
  ASSERT_TRUE(cam.Open(path_)) << cam.error();
  auto brightness = cam.FindControl("brightness");
  ASSERT_TRUE(brightness);
  const int64_t want = brightness->minimum + (brightness->maximum - brightness->minimum) / 4;
  ASSERT_TRUE(cam.SetControl(brightness->id, want)) << cam.error();
  EXPECT_EQ(cam.FindControl("brightness")->value, want);

  auto autogain = cam.Control(V4L2_CID_AUTOGAIN);
  auto gain = cam.Control(V4L2_CID_GAIN);
  ASSERT_TRUE(autogain && gain) << "vivid has gain with auto gain";
  ASSERT_TRUE(cam.SetControl(autogain->id, 0)) << cam.error();
  ReadFrames(cam, 1);  // collect pending events
  EXPECT_FALSE(cam.Control(V4L2_CID_GAIN)->inactive);
  ASSERT_TRUE(cam.SetControl(autogain->id, 1)) << cam.error();
  EXPECT_TRUE(cam.Control(V4L2_CID_GAIN)->inactive);
  // The change reaches the event queue, which is what keeps a controls panel in sync.
  bool saw_gain_inactive = false;
  for (int i = 0; i < 5 && !saw_gain_inactive; ++i) {
    for (const auto& e : cam.Read(2000).events)
      if (e.id == V4L2_CID_GAIN && e.flags_changed && e.inactive) saw_gain_inactive = true;
  }
  EXPECT_TRUE(saw_gain_inactive);

  // Locking for laser pairs turns auto gain off, and gain becomes settable again.
  const auto lines = cam.LockExposure();
  for (const auto& l : lines) std::printf("  lock: %s\n", l.c_str());
  EXPECT_EQ(cam.Control(V4L2_CID_AUTOGAIN)->value, 0);
  EXPECT_FALSE(cam.Control(V4L2_CID_GAIN)->inactive);
}

TEST_F(Vivid, ReappliesSavedSettingsAndSaysWhatDiffers) {
  V4l2Camera cam;
  ASSERT_TRUE(cam.Open(path_)) << cam.error();
  auto contrast = cam.FindControl("contrast");
  ASSERT_TRUE(contrast);
  CameraSettings saved = cam.CurrentSettings();
  ASSERT_TRUE(saved.count("contrast"));
  saved["contrast"] = contrast->maximum + 1000;  // saved from a camera with a wider range
  saved["no_such_control"] = 3;
  const ApplyReport report = cam.ApplySettings(saved);
  for (const auto& m : report.messages) std::printf("  apply: %s\n", m.c_str());
  EXPECT_EQ(cam.FindControl("contrast")->value, contrast->maximum);
  EXPECT_GE(report.messages.size(), 2u);
  EXPECT_GT(report.applied, 3);
}

ControlInfo Need(V4l2Camera& cam, const std::string& key) {
  auto c = cam.FindControl(key);
  if (!c) ADD_FAILURE() << "vivid has no control " << key;
  return c.value_or(ControlInfo{});
}

TEST_F(Vivid, SurvivesDroppedBuffers) {
  V4l2Camera cam;
  ASSERT_TRUE(cam.Open(path_)) << cam.error();
  const ControlInfo drop = Need(cam, "percentage_of_dropped_buffers");
  ASSERT_TRUE(cam.SetControl(drop.id, 50)) << cam.error();
  const auto frames = ReadFrames(cam, 20, 80);
  ASSERT_EQ(frames.size(), 20u);
  const uint32_t dropped = std::accumulate(frames.begin(), frames.end(), 0u,
                                           [](uint32_t s, const Grab& g) { return s + g.dropped; });
  std::printf("  %u frames dropped by the driver in 20 delivered\n", dropped);
  EXPECT_GT(dropped, 0u);
  ASSERT_TRUE(cam.SetControl(drop.id, 0));
  EXPECT_EQ(ReadFrames(cam, 5).size(), 5u);
}

TEST_F(Vivid, ReportsAFrameTheDriverFlaggedAsCorrupt) {
  V4l2Camera cam;
  ASSERT_TRUE(cam.Open(path_)) << cam.error();
  ASSERT_EQ(ReadFrames(cam, 2).size(), 2u);
  ASSERT_TRUE(cam.SetControl(Need(cam, "inject_v4l2_buf_flag_error").id, 1)) << cam.error();
  int corrupt = 0, frames = 0;
  for (int i = 0; i < 20 && frames < 5; ++i) {
    Grab g = cam.Read(2000);
    if (g.status == GrabStatus::kCorrupt) {
      ++corrupt;
      std::printf("  [%s] %s\n", StatusName(g.status), g.message.c_str());
      EXPECT_TRUE(g.image.empty());  // a flagged frame is never handed to the detector
    }
    if (g.status == GrabStatus::kFrame) ++frames;
  }
  EXPECT_EQ(corrupt, 1);
  EXPECT_EQ(frames, 5);
}

TEST_F(Vivid, ReportsAQueueErrorAndKeepsStreaming) {
  V4l2Camera cam;
  ASSERT_TRUE(cam.Open(path_)) << cam.error();
  ASSERT_EQ(ReadFrames(cam, 2).size(), 2u);
  const ControlInfo qbuf = Need(cam, "inject_vidioc_qbuf_error");
  ASSERT_TRUE(cam.SetControl(qbuf.id, 1)) << cam.error();
  bool reported = false;
  int frames = 0;
  for (int i = 0; i < 30 && frames < 10; ++i) {
    Grab g = cam.Read(2000);
    if (g.message.find("VIDIOC_QBUF failed") != std::string::npos) reported = true;
    if (!g.message.empty()) std::printf("  [%s] %s\n", StatusName(g.status), g.message.c_str());
    if (g.status == GrabStatus::kFrame) ++frames;
  }
  EXPECT_TRUE(reported);
  EXPECT_EQ(frames, 10);
}

TEST_F(Vivid, RecoversFromAFatalStreamingError) {
  V4l2Camera cam;
  ASSERT_TRUE(cam.Open(path_)) << cam.error();
  ASSERT_EQ(ReadFrames(cam, 2).size(), 2u);
  const ControlInfo fatal = Need(cam, "inject_fatal_streaming_error");
  ASSERT_TRUE(cam.SetControl(fatal.id, 1)) << cam.error();
  GrabStatus status = GrabStatus::kFrame;
  for (int i = 0; i < 10 && status == GrabStatus::kFrame; ++i) {
    Grab g = cam.Read(2000);
    status = g.status;
    if (status != GrabStatus::kFrame)
      std::printf("  [%s] %s\n", StatusName(status), g.message.c_str());
  }
  EXPECT_EQ(status, GrabStatus::kStreamError);
  ASSERT_TRUE(cam.Recover()) << cam.error();
  EXPECT_EQ(ReadFrames(cam, 5).size(), 5u);
}

// vivid's "disconnect" unregisters its nodes until the last file handle is closed, as a
// USB camera pulled out does; closing and reopening is the recovery.
TEST_F(Vivid, RecoversFromADisconnect) {
  CameraWatcher watcher;
  V4l2Camera cam;
  ASSERT_TRUE(cam.Open(path_)) << cam.error();
  const std::string bus = cam.info().bus_info;
  ASSERT_EQ(ReadFrames(cam, 2).size(), 2u);
  ASSERT_TRUE(cam.SetControl(Need(cam, "disconnect").id, 1)) << cam.error();
  Grab g = cam.Read(2000);
  for (int i = 0; i < 5 && g.status == GrabStatus::kFrame; ++i) g = cam.Read(2000);
  std::printf("  [%s] %s\n", StatusName(g.status), g.message.c_str());
  EXPECT_EQ(g.status, GrabStatus::kDisconnected);
  EXPECT_NE(g.message.find("disconnected"), std::string::npos);
  // While it is gone it is not listed, and the watcher says so.
  const auto gone = watcher.Poll(500);
  ASSERT_EQ(gone.removed.size(), 1u) << "the watcher did not notice the camera leaving";
  EXPECT_EQ(gone.removed[0], path_);
  EXPECT_EQ(cam.Read(100).status, GrabStatus::kNotStreaming);  // no hang on a dead device
  ASSERT_TRUE(cam.Recover()) << cam.error();
  EXPECT_EQ(cam.info().bus_info, bus);
  EXPECT_EQ(ReadFrames(cam, 5).size(), 5u);
  EXPECT_EQ(watcher.Poll(500).added.size(), 1u);
}

// The camera as the pipeline sees it: a frame source that applies the saved settings and
// keeps going through a disconnect (reads fail with a reason, then frames resume).
TEST_F(Vivid, FrameSourceRestoresTheExposureItLockedWhenItCloses) {
  V4l2Camera panel;  // a controls-only handle, as the GUI's panel
  ASSERT_TRUE(panel.OpenForControls(path_)) << panel.error();
  ASSERT_TRUE(panel.SetControl(V4L2_CID_AUTOGAIN, 1)) << panel.error();
  {
    std::string error;
    auto source = OpenFrameSource("v4l2:" + path_, &error, SourceOptions{});
    ASSERT_TRUE(source) << error;
    EXPECT_EQ(panel.Control(V4L2_CID_AUTOGAIN)->value, 0);  // locked for laser pairs
    EXPECT_EQ(source->Read().status, FrameRead::Status::kFrame);
  }
  EXPECT_EQ(panel.Control(V4L2_CID_AUTOGAIN)->value, 1);  // as it was found
}

TEST_F(Vivid, FrameSourceAppliesSettingsAndRidesOutADisconnect) {
  std::vector<std::string> messages;
  SourceOptions options;
  options.camera.controls = {{"brightness", 90}, {"contrast", 999}};
  options.camera_messages = &messages;
  std::string error;
  auto source = OpenFrameSource("v4l2:" + path_, &error, options);
  ASSERT_TRUE(source) << error;
  for (const auto& m : messages) std::printf("  source: %s\n", m.c_str());
  std::printf("  %s\n", source->Description().c_str());
  EXPECT_NE(source->Description().find("YUYV 640x480"), std::string::npos);
  bool said_contrast = false;
  for (const auto& m : messages) said_contrast |= m.find("'contrast' = 999") != std::string::npos;
  EXPECT_TRUE(said_contrast);
  V4l2Camera panel;  // a controls-only handle beside the streaming one, as the GUI's panel
  ASSERT_TRUE(panel.OpenForControls(path_)) << panel.error();
  EXPECT_EQ(panel.FindControl("brightness")->value, 90);
  EXPECT_EQ(panel.FindControl("contrast")->value, 255);
  EXPECT_EQ(panel.Control(V4L2_CID_AUTOGAIN)->value, 0);  // exposure locked for laser pairs
  int frames = 0;
  for (int i = 0; i < 5; ++i) frames += source->Read().status == FrameRead::Status::kFrame;
  EXPECT_EQ(frames, 5);
  // Pull the plug from the panel's handle, then let go of it: vivid comes back once the
  // source, recovering, closes its handle too.
  ASSERT_TRUE(panel.SetControl(panel.FindControl("disconnect")->id, 1)) << panel.error();
  panel.Close();
  int errors = 0;
  frames = 0;
  for (int i = 0; i < 20 && frames < 5; ++i) {
    FrameRead r = source->Read();
    if (r.status == FrameRead::Status::kError) {
      ++errors;
      std::printf("  read error: %s\n", r.error.c_str());
    } else if (r.status == FrameRead::Status::kFrame) {
      ++frames;
    }
  }
  EXPECT_GE(errors, 1);
  EXPECT_EQ(frames, 5);
}

// Last: the driver is unloaded and loaded again, as a camera unplugged and plugged back in.
TEST_F(Vivid, NoticesTheCameraLeavingAndReturning) {
  CameraWatcher watcher;
  V4l2Camera cam;
  ASSERT_TRUE(cam.Open(path_)) << cam.error();
  ASSERT_EQ(ReadFrames(cam, 2).size(), 2u);
  cam.Close();
  ASSERT_EQ(std::system("rmmod vivid"), 0);
  auto change = watcher.Poll(3000);
  ASSERT_FALSE(change.removed.empty()) << "the watcher did not notice the camera leaving";
  std::printf("  removed: %s\n", change.removed.front().c_str());
  EXPECT_FALSE(cam.Recover());  // gone: a clear error, no hang
  std::printf("  recover while gone: %s\n", cam.error().c_str());
  EXPECT_NE(cam.error().find("cannot open"), std::string::npos) << cam.error();

  ASSERT_EQ(std::system("insmod /lib/modules/vivid.ko"), 0);
  change = watcher.Poll(5000);
  ASSERT_FALSE(change.added.empty()) << "the watcher did not notice the camera returning";
  std::printf("  added: %s\n", change.added.front().c_str());
  ASSERT_TRUE(cam.Recover()) << cam.error();
  EXPECT_EQ(ReadFrames(cam, 5).size(), 5u);
}

}  // namespace
}  // namespace lintel::camera
