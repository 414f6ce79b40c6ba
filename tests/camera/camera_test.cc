// The camera's pure parts: wire-format decoding and how saved settings map onto a device.
// The device itself is tested against vivid in a VM (vivid_vm_test.cc).
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/camera/controls.h"
#include "core/camera/pixel_formats.h"
#include "core/camera/v4l2_camera.h"

namespace lintel::camera {
namespace {

TEST(PixelFormats, FourCCText) {
  EXPECT_EQ(FourCCText(kYuyv), "YUYV");
  EXPECT_EQ(FourCCText(kMjpeg), "MJPG");
  EXPECT_EQ(FourCCText(0x00000001u), "????");
}

TEST(PixelFormats, YuyvGreyAndColourDecodeToTheirBgr) {
  // Two pixels per 4 bytes: Y0 U Y1 V. U = V = 128 is grey; Y is the grey level.
  std::vector<uint8_t> row = {50, 128, 200, 128};
  std::string error;
  cv::Mat m = DecodeYuyv(row, 2, 1, 4, &error);
  ASSERT_FALSE(m.empty()) << error;
  EXPECT_NEAR(m.at<cv::Vec3b>(0, 0)[1], (50 - 16) * 255 / 219, 2);  // BT.601 studio range
  EXPECT_NEAR(m.at<cv::Vec3b>(0, 1)[1], (200 - 16) * 255 / 219, 2);
  // Strong V (red difference) makes red exceed blue.
  std::vector<uint8_t> red = {100, 128, 100, 240};
  m = DecodeYuyv(red, 2, 1, 4, &error);
  EXPECT_GT(m.at<cv::Vec3b>(0, 0)[2], m.at<cv::Vec3b>(0, 0)[0] + 100);
}

TEST(PixelFormats, YuyvHonoursTheStrideAndRefusesShortBuffers) {
  // 2x2 image with 8 bytes per row (4 of padding): the padding must not leak into pixels.
  std::vector<uint8_t> buf = {16, 128, 16, 128, 255, 255, 255, 255, 235, 128, 235, 128, 0, 0, 0, 0};
  std::string error;
  cv::Mat m = DecodeYuyv(buf, 2, 2, 8, &error);
  ASSERT_FALSE(m.empty()) << error;
  EXPECT_LE(m.at<cv::Vec3b>(0, 1)[1], 2);
  EXPECT_GE(m.at<cv::Vec3b>(1, 0)[1], 253);
  EXPECT_TRUE(DecodeYuyv(std::span(buf).first(10), 2, 2, 8, &error).empty());
  EXPECT_NE(error.find("needs 12"), std::string::npos) << error;
  EXPECT_TRUE(DecodeYuyv(buf, 3, 2, 8, &error).empty());  // odd width cannot be YUYV
}

TEST(PixelFormats, MjpegDecodesAndRefusesTruncatedOrForeignFrames) {
  cv::Mat src(48, 64, CV_8UC3, cv::Scalar(30, 120, 220));
  std::vector<uint8_t> jpeg;
  ASSERT_TRUE(cv::imencode(".jpg", src, jpeg));
  std::string error;
  cv::Mat m = DecodeMjpeg(jpeg, &error);
  ASSERT_FALSE(m.empty()) << error;
  EXPECT_EQ(m.size(), src.size());
  EXPECT_NEAR(m.at<cv::Vec3b>(10, 10)[2], 220, 4);
  EXPECT_TRUE(DecodeMjpeg(std::span(jpeg).first(20), &error).empty());
  EXPECT_FALSE(error.empty());
  std::vector<uint8_t> png;
  cv::imencode(".png", src, png);
  EXPECT_TRUE(DecodeMjpeg(png, &error).empty());
  EXPECT_NE(error.find("no JPEG header"), std::string::npos) << error;
}

TEST(Controls, KeysFromDriverNames) {
  EXPECT_EQ(ControlKey("Gain"), "gain");
  EXPECT_EQ(ControlKey("White Balance, Automatic"), "white_balance_automatic");
  EXPECT_EQ(ControlKey("Inject VIDIOC_QBUF Error"), "inject_vidioc_qbuf_error");
  EXPECT_EQ(ControlKey("  Percentage of Dropped Buffers "), "percentage_of_dropped_buffers");
}

ControlInfo MakeControl(uint32_t id, const std::string& name, ControlInfo::Type type,
                        int64_t minimum, int64_t maximum, int64_t step, int64_t value) {
  ControlInfo c;
  c.id = id;
  c.name = name;
  c.key = ControlKey(name);
  c.type = type;
  c.minimum = minimum;
  c.maximum = maximum;
  c.step = step;
  c.value = value;
  return c;
}

std::vector<ControlInfo> SomeControls() {
  using T = ControlInfo::Type;
  ControlInfo autogain = MakeControl(10, "Gain, Automatic", T::kBoolean, 0, 1, 1, 1);
  ControlInfo gain = MakeControl(11, "Gain", T::kInteger, 0, 255, 5, 100);
  gain.inactive = true;
  ControlInfo menu = MakeControl(12, "Power Line Frequency", T::kMenu, 0, 2, 1, 0);
  menu.menu = {{0, "Off"}, {2, "60 Hz"}};
  ControlInfo ro = MakeControl(13, "Exposure Time", T::kInteger, 0, 100, 1, 0);
  ro.read_only = true;
  return {autogain, gain, menu, ro};
}

TEST(Controls, PlanClampsToTheDeviceRangeAndSaysSo) {
  const ApplyPlan plan = PlanApply(SomeControls(), {{"gain", 300}, {"gain_automatic", 0}});
  ASSERT_EQ(plan.sets.size(), 2u);
  // Auto gain goes off before gain is written, whatever order the settings came in.
  EXPECT_EQ(plan.sets[0], std::make_pair(10u, int64_t(0)));
  EXPECT_EQ(plan.sets[1], std::make_pair(11u, int64_t(255)));
  ASSERT_EQ(plan.messages.size(), 1u);
  EXPECT_NE(plan.messages[0].find("outside this camera's range 0..255"), std::string::npos);
}

TEST(Controls, PlanSnapsToStepAndRefusesWhatCannotBeSet) {
  const ApplyPlan plan =
      PlanApply(SomeControls(),
                {{"gain", 103}, {"power_line_frequency", 1}, {"exposure_time", 5}, {"zoom", 2}});
  ASSERT_EQ(plan.sets.size(), 1u);
  EXPECT_EQ(plan.sets[0].second, 100);  // 103 is not on the step-5 grid
  std::string all;
  for (const auto& m : plan.messages) all += m + "\n";
  EXPECT_NE(all.find("'power_line_frequency' = 1: not an entry"), std::string::npos) << all;
  EXPECT_NE(all.find("'exposure_time': the control is read-only"), std::string::npos) << all;
  EXPECT_NE(all.find("'zoom': this camera has no such control"), std::string::npos) << all;
  EXPECT_NE(all.find("set to 100"), std::string::npos) << all;
}

TEST(V4l2Camera, OpeningWhatIsNotACameraSaysWhy) {
  V4l2Camera cam;
  EXPECT_FALSE(cam.Open("/dev/null"));
  EXPECT_NE(cam.error().find("/dev/null: not a V4L2 device"), std::string::npos) << cam.error();
  EXPECT_FALSE(cam.Open("/dev/video-none"));
  EXPECT_NE(cam.error().find("cannot open"), std::string::npos) << cam.error();
  EXPECT_EQ(cam.Read(10).status, GrabStatus::kNotStreaming);
  EXPECT_FALSE(cam.Recover());  // never opened: nothing to find, no hang
}

}  // namespace
}  // namespace lintel::camera
