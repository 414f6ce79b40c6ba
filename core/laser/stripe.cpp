#include "core/laser/stripe.h"

#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace lintel {

const char* ToString(StripeStatus s) {
  switch (s) {
    case StripeStatus::kFound:
      return "found";
    case StripeStatus::kNone:
      return "none";
    case StripeStatus::kSaturated:
      return "saturated";
    case StripeStatus::kAmbiguous:
      return "ambiguous";
    case StripeStatus::kIsolated:
      return "isolated";
  }
  return "?";
}

int StripeProfile::found() const {
  int n = 0;
  for (StripeStatus s : status) n += s == StripeStatus::kFound;
  return n;
}

StripeProfile ExtractStripe(const cv::Mat& on, const cv::Mat& off, const StripeParams& p) {
  CV_Assert(on.type() == CV_8UC3 &&
            (off.empty() || (off.size() == on.size() && off.type() == on.type())));
  const int w = on.cols, h = on.rows;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  StripeProfile out;
  out.row.assign(size_t(w), nan);
  out.confidence.assign(size_t(w), 0.f);
  out.status.assign(size_t(w), StripeStatus::kNone);
  out.peak.assign(size_t(w), 0.f);
  // Redness image: the laser adds mostly red; subtracting the off frame removes the scene,
  // and R - max(G, B) removes what is left of white light and noise in all channels.
  cv::Mat red(h, w, CV_32F);
  for (int y = 0; y < h; ++y) {
    const cv::Vec3b* a = on.ptr<cv::Vec3b>(y);
    const cv::Vec3b* b = off.empty() ? nullptr : off.ptr<cv::Vec3b>(y);
    float* r = red.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      if (b) {
        const float dr = float(a[x][2]) - float(b[x][2]);
        const float dg = float(a[x][1]) - float(b[x][1]), db = float(a[x][0]) - float(b[x][0]);
        r[x] = dr - std::max({dg, db, 0.f});
      } else {
        r[x] = float(a[x][2]) - float(std::max(a[x][1], a[x][0]));
      }
    }
  }
  // A matched filter along each column (the stripe is a Gaussian about 1.2 px wide): noise
  // drops by about half, and the symmetric kernel moves no peak.
  cv::GaussianBlur(red, red, cv::Size(1, 5), 0, 1.0, cv::BORDER_REPLICATE);
  const float conf_scale = off.empty() ? float(p.single_frame_confidence) : 1.f;
  for (int x = 0; x < w; ++x) {
    // The strongest and the strongest separate (more than 4 rows away) peak of the column.
    int best = -1, second = -1;
    float vb = 0, vs = 0;
    for (int y = 1; y + 1 < h; ++y) {
      const float v = red.at<float>(y, x);
      if (v <= red.at<float>(y - 1, x) || v < red.at<float>(y + 1, x)) continue;  // local maxima
      if (v > vb) {
        if (best >= 0 && std::abs(best - y) > 4) second = best, vs = vb;
        best = y, vb = v;
      } else if (v > vs && std::abs(best - y) > 4) {
        second = y, vs = v;
      }
    }
    if (best < 0 || vb < float(p.min_peak)) continue;
    out.peak[size_t(x)] = vb;
    if (on.at<cv::Vec3b>(best, x)[2] >= p.saturation) {
      out.status[size_t(x)] = StripeStatus::kSaturated;  // clipped: the centre is unknown
      continue;
    }
    if (second >= 0 && vs >= float(p.ambiguity) * vb) {
      out.status[size_t(x)] = StripeStatus::kAmbiguous;  // a reflection or two surfaces
      continue;
    }
    const float a = red.at<float>(best - 1, x), b = vb, c = red.at<float>(best + 1, x);
    float dy;
    if (a > 0 && c > 0) {
      // Gaussian through three points: the parabola through their logarithms.
      const float la = std::log(a), lb = std::log(b), lc = std::log(c);
      const float den = la - 2 * lb + lc;
      dy = den < 0 ? 0.5f * (la - lc) / den : 0.f;
    } else {
      const float den = a - 2 * b + c;
      dy = den < 0 ? 0.5f * (a - c) / den : 0.f;
    }
    out.row[size_t(x)] = float(best) + std::clamp(dy, -0.5f, 0.5f);
    out.status[size_t(x)] = StripeStatus::kFound;
    // Confidence grows with the peak's height over the threshold.
    out.confidence[size_t(x)] =
        conf_scale * std::min(1.f, (vb - float(p.min_peak)) / (4 * float(p.min_peak)) + 0.25f);
  }
  // Continuity: a found row with no found neighbour within continuity_px (two columns each
  // way) is noise or a speck of light.
  std::vector<float> rows = out.row;
  for (int x = 0; x < w; ++x) {
    if (out.status[size_t(x)] != StripeStatus::kFound) continue;
    bool near = false;
    for (int d = -2; d <= 2 && !near; ++d) {
      const int n = x + d;
      if (d == 0 || n < 0 || n >= w) continue;
      near = std::isfinite(rows[size_t(n)]) &&
             std::abs(rows[size_t(n)] - rows[size_t(x)]) <= float(p.continuity_px);
    }
    if (!near) {
      out.status[size_t(x)] = StripeStatus::kIsolated;
      out.row[size_t(x)] = nan;
      out.confidence[size_t(x)] = 0;
    }
  }
  return out;
}

}  // namespace lintel
