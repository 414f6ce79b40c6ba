// The one colour table of the bench's own text and controls (status lines, banners, states),
// chosen to read on both the light and the dark theme, so no widget writes a colour literal
// of its own. Colours drawn on images (candidates, labels, stripe) are in the panes' legend.
#pragma once

#include <QColor>
#include <QString>

namespace lintel {

enum class Tone {
  kError,    // failed, refused, a fault: red
  kWarning,  // needs attention, not a failure: amber
  kOk,       // connected, accepted: green
  kInfo,     // neutral progress: blue
  kMuted,    // secondary text: grey
  kStop,     // the emergency-stop banner and button background: dark red
};

QColor ToneColour(Tone tone);
// "color: #rrggbb" for a label's style sheet, and the same wrapped around HTML text.
QString ToneStyle(Tone tone);
QString ToneHtml(Tone tone, const QString& html);

}  // namespace lintel
