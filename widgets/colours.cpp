#include "widgets/colours.h"

namespace lintel {

QColor ToneColour(Tone tone) {
  switch (tone) {
    case Tone::kError:
      return {0xc0, 0x39, 0x2b};
    case Tone::kWarning:
      return {0xd6, 0x89, 0x10};
    case Tone::kOk:
      return {0x2e, 0x8b, 0x57};
    case Tone::kInfo:
      return {0x2e, 0x86, 0xc1};
    case Tone::kMuted:
      return {0x80, 0x80, 0x80};
    case Tone::kStop:
      return {0x7f, 0x00, 0x00};
  }
  return {};
}

QString ToneStyle(Tone tone) { return "color: " + ToneColour(tone).name(); }

QString ToneHtml(Tone tone, const QString& html) {
  return "<span style='color:" + ToneColour(tone).name() + "'>" + html + "</span>";
}

}  // namespace lintel
