// Stripe extraction against the renderer's ground truth.
#include "core/laser/stripe.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/params/param_table.h"
#include "core/sources/sim_source.h"

namespace lintel {
namespace {

double RmsAgainstTruth(const char* scene, int frame, bool with_off, int* columns) {
  std::string error;
  auto source = OpenSimSource(scene, {}, &error);
  sim::FrameTruth truth;
  const cv::Mat on = source->RenderFrame(frame, true, &truth);
  const cv::Mat off = with_off ? source->RenderFrame(frame, false, nullptr) : cv::Mat();
  const StripeProfile s = ExtractStripe(on, off, MakePreset(Preset::kDefault).stripe);
  double sq = 0;
  int n = 0;
  for (int x = 0; x < 640; ++x) {
    if (s.status[size_t(x)] != StripeStatus::kFound || !std::isfinite(truth.laser.row[size_t(x)]))
      continue;
    const double d = s.row[size_t(x)] - truth.laser.row[size_t(x)];
    if (std::abs(d) > 3) continue;  // a different surface at a depth edge, not a row error
    sq += d * d;
    ++n;
  }
  *columns = n;
  return n ? std::sqrt(sq / n) : 1e9;
}

TEST(Stripe, RowsWithinAThirdOfAPixelOfTheTruthAtDefaultNoise) {
  for (const char* scene : {"sim:corridor", "sim:cabinet", "sim:elevator"}) {
    for (int frame : {20, 60, 100}) {
      int n = 0;
      const double rms = RmsAgainstTruth(scene, frame, true, &n);
      EXPECT_GT(n, 300) << scene << " frame " << frame;
      EXPECT_LT(rms, 0.3) << scene << " frame " << frame << " over " << n << " columns";
    }
  }
}

TEST(Stripe, SingleFrameWorksWithLowerConfidence) {
  std::string error;
  auto source = OpenSimSource("sim:dark", {}, &error);
  const cv::Mat on = source->RenderFrame(30, true, nullptr);
  const cv::Mat off = source->RenderFrame(30, false, nullptr);
  const StripeParams p = MakePreset(Preset::kDefault).stripe;
  const StripeProfile paired = ExtractStripe(on, off, p), single = ExtractStripe(on, cv::Mat(), p);
  EXPECT_GT(single.found(), 200);
  double cp = 0, cs = 0;
  for (int x = 0; x < 640; ++x)
    cp += paired.confidence[size_t(x)], cs += single.confidence[size_t(x)];
  EXPECT_LT(cs, cp);
}

TEST(Stripe, ClippedAndDoublePeaksAreRejected) {
  cv::Mat off(480, 640, CV_8UC3, cv::Scalar(60, 60, 60)), on = off.clone();
  for (int x = 0; x < 640; ++x) {
    for (int y = 0; y < 480; ++y) {
      auto add = [&](double centre, double amp) {
        const double v = amp * std::exp(-0.5 * std::pow((y - centre) / 1.2, 2));
        on.at<cv::Vec3b>(y, x)[2] = cv::saturate_cast<uchar>(on.at<cv::Vec3b>(y, x)[2] + v);
      };
      if (x < 200)
        add(300.3, 80);  // a clean stripe
      else if (x < 400)
        add(300.3, 400);  // clipped at 255
      else
        add(300.3, 80), add(340.0, 70);  // a reflection as strong
    }
  }
  const StripeProfile s = ExtractStripe(on, off, MakePreset(Preset::kDefault).stripe);
  EXPECT_EQ(s.status[100], StripeStatus::kFound);
  EXPECT_NEAR(s.row[100], 300.3, 0.05);
  EXPECT_EQ(s.status[300], StripeStatus::kSaturated);
  EXPECT_EQ(s.status[500], StripeStatus::kAmbiguous);
  // A lone speck without neighbours is not a stripe.
  cv::Mat speck = off.clone();
  speck.at<cv::Vec3b>(100, 320)[2] = 200;
  const StripeProfile t = ExtractStripe(speck, off, MakePreset(Preset::kDefault).stripe);
  EXPECT_NE(t.status[320], StripeStatus::kFound);
}

}  // namespace
}  // namespace lintel
