#include "core/speech/phrases.h"

#include <cmath>
#include <vector>

#include "core/util/json_read.h"

namespace lintel::speech {

namespace {

// The words of the numbers the distances use (1..12 m; announce_max_m is at most 12).
const char* const kEnglishNumbers[] = {"zero",  "one",   "two",  "three", "four",   "five",  "six",
                                       "seven", "eight", "nine", "ten",   "eleven", "twelve"};
const char* const kGermanNumbers[] = {"null",   "ein",  "zwei", "drei", "vier", "fünf", "sechs",
                                      "sieben", "acht", "neun", "zehn", "elf",  "zwölf"};

PhraseTable English() {
  PhraseTable t{"en", "en", {}};
  t.text = {
      {"doorway", "{kind} {side}, {distance}{width}"},
      {"kind", "doorway"},
      {"side.left", "on the left"},
      {"side.right", "on the right"},
      {"side.ahead", "ahead"},
      {"distance.under_one", "less than one metre"},
      {"distance.one", "one metre"},
      {"distance.whole", "{n} metres"},
      {"distance.half", "{n} and a half metres"},
      {"distance.one_half", "one and a half metres"},
      {"width.narrow", ", narrow"},
      {"width.wide", ", wide"},
      {"safety.laser_fault", "laser fault, laser off"},
      {"safety.camera_stalled", "camera stopped"},
      {"safety.controller_lost", "controller lost"},
      {"safety.emergency_stop", "emergency stop"},
      {"safety.no_longer_confirmed", "doorway no longer confirmed"},
  };
  for (int n = 0; n <= 12; ++n) t.text["number." + std::to_string(n)] = kEnglishNumbers[n];
  return t;
}

PhraseTable German() {
  PhraseTable t{"de", "de", {}};
  t.text = {
      {"doorway", "{kind} {side}, {distance}{width}"},
      {"kind", "Tür"},
      {"side.left", "links"},
      {"side.right", "rechts"},
      {"side.ahead", "geradeaus"},
      {"distance.under_one", "weniger als ein Meter"},
      {"distance.one", "ein Meter"},
      {"distance.whole", "{n} Meter"},
      {"distance.half", "{n}einhalb Meter"},
      {"distance.one_half", "anderthalb Meter"},
      {"width.narrow", ", schmal"},
      {"width.wide", ", breit"},
      {"safety.laser_fault", "Laserfehler, Laser aus"},
      {"safety.camera_stalled", "Kamera steht"},
      {"safety.controller_lost", "Steuerung verloren"},
      {"safety.emergency_stop", "Nothalt"},
      {"safety.no_longer_confirmed", "Tür nicht mehr bestätigt"},
  };
  for (int n = 0; n <= 12; ++n) t.text["number." + std::to_string(n)] = kGermanNumbers[n];
  return t;
}

std::string Fill(std::string s, const std::string& name, const std::string& value) {
  const std::string token = "{" + name + "}";
  for (size_t at = s.find(token); at != std::string::npos; at = s.find(token, at + value.size()))
    s.replace(at, token.size(), value);
  return s;
}

std::string Number(const PhraseTable& t, int n) {
  const std::string& w = t.At("number." + std::to_string(n));
  return w.empty() ? std::to_string(n) : w;
}

// The placeholders each template must keep: a translation that drops one would say less.
const std::vector<std::pair<std::string, std::vector<std::string>>>& Placeholders() {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> p = {
      {"doorway", {"{side}", "{distance}"}},
      {"distance.whole", {"{n}"}},
      {"distance.half", {"{n}"}},
  };
  return p;
}

}  // namespace

const char* SafetyMessageKey(SafetyMessage m) {
  switch (m) {
    case SafetyMessage::kLaserFault:
      return "laser_fault";
    case SafetyMessage::kCameraStalled:
      return "camera_stalled";
    case SafetyMessage::kControllerLost:
      return "controller_lost";
    case SafetyMessage::kEmergencyStop:
      return "emergency_stop";
    case SafetyMessage::kNoLongerConfirmed:
      return "no_longer_confirmed";
  }
  return "";
}

const std::string& PhraseTable::At(const std::string& key) const {
  static const std::string none;
  const auto it = text.find(key);
  return it == text.end() ? none : it->second;
}

const PhraseTable& BuiltInPhrases(SpeechLanguage language) {
  static const PhraseTable en = English(), de = German();
  return language == SpeechLanguage::kGerman ? de : en;
}

std::optional<PhraseTable> LoadPhraseTable(const std::string& path, std::string* error) {
  std::string text;
  if (!ReadFileBounded(path, kMaxJsonFileBytes, &text, error, "phrase table")) return std::nullopt;
  std::string parse_error;
  const auto j = ParseJsonStrict(text, &parse_error);
  if (!j || !j->is_object()) {
    *error = path + ": " + (j ? "expected a JSON object" : parse_error);
    return std::nullopt;
  }
  // The language it translates picks the table it starts from; its keys go over it.
  PhraseTable t = BuiltInPhrases(j->value("language", "en") == "de" ? SpeechLanguage::kGerman
                                                                    : SpeechLanguage::kEnglish);
  for (const auto& [key, value] : j->items()) {
    if (!value.is_string()) {
      *error = path + ": " + key + ": expected a string";
      return std::nullopt;
    }
    const std::string v = value.get<std::string>();
    if (key == "language") {
      t.language = v;
    } else if (key == "voice") {
      t.voice = v;
    } else if (t.text.count(key)) {
      t.text[key] = v;
    } else {
      *error = path + ": unknown key '" + key + "' (docs/speech.md lists the keys)";
      return std::nullopt;
    }
  }
  for (const auto& [key, needs] : Placeholders())
    for (const std::string& p : needs)
      if (t.At(key).find(p) == std::string::npos) {
        *error = path + ": " + key + ": the template lost its " + p;
        return std::nullopt;
      }
  return t;
}

std::string DistanceWords(const PhraseTable& t, double distance_m) {
  if (distance_m < 0.75) return t.At("distance.under_one");
  // Half metres while near (a person uses them to reach for a door), whole metres beyond 3 m.
  const double halves =
      distance_m <= 3.25 ? std::round(distance_m * 2) / 2 : std::round(distance_m);
  const int whole = int(halves);
  const bool half = halves - whole > 0.25;
  if (whole == 1 && !half) return t.At("distance.one");
  if (whole == 1 && half) return t.At("distance.one_half");
  return Fill(t.At(half ? "distance.half" : "distance.whole"), "n", Number(t, whole));
}

std::string DoorwayPhrase(const PhraseTable& t, const DoorwayNews& news) {
  // The same sides as the announcement's text (Announcement::Text): 5 degrees either way is ahead.
  const char* side = news.bearing_deg > 5    ? "side.left"
                     : news.bearing_deg < -5 ? "side.right"
                                             : "side.ahead";
  const char* width = news.width_m <= 0    ? nullptr
                      : news.width_m < 0.8 ? "width.narrow"
                      : news.width_m > 1.2 ? "width.wide"
                                           : nullptr;
  std::string s = t.At("doorway");
  s = Fill(s, "kind", t.At("kind"));
  s = Fill(s, "side", t.At(side));
  s = Fill(s, "distance", DistanceWords(t, news.distance_m));
  s = Fill(s, "width", width ? t.At(width) : "");
  return s;
}

std::string SafetyPhrase(const PhraseTable& t, SafetyMessage m) {
  return t.At(std::string("safety.") + SafetyMessageKey(m));
}

}  // namespace lintel::speech
