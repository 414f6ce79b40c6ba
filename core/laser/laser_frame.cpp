#include "core/laser/laser_frame.h"

namespace lintel {

LaserFrame AnalyseLaser(const cv::Mat& on, const cv::Mat& off, const LaserModel& model,
                        const DetectorParams& params) {
  LaserFrame f;
  f.stripe = ExtractStripe(on, off, params.stripe);
  f.range = ToRange(f.stripe, model);
  f.walls = SplitAndMerge(f.range, params.verify.split_tolerance);
  return f;
}

}  // namespace lintel
