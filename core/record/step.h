// What the loop steps on: the time, a camera frame (if one came) and the devices' state as
// reported. The recording stores exactly this, so a session replays to the same decisions.
#pragma once

#include <opencv2/core.hpp>
#include <optional>

namespace lintel::loop {

struct DeviceView {
  bool controller_ok = false;
  bool glove_ok = false;
  std::optional<bool> laser_on;  // as the controller last reported it
  double last_report_s = -1e9;   // when the controller last reported anything
  int pan = 180;                 // protocol degrees, as reported (180 ahead)
  // Laser-on reports the host's controller link caught without a command (it switched each
  // off): a count, so one the loop's view missed (overwritten in the same read) still counts.
  size_t uncommanded_laser = 0;
  bool operator==(const DeviceView&) const = default;
};

struct CameraFrame {
  double time_s = 0;  // capture time
  int index = 0;
  cv::Mat image;  // BGR, 640x480
};

struct StepInput {
  double now_s = 0;
  std::optional<CameraFrame> frame;
  DeviceView devices;
};

}  // namespace lintel::loop
