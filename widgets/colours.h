// The one colour table of the bench: its own text and controls (status lines, banners,
// states; chosen to read on both the light and the dark theme), what is drawn over images and
// in plots (one colour per meaning, the same in every pane: "verified" is one green), and the
// dark theme. No widget writes a colour literal of its own.
#pragma once

#include <QColor>
#include <QPalette>
#include <QString>
#include <cstddef>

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

// What is drawn over camera images, on the Lines and Doors panes, in run mode, the labelling
// mode and the plots.
enum class Ink {
  kVerified,       // verified by the laser (candidates, tracks, range segments)
  kRefused,        // refused by the laser; also a candidate's fill while camera-only
  kCandidate,      // a candidate not yet verified
  kStripe,         // the laser stripe and points on it
  kDoorLabel,      // a labelled door, and the synthetic world's doors
  kOptionalLabel,  // a label that need not be found (far or partly seen)
  kMissed,         // a labelled door nothing matched
  kDistractor,     // a labelled distractor (cabinet, notice board, ...)
  kOpening,        // the synthetic world's other openings (a junction)
  kNeutral,        // traps of the synthetic world, a tactor at rest
  kSearchRegion,   // where lintels are searched for
  kTarget,         // the calibration target's columns and row
  kFitBand,        // the calibration's uncertainty band
  kWall,           // wall segments on the range plot
  kEcho,           // a sonar's echo
  kTactor,         // a glove tactor vibrating
  kShade,          // the dark plate behind text over an image
  kPlate,          // the light plate behind text on a plot
  kPlotNow,        // the current curve
  kPlotPrevious,   // the curve before the last change
  kPlotThreshold,  // the point at the configured threshold
  kPlotBest,       // the best point
};
QColor InkColour(Ink ink, int alpha = 255);
// Distinct colours for neighbouring segments on the Lines pane (i cycles through eight).
QColor SegmentColour(size_t i);
// The dark theme's palette (View > Theme > Dark).
QPalette DarkPalette();
// "color: #rrggbb" for a label's style sheet, and the same wrapped around HTML text.
QString ToneStyle(Tone tone);
QString ToneHtml(Tone tone, const QString& html);

}  // namespace lintel
