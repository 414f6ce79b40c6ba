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

QColor InkColour(Ink ink, int alpha) {
  QColor c;
  switch (ink) {
    case Ink::kVerified:
      c = {40, 200, 80};
      break;
    case Ink::kRefused:
      c = {220, 60, 50};
      break;
    case Ink::kCandidate:
      c = {255, 220, 0};
      break;
    case Ink::kStripe:
      c = {255, 40, 40};
      break;
    case Ink::kDoorLabel:
      c = {90, 200, 255};
      break;
    case Ink::kOptionalLabel:
      c = {150, 170, 200};
      break;
    case Ink::kMissed:
      c = {255, 60, 200};
      break;
    case Ink::kDistractor:
      c = {255, 160, 40};
      break;
    case Ink::kOpening:
      c = {0, 200, 200};
      break;
    case Ink::kNeutral:
      c = {200, 200, 200};
      break;
    case Ink::kSearchRegion:
      c = {80, 160, 255};
      break;
    case Ink::kTarget:
      c = {0, 220, 255};
      break;
    case Ink::kFitBand:
      c = {60, 130, 220};
      break;
    case Ink::kWall:
      c = {40, 120, 255};
      break;
    case Ink::kEcho:
      c = {60, 140, 220};
      break;
    case Ink::kTactor:
      c = {230, 120, 30};
      break;
    case Ink::kShade:
      c = {0, 0, 0};
      break;
    case Ink::kPlate:
      c = {255, 255, 255};
      break;
    case Ink::kPlotNow:
      c = {31, 119, 180};
      break;
    case Ink::kPlotPrevious:
      c = {160, 160, 160};
      break;
    case Ink::kPlotThreshold:
      c = {214, 39, 40};
      break;
    case Ink::kPlotBest:
      c = {44, 160, 44};
      break;
  }
  c.setAlpha(alpha);
  return c;
}

QColor SegmentColour(size_t i) {
  static const QColor palette[] = {{255, 80, 80},   {80, 220, 80}, {80, 160, 255}, {255, 220, 0},
                                   {255, 120, 255}, {0, 230, 230}, {255, 160, 40}, {170, 120, 255}};
  return palette[i % 8];
}

QPalette DarkPalette() {
  const QColor window(45, 45, 48), base(30, 30, 32), button(55, 55, 58), text(230, 230, 230),
      disabled(120, 120, 120);
  QPalette p;
  p.setColor(QPalette::Window, window);
  p.setColor(QPalette::WindowText, text);
  p.setColor(QPalette::Base, base);
  p.setColor(QPalette::AlternateBase, window);
  p.setColor(QPalette::Text, text);
  p.setColor(QPalette::Button, button);
  p.setColor(QPalette::ButtonText, text);
  p.setColor(QPalette::Highlight, QColor(42, 130, 218));
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::ToolTipBase, button);
  p.setColor(QPalette::ToolTipText, text);
  p.setColor(QPalette::Disabled, QPalette::Text, disabled);
  p.setColor(QPalette::Disabled, QPalette::ButtonText, disabled);
  return p;
}

QString ToneStyle(Tone tone) { return "color: " + ToneColour(tone).name(); }

QString ToneHtml(Tone tone, const QString& html) {
  return "<span style='color:" + ToneColour(tone).name() + "'>" + html + "</span>";
}

}  // namespace lintel
