#include "core/camera/v4l2_camera.h"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <poll.h>
#include <sys/inotify.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace lintel::camera {

namespace {

// ioctl, retried when a signal interrupts it.
int Xioctl(int fd, unsigned long request, void* arg) {
  int r;
  do {
    r = ioctl(fd, request, arg);
  } while (r == -1 && errno == EINTR);
  return r;
}

std::string Errno() { return std::strerror(errno); }

double NowMs() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

ControlInfo::Type MapType(uint32_t t) {
  switch (t) {
    case V4L2_CTRL_TYPE_INTEGER:
      return ControlInfo::Type::kInteger;
    case V4L2_CTRL_TYPE_BOOLEAN:
      return ControlInfo::Type::kBoolean;
    case V4L2_CTRL_TYPE_MENU:
      return ControlInfo::Type::kMenu;
    case V4L2_CTRL_TYPE_INTEGER_MENU:
      return ControlInfo::Type::kIntegerMenu;
    case V4L2_CTRL_TYPE_BUTTON:
      return ControlInfo::Type::kButton;
    case V4L2_CTRL_TYPE_INTEGER64:
      return ControlInfo::Type::kInteger64;
    case V4L2_CTRL_TYPE_STRING:
      return ControlInfo::Type::kString;
    default:
      return ControlInfo::Type::kOther;
  }
}

bool HasValue(const ControlInfo& c) {
  using T = ControlInfo::Type;
  return !c.write_only && (c.type == T::kInteger || c.type == T::kBoolean || c.type == T::kMenu ||
                           c.type == T::kIntegerMenu || c.type == T::kInteger64);
}

bool DeviceCaps(int fd, DeviceInfo* info) {
  v4l2_capability cap{};
  if (Xioctl(fd, VIDIOC_QUERYCAP, &cap) != 0) return false;
  info->driver = reinterpret_cast<const char*>(cap.driver);
  info->card = reinterpret_cast<const char*>(cap.card);
  info->bus_info = reinterpret_cast<const char*>(cap.bus_info);
  const uint32_t caps =
      (cap.capabilities & V4L2_CAP_DEVICE_CAPS) ? cap.device_caps : cap.capabilities;
  info->capture = (caps & V4L2_CAP_VIDEO_CAPTURE) && (caps & V4L2_CAP_STREAMING);
  return true;
}

}  // namespace

std::string NegotiatedFormat::Text() const {
  std::string s = FourCCText(fourcc) + " " + std::to_string(width) + "x" + std::to_string(height);
  if (fps > 0) s += " @ " + std::to_string(std::lround(fps)) + " fps";
  return s;
}

const char* StatusName(GrabStatus status) {
  switch (status) {
    case GrabStatus::kFrame:
      return "frame";
    case GrabStatus::kTimeout:
      return "timeout";
    case GrabStatus::kCorrupt:
      return "corrupt frame";
    case GrabStatus::kStreamError:
      return "streaming error";
    case GrabStatus::kDisconnected:
      return "disconnected";
    case GrabStatus::kNotStreaming:
      return "not streaming";
  }
  return "?";
}

V4l2Camera::~V4l2Camera() { Close(); }

bool V4l2Camera::Fail(const std::string& what) {
  error_ = path_ + ": " + what;
  return false;
}

bool V4l2Camera::Open(const std::string& path, const CaptureRequest& request) {
  Close();
  path_ = path;
  request_ = request;
  return OpenAndStream();
}

bool V4l2Camera::OpenAndStream() {
  if (!OpenDevice()) return false;
  if (!Negotiate() || !StartStreaming()) {
    const std::string e = error_;
    Close();  // nothing half-open is left behind; the error stays
    error_ = e;
    return false;
  }
  return true;
}

bool V4l2Camera::OpenForControls(const std::string& path) {
  Close();
  path_ = path;
  return OpenDevice();
}

std::vector<ControlEvent> V4l2Camera::ReadEvents() {
  std::vector<ControlEvent> out;
  if (fd_ >= 0) DrainEvents(&out);
  return out;
}

bool V4l2Camera::OpenDevice() {
  fd_ = ::open(path_.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) return Fail("cannot open: " + Errno());
  DeviceInfo info;
  info.path = path_;
  if (!DeviceCaps(fd_, &info)) {
    const std::string e = Errno();
    Close();
    return Fail("not a V4L2 device (VIDIOC_QUERYCAP: " + e + ")");
  }
  if (!info.capture) {
    Close();
    return Fail("'" + info.card + "' is not a streaming video capture device");
  }
  info_ = info;
  SubscribeEvents();
  return true;
}

bool V4l2Camera::Negotiate() {
  std::vector<uint32_t> offered;
  for (uint32_t i = 0;; ++i) {
    v4l2_fmtdesc d{};
    d.index = i;
    d.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    if (Xioctl(fd_, VIDIOC_ENUM_FMT, &d) != 0) break;
    offered.push_back(d.pixelformat);
  }
  for (uint32_t want : request_.formats) {
    if (std::find(offered.begin(), offered.end(), want) == offered.end()) continue;
    v4l2_format f{};
    f.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    f.fmt.pix.width = uint32_t(request_.width);
    f.fmt.pix.height = uint32_t(request_.height);
    f.fmt.pix.pixelformat = want;
    f.fmt.pix.field = V4L2_FIELD_NONE;
    if (Xioctl(fd_, VIDIOC_S_FMT, &f) != 0)
      return Fail("VIDIOC_S_FMT " + FourCCText(want) + ": " + Errno());
    if (f.fmt.pix.pixelformat != want) continue;
    format_ = {};
    format_.fourcc = want;
    format_.width = int(f.fmt.pix.width);
    format_.height = int(f.fmt.pix.height);
    format_.stride = int(f.fmt.pix.bytesperline);
    if (format_.stride == 0 && want == kYuyv) format_.stride = 2 * format_.width;
    v4l2_streamparm parm{};
    parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    parm.parm.capture.timeperframe = {1, uint32_t(std::max(1, request_.fps))};
    if (Xioctl(fd_, VIDIOC_S_PARM, &parm) == 0 && parm.parm.capture.timeperframe.numerator > 0) {
      format_.fps = double(parm.parm.capture.timeperframe.denominator) /
                    parm.parm.capture.timeperframe.numerator;
    }
    if (format_.width != request_.width || format_.height != request_.height)
      format_.adjusted = "asked " + std::to_string(request_.width) + "x" +
                         std::to_string(request_.height) + ", the driver gives " +
                         std::to_string(format_.width) + "x" + std::to_string(format_.height);
    if (format_.fps > 0 && std::abs(format_.fps - request_.fps) > 0.01)
      format_.adjusted += (format_.adjusted.empty() ? "" : "; ") + std::string("asked ") +
                          std::to_string(request_.fps) + " fps, the driver gives " +
                          std::to_string(std::lround(format_.fps)) + " fps at this size";
    return true;
  }
  std::string list;
  for (uint32_t f : offered) list += (list.empty() ? "" : ", ") + FourCCText(f);
  std::string wanted;
  for (uint32_t f : request_.formats) wanted += (wanted.empty() ? "" : " or ") + FourCCText(f);
  return Fail("offers none of " + wanted + " (it offers " + (list.empty() ? "nothing" : list) +
              ")");
}

bool V4l2Camera::StartStreaming() {
  v4l2_requestbuffers req{};
  req.count = uint32_t(std::max(2, request_.buffers));
  req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  req.memory = V4L2_MEMORY_MMAP;
  if (Xioctl(fd_, VIDIOC_REQBUFS, &req) != 0) return Fail("VIDIOC_REQBUFS: " + Errno());
  if (req.count < 2) return Fail("driver granted only " + std::to_string(req.count) + " buffer");
  buffers_.assign(req.count, {});
  for (uint32_t i = 0; i < req.count; ++i) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.index = i;
    if (Xioctl(fd_, VIDIOC_QUERYBUF, &b) != 0) return Fail("VIDIOC_QUERYBUF: " + Errno());
    void* p = mmap(nullptr, b.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, b.m.offset);
    if (p == MAP_FAILED) return Fail("mmap of buffer " + std::to_string(i) + ": " + Errno());
    buffers_[i] = {p, b.length};
  }
  for (uint32_t i = 0; i < req.count; ++i) {
    if (!QueueBuffer(i)) return Fail("VIDIOC_QBUF: " + Errno());
  }
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (Xioctl(fd_, VIDIOC_STREAMON, &type) != 0) return Fail("VIDIOC_STREAMON: " + Errno());
  streaming_ = true;
  last_sequence_.reset();
  return true;
}

bool V4l2Camera::QueueBuffer(uint32_t index) {
  v4l2_buffer b{};
  b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  b.memory = V4L2_MEMORY_MMAP;
  b.index = index;
  return Xioctl(fd_, VIDIOC_QBUF, &b) == 0;
}

void V4l2Camera::StopStreaming() {
  if (fd_ >= 0 && streaming_) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    Xioctl(fd_, VIDIOC_STREAMOFF, &type);  // fails harmlessly on a vanished device
  }
  streaming_ = false;
  for (auto& b : buffers_) {
    if (b.data) munmap(b.data, b.length);
  }
  buffers_.clear();
  if (fd_ >= 0) {
    v4l2_requestbuffers req{};
    req.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    req.memory = V4L2_MEMORY_MMAP;
    Xioctl(fd_, VIDIOC_REQBUFS, &req);  // count 0 frees the driver's buffers
  }
}

void V4l2Camera::Close() {
  StopStreaming();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Grab V4l2Camera::Read(int timeout_ms) {
  Grab g;
  if (fd_ < 0 || !streaming_) {
    g.status = GrabStatus::kNotStreaming;
    g.message = path_ + ": not streaming";
    return g;
  }
  const double deadline = NowMs() + timeout_ms;
  for (;;) {
    pollfd p{fd_, POLLIN | POLLPRI, 0};
    const int wait = std::max(0, int(deadline - NowMs()));
    const int r = poll(&p, 1, wait);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      g.status = GrabStatus::kStreamError;
      g.message = path_ + ": poll: " + Errno();
      return g;
    }
    if (r == 0) {
      g.status = GrabStatus::kTimeout;
      g.message = path_ + ": no frame within " + std::to_string(timeout_ms) + " ms";
      return g;
    }
    if (p.revents & POLLPRI) DrainEvents(&g.events);
    if (!(p.revents & (POLLIN | POLLERR | POLLHUP))) continue;  // only events so far

    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    if (Xioctl(fd_, VIDIOC_DQBUF, &b) != 0) {
      if (errno == EAGAIN) {
        if (p.revents & (POLLERR | POLLHUP)) {  // nothing to dequeue and the queue is broken
          g.status = GrabStatus::kStreamError;
          g.message = path_ + ": the driver reports an error on the stream";
          return g;
        }
        continue;
      }
      const bool gone = errno == ENODEV || errno == ENXIO;
      g.status = gone ? GrabStatus::kDisconnected : GrabStatus::kStreamError;
      g.message = path_ + (gone ? ": disconnected (" : ": VIDIOC_DQBUF failed (") + Errno() + ")";
      if (gone) streaming_ = false;
      return g;
    }
    if (b.index >= buffers_.size()) {
      g.status = GrabStatus::kStreamError;
      g.message = path_ + ": driver returned buffer " + std::to_string(b.index) + " of " +
                  std::to_string(buffers_.size());
      return g;
    }
    g.sequence = b.sequence;
    if (last_sequence_ && b.sequence > *last_sequence_ + 1)
      g.dropped = b.sequence - *last_sequence_ - 1;
    last_sequence_ = b.sequence;
    g.timestamp_ms = double(b.timestamp.tv_sec) * 1e3 + double(b.timestamp.tv_usec) / 1e3;
    // The loop needs when the exposure started (is the laser in it?). uvcvideo stamps the
    // start of the frame; a driver that stamps its end started at most one frame earlier.
    if ((b.flags & V4L2_BUF_FLAG_TSTAMP_SRC_MASK) != V4L2_BUF_FLAG_TSTAMP_SRC_SOE)
      g.timestamp_ms -= 1000.0 / (format_.fps > 0 ? format_.fps : request_.fps);
    const std::span<const uint8_t> bytes(static_cast<const uint8_t*>(buffers_[b.index].data),
                                         std::min<size_t>(b.bytesused, buffers_[b.index].length));
    std::string decode_error;
    if (b.flags & V4L2_BUF_FLAG_ERROR) {
      g.status = GrabStatus::kCorrupt;
      g.message =
          path_ + ": the driver flagged frame " + std::to_string(b.sequence) + " as corrupt";
    } else {
      g.image = format_.fourcc == kMjpeg ? DecodeMjpeg(bytes, &decode_error)
                                         : DecodeYuyv(bytes, format_.width, format_.height,
                                                      format_.stride, &decode_error);
      g.status = g.image.empty() ? GrabStatus::kCorrupt : GrabStatus::kFrame;
      if (g.image.empty())
        g.message = path_ + ": frame " + std::to_string(b.sequence) + ": " + decode_error;
    }
    if (!QueueBuffer(b.index)) {
      // The buffer is lost to the queue; a restart gets every buffer back.
      const std::string e = Errno();
      StopStreaming();
      if (!StartStreaming()) {
        g.status = GrabStatus::kStreamError;
        g.message = path_ + ": VIDIOC_QBUF failed (" + e + ") and restarting failed: " + error_;
        return g;
      }
      g.message += (g.message.empty() ? "" : "; ") + path_ + ": VIDIOC_QBUF failed (" + e +
                   "); streaming restarted";
    }
    return g;
  }
}

bool V4l2Camera::Recover() {
  error_.clear();
  if (fd_ >= 0) {
    // A streaming error: the queue is cleared by STREAMOFF and refilled.
    StopStreaming();
    if (StartStreaming()) return true;
    Close();
  }
  // The device went away: find it again by its bus address (the node may be renumbered).
  const std::string bus = info_.bus_info, card = info_.card;
  std::string found = path_;
  for (const auto& d : ListCameras()) {
    if (d.bus_info == bus && d.card == card) {
      found = d.path;
      break;
    }
  }
  path_ = found;
  return OpenAndStream();
}

void V4l2Camera::SubscribeEvents() {
  for (const auto& c : QueryControls()) {
    v4l2_event_subscription sub{};
    sub.type = V4L2_EVENT_CTRL;
    sub.id = c.id;
    // Feedback: a change we make (auto gain on) also announces what it does to others
    // (gain inactive), which the panel must show.
    sub.flags = V4L2_EVENT_SUB_FL_ALLOW_FEEDBACK;
    Xioctl(fd_, VIDIOC_SUBSCRIBE_EVENT, &sub);
  }
}

void V4l2Camera::DrainEvents(std::vector<ControlEvent>* out) {
  for (;;) {
    v4l2_event ev{};
    if (Xioctl(fd_, VIDIOC_DQEVENT, &ev) != 0) return;
    if (ev.type != V4L2_EVENT_CTRL) continue;
    ControlEvent e;
    e.id = ev.id;
    e.value_changed = ev.u.ctrl.changes & V4L2_EVENT_CTRL_CH_VALUE;
    e.flags_changed = ev.u.ctrl.changes & V4L2_EVENT_CTRL_CH_FLAGS;
    e.range_changed = ev.u.ctrl.changes & V4L2_EVENT_CTRL_CH_RANGE;
    e.value = ev.u.ctrl.type == V4L2_CTRL_TYPE_INTEGER64 ? ev.u.ctrl.value64 : ev.u.ctrl.value;
    e.inactive = ev.u.ctrl.flags & V4L2_CTRL_FLAG_INACTIVE;
    e.read_only = ev.u.ctrl.flags & V4L2_CTRL_FLAG_READ_ONLY;
    e.minimum = ev.u.ctrl.minimum;
    e.maximum = ev.u.ctrl.maximum;
    e.step = ev.u.ctrl.step;
    out->push_back(e);
    if (ev.pending == 0) return;
  }
}

std::vector<ControlInfo> V4l2Camera::QueryControls() {
  std::vector<ControlInfo> out;
  if (fd_ < 0) return out;
  v4l2_query_ext_ctrl q{};
  q.id = V4L2_CTRL_FLAG_NEXT_CTRL | V4L2_CTRL_FLAG_NEXT_COMPOUND;
  while (Xioctl(fd_, VIDIOC_QUERY_EXT_CTRL, &q) == 0) {
    const uint32_t id = q.id;
    if (q.type != V4L2_CTRL_TYPE_CTRL_CLASS) {
      ControlInfo c;
      c.id = id;
      c.name = q.name;
      c.key = ControlKey(c.name);
      c.type = MapType(q.type);
      c.minimum = q.minimum;
      c.maximum = q.maximum;
      c.step = int64_t(std::max<uint64_t>(1, q.step));
      c.default_value = q.default_value;
      c.inactive = q.flags & V4L2_CTRL_FLAG_INACTIVE;
      c.read_only = q.flags & V4L2_CTRL_FLAG_READ_ONLY;
      c.write_only = (q.flags & V4L2_CTRL_FLAG_WRITE_ONLY) || q.type == V4L2_CTRL_TYPE_BUTTON;
      c.disabled = q.flags & V4L2_CTRL_FLAG_DISABLED;
      c.volatile_value = q.flags & V4L2_CTRL_FLAG_VOLATILE;
      c.control_class = V4L2_CTRL_ID2WHICH(id);
      if (c.type == ControlInfo::Type::kMenu || c.type == ControlInfo::Type::kIntegerMenu) {
        for (int64_t i = q.minimum; i <= q.maximum && i - q.minimum < 256; ++i) {
          v4l2_querymenu m{};
          m.id = id;
          m.index = uint32_t(i);
          if (Xioctl(fd_, VIDIOC_QUERYMENU, &m) != 0) continue;  // holes are allowed
          c.menu[i] = c.type == ControlInfo::Type::kMenu
                          ? std::string(reinterpret_cast<const char*>(m.name))
                          : std::to_string(m.value);
        }
      }
      if (HasValue(c) && !(q.flags & V4L2_CTRL_FLAG_HAS_PAYLOAD)) {
        v4l2_ext_control v{};
        v.id = id;
        v4l2_ext_controls vs{};
        vs.which = V4L2_CTRL_ID2WHICH(id);
        vs.count = 1;
        vs.controls = &v;
        if (Xioctl(fd_, VIDIOC_G_EXT_CTRLS, &vs) == 0)
          c.value = c.type == ControlInfo::Type::kInteger64 ? v.value64 : v.value;
      }
      out.push_back(std::move(c));
    }
    q = {};
    q.id = id | V4L2_CTRL_FLAG_NEXT_CTRL | V4L2_CTRL_FLAG_NEXT_COMPOUND;
  }
  return out;
}

std::optional<ControlInfo> V4l2Camera::Control(uint32_t id) {
  for (auto& c : QueryControls())
    if (c.id == id) return c;
  return std::nullopt;
}

std::optional<ControlInfo> V4l2Camera::FindControl(const std::string& key) {
  for (auto& c : QueryControls())
    if (c.key == key) return c;
  return std::nullopt;
}

bool V4l2Camera::SetControl(uint32_t id, int64_t value) {
  if (fd_ < 0) return Fail("not open");
  v4l2_query_ext_ctrl q{};
  q.id = id;
  if (Xioctl(fd_, VIDIOC_QUERY_EXT_CTRL, &q) != 0) return Fail("no control " + std::to_string(id));
  v4l2_ext_control v{};
  v.id = id;
  if (q.type == V4L2_CTRL_TYPE_INTEGER64) {
    v.value64 = value;
  } else {
    v.value = int32_t(std::clamp<int64_t>(value, INT32_MIN, INT32_MAX));
  }
  v4l2_ext_controls vs{};
  vs.which = V4L2_CTRL_ID2WHICH(id);
  vs.count = 1;
  vs.controls = &v;
  if (Xioctl(fd_, VIDIOC_S_EXT_CTRLS, &vs) != 0)
    return Fail(std::string("setting '") + q.name + "' to " + std::to_string(value) + ": " +
                Errno());
  return true;
}

std::vector<std::string> V4l2Camera::LockExposure() {
  std::vector<std::string> lines;
  auto lock = [&](uint32_t id, int64_t value, const char* what) {
    auto c = Control(id);
    if (!c) return;
    if (c->value == value) {
      lines.push_back(std::string(what) + ": already locked");
      return;
    }
    // The value before our first lock (a later lock after a recovery finds our own value).
    const bool known =
        std::any_of(unlock_.begin(), unlock_.end(), [&](const auto& u) { return u.first == id; });
    if (SetControl(id, value)) {
      if (!known) unlock_.push_back({id, c->value});
      lines.push_back(std::string(what) + ": locked");
    } else {
      lines.push_back(std::string(what) + ": could not lock: " + error_);
    }
  };
  lock(V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_MANUAL, "exposure");
  lock(V4L2_CID_EXPOSURE_AUTO_PRIORITY, 0, "exposure priority (fixed frame rate)");
  lock(V4L2_CID_AUTO_WHITE_BALANCE, 0, "white balance");
  lock(V4L2_CID_AUTOGAIN, 0, "gain");
  if (lines.empty())
    lines.push_back("the camera has no automatic exposure, white balance or gain to lock");
  return lines;
}

std::vector<std::string> V4l2Camera::RestoreExposure() {
  std::vector<std::string> lines;
  // Gain, white balance, then exposure: the reverse of the lock.
  for (auto it = unlock_.rbegin(); it != unlock_.rend(); ++it) {
    if (SetControl(it->first, it->second))
      lines.push_back("control " + std::to_string(it->first) + " restored to " +
                      std::to_string(it->second));
    else
      lines.push_back("control " + std::to_string(it->first) + " not restored: " + error_);
  }
  unlock_.clear();
  return lines;
}

ApplyReport V4l2Camera::ApplySettings(const CameraSettings& saved) {
  ApplyReport report;
  const ApplyPlan plan = PlanApply(QueryControls(), saved);
  report.messages = plan.messages;
  for (const auto& [id, value] : plan.sets) {
    if (SetControl(id, value)) {
      ++report.applied;
    } else {
      report.messages.push_back(error_);
    }
  }
  return report;
}

CameraSettings V4l2Camera::CurrentSettings() {
  CameraSettings s;
  for (const auto& c : QueryControls()) {
    if (HasValue(c) && !c.read_only && !c.disabled && !c.volatile_value) s[c.key] = c.value;
  }
  return s;
}

std::vector<DeviceInfo> ListCameras(const std::string& dev_dir) {
  std::vector<DeviceInfo> out;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dev_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("video", 0) != 0) continue;
    const int fd = ::open(e.path().c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) continue;
    DeviceInfo info;
    info.path = e.path().string();
    if (DeviceCaps(fd, &info) && info.capture) out.push_back(info);
    ::close(fd);
  }
  auto number = [](const std::string& p) {
    const auto digits = p.find_first_of("0123456789");
    return digits == std::string::npos ? -1 : std::atoi(p.c_str() + digits);
  };
  std::sort(out.begin(), out.end(), [&](const DeviceInfo& a, const DeviceInfo& b) {
    return number(a.path) < number(b.path);
  });
  return out;
}

CameraWatcher::CameraWatcher(std::string dev_dir) : dir_(std::move(dev_dir)) {
  inotify_fd_ = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (inotify_fd_ >= 0)
    inotify_add_watch(inotify_fd_, dir_.c_str(), IN_CREATE | IN_DELETE | IN_ATTRIB);
  for (const auto& d : ListCameras(dir_)) known_.push_back(d.path);
}

CameraWatcher::~CameraWatcher() {
  if (inotify_fd_ >= 0) ::close(inotify_fd_);
}

CameraWatcher::Change CameraWatcher::Poll(int timeout_ms) {
  const double deadline = NowMs() + timeout_ms;
  for (;;) {
    if (inotify_fd_ >= 0) {
      pollfd p{inotify_fd_, POLLIN, 0};
      poll(&p, 1, std::max(0, int(deadline - NowMs())));
      alignas(inotify_event) char buf[4096];
      while (read(inotify_fd_, buf, sizeof buf) > 0) {
      }
    }
    // Re-list whether or not inotify spoke: a node can be created before it is usable.
    Change c = Diff();
    if (!c.empty() || NowMs() >= deadline) return c;
    if (inotify_fd_ < 0) usleep(100000);  // no inotify: re-list every 100 ms
  }
}

CameraWatcher::Change CameraWatcher::Diff() {
  std::vector<std::string> now;
  for (const auto& d : ListCameras(dir_)) now.push_back(d.path);
  Change c;
  for (const auto& p : now)
    if (std::find(known_.begin(), known_.end(), p) == known_.end()) c.added.push_back(p);
  for (const auto& p : known_)
    if (std::find(now.begin(), now.end(), p) == now.end()) c.removed.push_back(p);
  known_ = std::move(now);
  return c;
}

}  // namespace lintel::camera
