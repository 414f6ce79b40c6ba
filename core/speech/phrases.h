// What the chair says, as a small table per language: a doorway's side, its distance rounded to
// what a person can use while moving (half metres up to 3 m, whole metres beyond), its width
// class and kind, and the safety messages. The built-in tables are English and German; a JSON
// file with the same keys (docs/speech.md) translates them without a rebuild.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "core/params/params.h"

namespace lintel::speech {

// The safety messages, which are spoken before any doorway news.
enum class SafetyMessage {
  kLaserFault,  // the laser was seen on without a command: switched off
  kCameraStalled,
  kControllerLost,  // link lost or silent
  kEmergencyStop,
  kNoLongerConfirmed,  // a doorway already announced failed a later verification
};
const char* SafetyMessageKey(SafetyMessage m);  // "laser_fault", ... (the table's keys)

struct PhraseTable {
  std::string language;  // "en"
  std::string voice;     // the espeak-ng voice for it ("en", "de")
  // Every template and word, by key (docs/speech.md lists them). A doorway phrase is
  // `doorway` with {kind}, {side}, {distance} and {width} filled in.
  std::map<std::string, std::string> text;
  const std::string& At(const std::string& key) const;  // "" for a missing key
};

const PhraseTable& BuiltInPhrases(SpeechLanguage language);
// The built-in table with the file's entries over it; nullopt with *error naming the file and
// the key for a file that is not JSON, a key the table does not have, or a template without
// its placeholders.
std::optional<PhraseTable> LoadPhraseTable(const std::string& path, std::string* error);

// A verified doorway as the loop announced it (the chair's frame: bearing + left).
struct DoorwayNews {
  double distance_m = 0, bearing_deg = 0, width_m = 0;
};

// "doorway on the left, two and a half metres" (+ ", narrow" / ", wide" outside 0.8..1.2 m).
std::string DoorwayPhrase(const PhraseTable& t, const DoorwayNews& news);
std::string SafetyPhrase(const PhraseTable& t, SafetyMessage m);
// The distance as said: half metres to 3 m, whole metres beyond; "less than one metre" below.
std::string DistanceWords(const PhraseTable& t, double distance_m);

}  // namespace lintel::speech
