#include "core/loop/loop_events.h"

namespace lintel::loop {

using nlohmann::json;

const char* StateName(LoopState s) {
  switch (s) {
    case LoopState::kSearch:
      return "search";
    case LoopState::kVerify:
      return "verify";
    case LoopState::kSafe:
      return "safe";
  }
  return "?";
}

const char* FaultKindName(FaultKind kind) {
  switch (kind) {
    case FaultKind::kCameraStalled:
      return "camera stalled";
    case FaultKind::kControllerLost:
      return "controller link lost";
    case FaultKind::kControllerStalled:
      return "controller stalled";
    case FaultKind::kLaserUncommanded:
      return "laser on without a command";
  }
  return "?";
}

const char* SkipWhyText(SkipWhy why) {
  switch (why) {
    case SkipWhy::kDutyLimit:
      return "no room in the laser duty cycle for another pair";
    case SkipWhy::kBeyondAnnounce:
      return "verified but beyond loop.announce_max_m";
    case SkipWhy::kGloveNotConnected:
      return "glove not connected: doorway not announced";
    case SkipWhy::kPassedBeforeGlove:
      return "doorway passed before the glove was free";
  }
  return "?";
}

namespace {

struct Kinds {
  const char* operator()(const StateEvent&) const { return "state"; }
  const char* operator()(const VerifyEvent&) const { return "verify"; }
  const char* operator()(const AnnounceEvent&) const { return "announce"; }
  const char* operator()(const AimedEvent&) const { return "aimed"; }
  const char* operator()(const FaultEvent&) const { return "fault"; }
  const char* operator()(const SkipEvent&) const { return "skip"; }
  const char* operator()(const WithdrawEvent&) const { return "withdraw"; }
};

// The log's fields of each event (the README's log format).
struct Fields {
  json operator()(const StateEvent& e) const {
    json j = {{"from", StateName(e.from)}, {"to", StateName(e.to)}, {"why", e.text}};
    if (e.trigger_frame) {
      j["trigger_frame"] = *e.trigger_frame;
      j["score"] = e.score;
      j["persistence"] = e.persistence;
      j["confidence"] = e.confidence;
    }
    if (e.centre_pan) j["centre_pan"] = *e.centre_pan;
    return j;
  }
  json operator()(const VerifyEvent& e) const {
    json j = {{"track", e.track}, {"verified", e.verified}, {"reason", e.reason}};
    if (e.end != VerifyEnd::kMeasured) return j;
    j["outcome"] = OutcomeName(e.outcome);
    j["box"] = {e.box.x, e.box.y, e.box.width, e.box.height};
    j["on_frame"] = e.on_frame;
    j["off_frame"] = e.off_frame;
    j["aligned"] = e.aligned;
    j["distance_m"] = e.distance_m;
    j["bearing_deg"] = e.bearing_deg;
    j["width_m"] = e.width_m;
    if (e.with_track) j["with_track"] = *e.with_track;
    if (e.doorway) j["doorway"] = *e.doorway;
    return j;
  }
  json operator()(const AnnounceEvent& e) const {
    return {{"doorway", e.doorway},
            {"text", e.text},
            {"direction", e.direction},
            {"distance_class", e.distance_class},
            {"distance_m", e.distance_m},
            {"bearing_deg", e.bearing_deg},
            {"width_m", e.width_m},
            {"repeat", e.repeat},
            {"trigger_frame", e.trigger_frame},
            {"centred", e.centred},
            {"waited_ms", e.waited_ms}};
  }
  json operator()(const AimedEvent& e) const {
    return {{"track", e.track}, {"pan", e.pan}, {"frame", e.frame}, {"ms", e.ms}};
  }
  json operator()(const FaultEvent& e) const {
    return {{"what", e.what}, {"kind", FaultKindName(e.kind)}};
  }
  json operator()(const SkipEvent& e) const {
    json j = {{"why", SkipWhyText(e.why)}};
    if (e.doorway) j["doorway"] = *e.doorway;
    if (e.duty) j["duty"] = *e.duty;
    return j;
  }
  json operator()(const WithdrawEvent& e) const {
    return {{"doorway", e.doorway}, {"reason", e.reason}};
  }
};

}  // namespace

const char* LoopEvent::Kind() const { return std::visit(Kinds{}, data); }

json LoopEvent::ToJson() const {
  json j = std::visit(Fields{}, data);
  j["t"] = time_s;
  j["event"] = Kind();
  return j;
}

}  // namespace lintel::loop
