#include "core/devices/glove.h"

namespace lintel::devices {

Glove::Glove(std::unique_ptr<Transport> link) : link_(std::move(link)) {
  failed_ = !link_ || !link_->IsOpen();
}

Glove::~Glove() {
  if (link_ok()) Stop(now_s_);
}

void Glove::Attach(std::unique_ptr<Transport> link, double now_s) {
  link_ = std::move(link);
  parser_ = protocol::StreamParser(protocol::IsGloveType);
  failed_ = !link_ || !link_->IsOpen();
  error_.clear();
  ack_frames_.reset();
  ack_error_.reset();
  if (!failed_) Stop(now_s);  // a glove that was mid-pattern when it was unplugged goes quiet
}

void Glove::Detach() {
  if (link_ok()) Stop(now_s_);
  link_.reset();
  failed_ = true;
  error_ = "disconnected";
}

void Glove::Log(double now_s, bool sent, const protocol::Packet& p, std::string text,
                bool problem) {
  log_.push_back({now_s, sent, p, std::move(text), problem, 0});
  ++log_serial_;
  if (log_.size() > 2000) log_.pop_front();
}

bool Glove::Write(const std::vector<protocol::Packet>& packets, double now_s) {
  std::vector<uint8_t> bytes;
  for (const auto& p : packets) {
    Log(now_s, true, p, protocol::DescribeGlove(p));
    const auto b = protocol::Encode(p);
    bytes.insert(bytes.end(), b.begin(), b.end());
  }
  if (!link_ || !link_->Write(bytes)) {
    failed_ = true;
    error_ = link_ ? link_->error() : "no link";
    return false;
  }
  return true;
}

bool Glove::Play(const protocol::GlovePattern& pattern, double now_s, std::string* error) {
  now_s_ = now_s;
  if (auto problem = protocol::PatternProblem(pattern)) {
    *error = "pattern not sent: " + *problem;
    return false;
  }
  if (!link_ok()) {
    *error = "pattern not sent: the glove is not connected" +
             (error_.empty() ? "" : " (" + error_ + ")");
    return false;
  }
  ack_frames_.reset();
  ack_error_.reset();
  if (!Write(protocol::EncodePattern(pattern), now_s)) {
    *error = "pattern not sent: " + error_;
    return false;
  }
  ++patterns_sent_;
  awaiting_ack_ = true;
  return true;
}

void Glove::Stop(double now_s) {
  now_s_ = now_s;
  awaiting_ack_ = false;
  if (link_ok()) Write({protocol::GloveStop()}, now_s);
}

void Glove::Tick(double now_s, int read_timeout_ms) {
  now_s_ = now_s;
  if (!link_ || !link_->IsOpen()) {
    failed_ = true;
    return;
  }
  const std::vector<uint8_t> bytes = link_->Read(read_timeout_ms);
  if (!link_->IsOpen()) {
    failed_ = true;
    error_ = link_->error();
    return;
  }
  std::vector<protocol::StreamParser::Event> events;
  parser_.Feed(bytes, &events);
  for (const auto& e : events) {
    const bool ack = e.kind == protocol::StreamParser::Event::Kind::kPacket &&
                     e.packet.type == uint8_t(protocol::GloveType::kAck);
    if (!ack) {
      Log(now_s, false, e.packet, e.message.empty() ? protocol::DescribeGlove(e.packet) : e.message,
          true);
      continue;
    }
    Log(now_s, false, e.packet, protocol::DescribeGlove(e.packet));
    if (e.packet.payload & 0x8000) {
      ack_error_ = e.packet.payload & 0x7fff;
      awaiting_ack_ = false;
    } else if (awaiting_ack_ && e.packet.payload > 0) {
      // 0 acknowledges a Stop (one sent before this Play may be answered after it); a
      // Play is answered with its frame count, at least 1.
      ack_frames_ = e.packet.payload;
      awaiting_ack_ = false;
    }
  }
}

}  // namespace lintel::devices
