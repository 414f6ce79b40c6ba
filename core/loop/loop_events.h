// What the loop decided, as typed values: state changes, verifications, announcements, faults,
// skips. Code that acts on them (the runner's summary, run mode, the tests) reads the fields
// and the reason enums; the human text rides along for people. JSON is made only at the log's
// boundary (ToJson), in the log format the README documents.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <variant>

#include "core/laser/verify.h"

namespace lintel::loop {

enum class LoopState { kSearch, kVerify, kSafe };
const char* StateName(LoopState s);

// Why the loop changed state.
enum class StateWhy {
  kPersisted,             // Search -> Verify: a candidate persisted loop.persist_frames
  kVerificationDone,      // Verify -> Search: the pair was measured
  kVerificationTimedOut,  // Verify -> Search: the laser-on frame did not come in time
  kCentringTimedOut,      // Verify -> Search: the pan unit did not reach its target
  kFault,                 // -> Safe: a device problem (see FaultEvent)
  kDevicesBack,           // Safe -> Search: every device answers again
};

// A device problem that sends the loop to Safe.
enum class FaultKind {
  kCameraStalled,
  kControllerLost,
  kControllerStalled,
  kLaserUncommanded,  // the controller reported the laser on, and the loop had not commanded it
};
const char* FaultKindName(FaultKind kind);  // "camera stalled", "controller link lost", ...

// How a verification ended.
enum class VerifyEnd {
  kMeasured,   // a laser pair was measured: `verified` and `outcome` say what it showed
  kTimedOut,   // no laser-on frame or pan in time: says nothing about the candidate
  kAbandoned,  // a fault ended it
};

// Why a verified doorway (or a candidate) was not announced now.
enum class SkipWhy {
  kDutyLimit,          // the laser's duty cycle is at its limit: no verification now
  kBeyondAnnounce,     // verified, but beyond loop.announce_max_m
  kGloveNotConnected,  // verified, no glove to tell
  kPassedBeforeGlove,  // the doorway was passed before the glove was free
};
const char* SkipWhyText(SkipWhy why);  // "no room in the laser duty cycle for another pair", ...

struct StateEvent {
  LoopState from = LoopState::kSearch, to = LoopState::kSearch;
  StateWhy why = StateWhy::kPersisted;
  std::string text;  // "track 3 persisted 5 frames", "controller link lost", ...
  // Search -> Verify: the candidate and its confidence; centre_pan when it is centred first.
  std::optional<int> trigger_frame;
  double score = 0, persistence = 0, confidence = 0;
  std::optional<int> centre_pan;  // protocol degrees
};

struct VerifyEvent {
  int track = 0;
  VerifyEnd end = VerifyEnd::kMeasured;
  bool verified = false;
  VerifyOutcome outcome = VerifyOutcome::kNoWall;  // kMeasured only
  std::string reason;                              // for people
  // kMeasured only: the candidate, the pair, and the result in the chair's frame.
  cv::Rect2f box;
  int on_frame = 0, off_frame = 0;
  bool aligned = false;
  double distance_m = 0, bearing_deg = 0, width_m = 0;
  std::optional<int> with_track;  // verified with another track's pair (not the one aimed at)
  std::optional<int> doorway;     // the doorway memory's id, when verified
};

struct AnnounceEvent {
  int doorway = 0;
  std::string text;
  std::string direction, distance_class;
  double distance_m = 0, bearing_deg = 0, width_m = 0;
  bool repeat = false;
  int trigger_frame = 0;
  bool centred = false;
  double waited_ms = 0;
};

struct AimedEvent {
  int track = 0, pan = 180, frame = 0;  // pan in protocol degrees
  double ms = 0;                        // from the pan command to the steady frame
};

struct FaultEvent {
  FaultKind kind = FaultKind::kCameraStalled;
  std::string what;  // "camera stalled: no frame for 700 ms"
};

struct SkipEvent {
  SkipWhy why = SkipWhy::kDutyLimit;
  std::optional<int> doorway;
  std::optional<double> duty;  // kDutyLimit: the duty cycle then
};

// A doorway already announced failed a later verification: its news no longer holds (speech
// takes it back: "doorway no longer confirmed").
struct WithdrawEvent {
  int doorway = 0;
  std::string reason;  // the verification's
};

using LoopEventData = std::variant<StateEvent, VerifyEvent, AnnounceEvent, AimedEvent, FaultEvent,
                                   SkipEvent, WithdrawEvent>;

struct LoopEvent {
  double time_s = 0;
  LoopEventData data;

  const char* Kind() const;  // state, verify, announce, aimed, fault, skip, withdraw ("event")
  template <typename T>
  const T* As() const {
    return std::get_if<T>(&data);
  }
  nlohmann::json ToJson() const;
};

}  // namespace lintel::loop
