#include "tests/support/sim_time_rig.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/sim/scene_json.h"
#include "core/simlab/sim_capture.h"

namespace lintel::testing {

bool MemoryLine::Write(std::span<const uint8_t> bytes) {
  if (!open) return false;
  to_device.insert(to_device.end(), bytes.begin(), bytes.end());
  return true;
}

std::vector<uint8_t> MemoryLine::Read(int) {
  std::vector<uint8_t> out;
  out.swap(to_host);
  return out;
}

const cv::Mat* FrameCache::Find(int index, bool lit, double pan, double tilt,
                                sim::FrameTruth* truth) const {
  const auto it = frames_.find({index, lit, pan, tilt});
  if (it == frames_.end()) return nullptr;
  *truth = it->second.second;
  return &it->second.first;
}

void FrameCache::Add(int index, bool lit, double pan, double tilt, const cv::Mat& image,
                     const sim::FrameTruth& truth) {
  frames_[{index, lit, pan, tilt}] = {image, truth};
}

namespace {
std::unique_ptr<SimSource> OpenScene(const std::string& scene) {
  std::string error;
  auto sim = OpenSimSource("sim:" + scene, {}, &error);
  EXPECT_TRUE(sim) << error;
  return sim;
}
}  // namespace

SimTimeRig::SimTimeRig(const std::string& scene, const DetectorParams& params,
                       const devices::SafetyLimits& limits, FrameCache* cache)
    : params_(params),
      sim_(OpenScene(scene)),
      world_(sim::BuildWorld(sim_->scene())),
      controller_sim_(world_, {}),
      scorer_(params.verify.min_width, params.verify.max_width),
      cache_(cache) {
  auto line = std::make_unique<MemoryLine>();
  controller_line_ = line.get();
  controller_ = std::make_unique<devices::Controller>(std::move(line), limits, now_);
  auto gline = std::make_unique<MemoryLine>();
  glove_line_ = gline.get();
  glove_ = std::make_unique<devices::Glove>(std::move(gline));
  host_ = std::make_unique<loop::LoopHost>(
      params_, SimTrueModel(), limits, now_, [this] { return now_; },
      [this]() -> std::unique_ptr<devices::Transport> {
        if (!plugged_) return nullptr;
        auto fresh = std::make_unique<MemoryLine>();
        controller_line_ = fresh.get();
        return fresh;
      },
      nullptr);
}

void SimTimeRig::InjectTowardsHost(const std::vector<uint8_t>& bytes) {
  faulted_ = true;
  if (controller_line_->open)
    controller_line_->to_host.insert(controller_line_->to_host.end(), bytes.begin(), bytes.end());
}

void SimTimeRig::InjectTowardsController(const std::vector<uint8_t>& bytes) {
  faulted_ = true;
  controller_sim_.Receive(bytes, now_);
}

void SimTimeRig::Unplug() {
  faulted_ = true;
  plugged_ = false;
  controller_line_->open = false;
  controller_sim_.HostGone(now_);
}

void SimTimeRig::Replug() { plugged_ = true; }

std::optional<loop::CameraFrame> SimTimeRig::Camera() {
  if (index_ >= sim_->FrameCount() || now_ < next_frame_s_) return std::nullopt;
  const double t = next_frame_s_;
  const int index = index_++;
  next_frame_s_ += 1.0 / sim_->Fps();
  if (t < camera_stalled_until_) return std::nullopt;  // a stalled camera delivers nothing
  // A stripe the camera cannot see (sunlight, a dirty lens): the frame is rendered unlit.
  const bool lit = controller_sim_.LaserLit(t) && t >= stripe_hidden_until_;
  const sim::LinkRig rig = controller_sim_.Rig();
  sim::FrameTruth truth;
  cv::Mat image;
  if (const cv::Mat* hit =
          cache_ ? cache_->Find(index, lit, rig.pan_deg, rig.tilt_deg, &truth) : nullptr) {
    image = *hit;
  } else {
    image = sim_->RenderFrame(index, lit, rig.pan_deg, rig.tilt_deg, &truth);
    if (cache_ && !faulted_) cache_->Add(index, lit, rig.pan_deg, rig.tilt_deg, image, truth);
  }
  scorer_.OnFrame(truth);
  return loop::CameraFrame{t, index, image};
}

void SimTimeRig::AdvanceController() {
  // Unless its firmware is frozen: commands in, servos and laser moved, reports out (lost with
  // the cable).
  if (now_ < controller_frozen_until_) return;
  if (plugged_) {
    controller_sim_.Receive(controller_line_->to_device, now_);
    controller_line_->to_device.clear();
  }
  const std::vector<uint8_t> reports = controller_sim_.Advance(now_);
  if (plugged_ && controller_line_->open)
    controller_line_->to_host.insert(controller_line_->to_host.end(), reports.begin(),
                                     reports.end());
}

void SimTimeRig::Tick() {
  now_ += kTickS;
  AdvanceController();
  // The glove acknowledges every pattern.
  {
    std::vector<protocol::GloveDecoder::Event> decoded;
    glove_sim_.Feed(glove_line_->to_device, &decoded);
    glove_line_->to_device.clear();
    for (const auto& e : decoded) {
      ++glove_patterns_;
      const auto b = protocol::Encode(e.ack);
      glove_line_->to_host.insert(glove_line_->to_host.end(), b.begin(), b.end());
    }
  }
  if (auto frame = Camera()) waiting_ = std::move(frame);  // the newest waits; an older is dropped
  if (now_ < host_frozen_until_) return;  // a stopped host does nothing, renews nothing
  const bool frame = waiting_.has_value();
  if (frame) ++frames_delivered_;
  loop::HostTick t = host_->Tick(now_, std::move(waiting_), *controller_, *glove_);
  waiting_.reset();
  for (const auto& e : t.output.events) events_.push_back(e);
  for (const auto& r : t.spoken) spoken_.push_back(r);
  for (const auto& n : t.told) {
    told_.push_back(n);
    scorer_.OnAnnouncement(n.announcement);
  }
  // Blind: frames arrive, and the loop neither searches one nor says anything. (A gap in
  // the frames, a stalled camera, starts the count again.)
  const int searched = host_->machine().frames_searched();
  if (searched != searched_seen_ || !t.output.events.empty()) last_activity_s_ = now_;
  searched_seen_ = searched;
  if (frame) {
    if (now_ - last_frame_s_ > 0.5) last_activity_s_ = std::max(last_activity_s_, now_);
    last_frame_s_ = now_;
    longest_blind_s_ = std::max(longest_blind_s_, now_ - last_activity_s_);
  }
}

void SimTimeRig::Run(double seconds) {
  for (const double end = now_ + seconds - 1e-9; now_ < end && !done();) Tick();
}

std::vector<std::pair<double, double>> SimTimeRig::LitSpans() const {
  auto spans = controller_sim_.lit_spans();
  if (!spans.empty() && spans.back().second < 0)
    spans.back().second = controller_sim_.LaserLit(now_) ? now_ : controller_sim_.LitUntil();
  return spans;
}

double SimTimeRig::LongestLitS() const {
  double longest = 0;
  for (const auto& [a, b] : LitSpans()) longest = std::max(longest, b - a);
  return longest;
}

double SimTimeRig::LitDutyMax(double window_s) const {
  const auto spans = LitSpans();
  double best = 0;
  for (const auto& [a0, b0] : spans)
    for (const double w0 : {a0, b0 - window_s}) {
      double on = 0;
      for (const auto& [a, b] : spans)
        on += std::max(0.0, std::min(b, w0 + window_s) - std::max(a, w0));
      best = std::max(best, on / window_s);
    }
  return best;
}

bool SimTimeRig::Finish() {
  return host_->SwitchOffAndConfirm(*controller_, 0.5, [this] {
    now_ += kTickS;
    AdvanceController();
    return now_;
  });
}

}  // namespace lintel::testing
