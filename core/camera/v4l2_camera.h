// A V4L2 capture device through the kernel API: format negotiation (YUYV or MJPEG, 640x480
// at 15 or 30 fps), mmap streaming, the driver's frame timestamps, every control, control
// events, and recovery after a streaming error or a disconnect. Faults are values (GrabStatus
// and a message), never exceptions or hangs: every wait has a timeout.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/camera/controls.h"
#include "core/camera/pixel_formats.h"

namespace lintel::camera {

struct CaptureRequest {
  std::vector<uint32_t> formats = {kYuyv, kMjpeg};  // in order of preference
  int width = 640, height = 480;
  int fps = 30;  // 15 or 30 on the chair
  int buffers = 4;
};

struct NegotiatedFormat {
  uint32_t fourcc = 0;
  int width = 0, height = 0, stride = 0;
  double fps = 0;            // as the driver accepted it (0: driver does not say)
  std::string adjusted;      // "" or what the driver changed from the request, for the user
  std::string Text() const;  // "YUYV 640x480 @ 30 fps"
};

struct DeviceInfo {
  std::string path, driver, card, bus_info;
  bool capture = false;  // single-planar video capture and streaming
};

enum class GrabStatus {
  kFrame,         // image holds a frame
  kTimeout,       // nothing within the timeout; the device is still there
  kCorrupt,       // the driver flagged the buffer as erroneous or it did not decode
  kStreamError,   // the queue failed (EIO); Recover() restarts streaming
  kDisconnected,  // the device went away (ENODEV); Recover() reopens it when it is back
  kNotStreaming,
};
const char* StatusName(GrabStatus status);

struct Grab {
  GrabStatus status = GrabStatus::kNotStreaming;
  cv::Mat image;                     // BGR
  double timestamp_ms = -1;          // driver timestamp (CLOCK_MONOTONIC), ms: start of exposure
  uint32_t sequence = 0;             // driver frame counter
  uint32_t dropped = 0;              // frames the driver skipped before this one (sequence gap)
  std::string message;               // what went wrong, naming the device
  std::vector<ControlEvent> events;  // control changes announced while waiting
};

class V4l2Camera {
 public:
  V4l2Camera() = default;
  ~V4l2Camera();
  V4l2Camera(const V4l2Camera&) = delete;
  V4l2Camera& operator=(const V4l2Camera&) = delete;

  // Opens, negotiates and starts streaming. False with error() on failure.
  bool Open(const std::string& path, const CaptureRequest& request = {});
  // Opens for controls only (no streaming): a second handle beside the one that streams,
  // as a controls panel uses. Read() reports kNotStreaming; events still arrive via fd().
  bool OpenForControls(const std::string& path);
  // Control events waiting on a controls-only handle (poll fd() for POLLPRI).
  std::vector<ControlEvent> ReadEvents();
  void Close();
  bool IsOpen() const { return fd_ >= 0; }
  bool streaming() const { return streaming_; }

  // Waits up to timeout_ms for the next frame (and control events).
  Grab Read(int timeout_ms);
  // After kStreamError or kDisconnected: restarts streaming, reopening the device if needed.
  bool Recover();

  std::vector<ControlInfo> QueryControls();  // every control, menus included
  std::optional<ControlInfo> Control(uint32_t id);
  std::optional<ControlInfo> FindControl(const std::string& key);
  // Sets a value (or presses a button: any value). False with error() when refused.
  bool SetControl(uint32_t id, int64_t value);
  // Locks exposure, white balance and gain for laser on/off pairs: auto modes off, so two
  // frames differ only by the laser. Returns one line per control it changed or could not.
  std::vector<std::string> LockExposure();
  // Puts back what LockExposure changed, as it was before the first lock (auto exposure,
  // white balance, gain): the camera is left as it was found. One line per control.
  std::vector<std::string> RestoreExposure();
  ApplyReport ApplySettings(const CameraSettings& saved);
  CameraSettings CurrentSettings();  // every settable control's value, by key

  const NegotiatedFormat& format() const { return format_; }
  const DeviceInfo& info() const { return info_; }
  const std::string& path() const { return path_; }
  const std::string& error() const { return error_; }
  int fd() const { return fd_; }

 private:
  bool OpenDevice();
  bool OpenAndStream();  // OpenDevice, Negotiate, StartStreaming; closed again on failure
  bool Negotiate();
  bool StartStreaming();
  void StopStreaming();
  bool QueueBuffer(uint32_t index);
  void SubscribeEvents();
  void DrainEvents(std::vector<ControlEvent>* out);
  bool Fail(const std::string& what);

  struct Buffer {
    void* data = nullptr;
    size_t length = 0;
  };
  std::string path_;
  CaptureRequest request_;
  DeviceInfo info_;
  NegotiatedFormat format_;
  std::vector<Buffer> buffers_;
  int fd_ = -1;
  bool streaming_ = false;
  std::optional<uint32_t> last_sequence_;
  std::string error_;
  std::vector<std::pair<uint32_t, int64_t>> unlock_;  // control, value before the first lock
};

// Video capture devices present now (/dev/video*), with what VIDIOC_QUERYCAP says.
std::vector<DeviceInfo> ListCameras(const std::string& dev_dir = "/dev");

// Notices cameras appearing and disappearing (inotify on /dev, with a re-list as backstop).
class CameraWatcher {
 public:
  explicit CameraWatcher(std::string dev_dir = "/dev");
  ~CameraWatcher();
  struct Change {
    std::vector<std::string> added, removed;  // device paths
    bool empty() const { return added.empty() && removed.empty(); }
  };
  // Waits up to timeout_ms for a change.
  Change Poll(int timeout_ms);
  int fd() const { return inotify_fd_; }  // for an event loop's socket notifier

 private:
  Change Diff();
  std::string dir_;
  int inotify_fd_ = -1;
  std::vector<std::string> known_;
};

}  // namespace lintel::camera
