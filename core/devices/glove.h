// The tactile glove as the host drives it: validated patterns out, acknowledgements in,
// every packet logged. Like the controller, time is passed in and the link is a Transport.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "core/devices/controller.h"
#include "core/protocol/glove_protocol.h"

namespace lintel::devices {

class Glove {
 public:
  explicit Glove(std::unique_ptr<Transport> link);
  ~Glove();  // stops the tactors before the link closes

  void Attach(std::unique_ptr<Transport> link, double now_s);
  void Detach();
  // Sends the pattern and Play. False (nothing sent) if the pattern breaks the protocol's
  // limits or the link is down; *error says which.
  bool Play(const protocol::GlovePattern& pattern, double now_s, std::string* error);
  void Stop(double now_s);
  void Tick(double now_s, int read_timeout_ms = 0);  // reads acknowledgements

  bool link_ok() const { return link_ && link_->IsOpen() && !failed_; }
  std::string last_error() const { return error_; }
  // The glove's answer to the last Play: frames accepted, or its error code (ack & 0x7fff).
  std::optional<int> last_ack_frames() const { return ack_frames_; }
  std::optional<int> last_ack_error() const { return ack_error_; }
  size_t patterns_sent() const { return patterns_sent_; }
  const std::deque<PacketLogEntry>& log() const { return log_; }
  uint64_t log_serial() const { return log_serial_; }

 private:
  void Log(double now_s, bool sent, const protocol::Packet& p, std::string text,
           bool problem = false);
  bool Write(const std::vector<protocol::Packet>& packets, double now_s);
  std::unique_ptr<Transport> link_;
  protocol::StreamParser parser_{protocol::IsGloveType};
  bool failed_ = false;
  std::string error_;
  std::optional<int> ack_frames_, ack_error_;
  size_t patterns_sent_ = 0;
  bool awaiting_ack_ = false;  // a Play was sent; Stop is acknowledged too, and not counted
  std::deque<PacketLogEntry> log_;
  uint64_t log_serial_ = 0;
  double now_s_ = 0;
};

}  // namespace lintel::devices
