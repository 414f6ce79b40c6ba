// Which camera the chair uses and how it is to be opened: the config's "devices.camera"
// (core/config/devices_config.h reads and writes it) and what a v4l2: source is opened with.
#pragma once

#include <string>

#include "core/camera/controls.h"

namespace lintel::camera {

struct CameraChoice {
  std::string device;           // a /dev/video path, or "bus:" + the driver's bus_info
  std::string format = "YUYV";  // YUYV or MJPG, preferred (the other is the fallback)
  int fps = 30;                 // 15 or 30
  bool lock_exposure = true;    // for laser on/off pairs
  CameraSettings controls;
  bool operator==(const CameraChoice&) const = default;
};

}  // namespace lintel::camera
