#include "core/sim/link.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <bit>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <filesystem>

namespace lintel::sim {
namespace {

constexpr uint32_t kMagic = 0x4c4e4b32;  // "LNK2"

// Each field is its own lock-free atomic, so readers never see a torn value; the two
// writers (devices, camera) own disjoint fields.
struct Field {
  std::atomic<uint64_t> bits{0};
  void Set(double v) { bits.store(std::bit_cast<uint64_t>(v), std::memory_order_release); }
  double Get() const { return std::bit_cast<double>(bits.load(std::memory_order_acquire)); }
};
static_assert(std::atomic<uint64_t>::is_always_lock_free);

}  // namespace

double SteadyNowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Link::Shared {
  std::atomic<uint32_t> magic;
  Field pan, tilt, pan_rate, laser;
  Field chair_x, chair_z, chair_yaw, chair_time, frame;
  Field laser_until;
};

std::unique_ptr<Link> Link::Open(const std::string& dir, bool create, std::string* error) {
  std::error_code ec;
  if (create) std::filesystem::create_directories(dir, ec);
  const std::string path = (std::filesystem::path(dir) / "link.bin").string();
  const int fd = ::open(path.c_str(), O_RDWR | (create ? O_CREAT : 0) | O_CLOEXEC, 0600);
  if (fd < 0) {
    *error =
        path + ": " + std::strerror(errno) + (create ? "" : " (is the device simulator running?)");
    return nullptr;
  }
  struct stat st {};
  ::fstat(fd, &st);
  const bool fresh = st.st_size < static_cast<off_t>(sizeof(Shared));
  if (fresh && ::ftruncate(fd, sizeof(Shared)) != 0) {
    *error = path + ": " + std::strerror(errno);
    ::close(fd);
    return nullptr;
  }
  void* p = ::mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  ::close(fd);
  if (p == MAP_FAILED) {
    *error = path + ": mmap: " + std::strerror(errno);
    return nullptr;
  }
  std::unique_ptr<Link> link(new Link());
  link->shared_ = static_cast<Shared*>(p);
  link->path_ = path;
  if (link->shared_->magic.load() != kMagic) {
    if (!create) {
      *error = path + ": not a Lintel simulator link";
      return nullptr;
    }
    link->shared_->frame.Set(-1);
    link->shared_->laser_until.Set(1e300);
    link->shared_->magic.store(kMagic);
  }
  return link;
}

Link::~Link() {
  if (shared_) ::munmap(shared_, sizeof(Shared));
}

void Link::PublishRig(const LinkRig& r) {
  shared_->pan.Set(r.pan_deg);
  shared_->tilt.Set(r.tilt_deg);
  shared_->pan_rate.Set(r.pan_rate_deg_s);
  shared_->laser.Set(r.laser_on ? 1 : 0);
  shared_->laser_until.Set(r.laser_until_s);
}

LinkRig Link::Rig() const {
  return {shared_->pan.Get(), shared_->tilt.Get(), shared_->pan_rate.Get(),
          shared_->laser.Get() != 0, shared_->laser_until.Get()};
}

void Link::PublishChair(const LinkChair& c) {
  shared_->chair_x.Set(c.x);
  shared_->chair_z.Set(c.z);
  shared_->chair_yaw.Set(c.yaw_deg);
  shared_->chair_time.Set(c.time_s);
  shared_->frame.Set(c.frame);
}

LinkChair Link::Chair() const {
  return {shared_->chair_x.Get(), shared_->chair_z.Get(), shared_->chair_yaw.Get(),
          shared_->chair_time.Get(), static_cast<int>(shared_->frame.Get())};
}

}  // namespace lintel::sim
