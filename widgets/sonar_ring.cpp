#include "widgets/sonar_ring.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

#include "core/util/angles.h"
#include "widgets/colours.h"

namespace lintel {

namespace {
constexpr double kMaxCm = protocol::kSonarNoEcho;  // 645 cm: the ring's outer edge
constexpr double kHalfWedgeDeg = 15;               // a sonar's beam, roughly
}  // namespace

SonarRing::SonarRing(QWidget* parent) : QWidget(parent) {
  setAccessibleName("Sonar ring");
  setToolTip(
      "The nine sonars around the chair, seen from above (ahead is up). "
      "Each wedge reaches the range measured at its bearing; grey: no echo.");
}

void SonarRing::SetRanges(const std::array<std::optional<int>, protocol::kSonarCount>& cm) {
  if (cm == cm_) return;
  cm_ = cm;
  update();
}

void SonarRing::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().color(QPalette::Base));
  const QPointF c = rect().center();
  const double r = std::min(width(), height()) / 2.0 - 22;
  // Range rings every metre.
  p.setPen(QPen(palette().color(QPalette::Mid), 1, Qt::DotLine));
  for (int m = 1; m * 100 < kMaxCm; ++m) {
    const double rr = r * m * 100 / kMaxCm;
    p.drawEllipse(c, rr, rr);
    p.drawText(QPointF(c.x() + 3, c.y() - rr - 2), QString("%1 m").arg(m));
  }
  int nearest = -1;
  for (int i = 0; i < protocol::kSonarCount; ++i)
    if (cm_[size_t(i)] && *cm_[size_t(i)] < kMaxCm &&
        (nearest < 0 || *cm_[size_t(i)] < *cm_[size_t(nearest)]))
      nearest = i;
  for (int i = 0; i < protocol::kSonarCount; ++i) {
    const auto& v = cm_[size_t(i)];
    const bool echo = v && *v < kMaxCm;
    const double rr = v ? r * std::min<double>(*v, kMaxCm) / kMaxCm : r;
    // Qt angles: 0 at 3 o'clock, counter-clockwise; bearing 0 is up and positive is left.
    const double start = 90 + protocol::kSonarBearingDeg[i] - kHalfWedgeDeg;
    QPainterPath wedge(c);
    wedge.arcTo(QRectF(c.x() - rr, c.y() - rr, 2 * rr, 2 * rr), start, 2 * kHalfWedgeDeg);
    wedge.closeSubpath();
    // No echo: a faint wedge, so the echoes (what the chair could hit) stand out.
    QColor fill = !v             ? palette().color(QPalette::Mid)
                  : !echo        ? InkColour(Ink::kNeutral, 40)
                  : i == nearest ? InkColour(Ink::kRefused, 200)
                                 : InkColour(Ink::kEcho, 170);
    p.fillPath(wedge, fill);
    // The reading at the wedge's tip.
    const double a = DegToRad(90 + protocol::kSonarBearingDeg[i]);
    const QPointF tip(c.x() + (r + 12) * std::cos(a), c.y() - (r + 12) * std::sin(a));
    const QString text = !v ? "?" : !echo ? "-" : QString::number(*v);
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QRectF(tip.x() - 20, tip.y() - 8, 40, 16), Qt::AlignCenter, text);
  }
  p.setPen(palette().color(QPalette::PlaceholderText));
  p.drawText(rect().adjusted(4, 0, -4, -2), Qt::AlignBottom | Qt::AlignLeft,
             "cm, ahead is up; - no echo");
  // The chair: a small rounded box with its heading.
  p.setPen(QPen(palette().color(QPalette::Text), 1.5));
  p.setBrush(palette().color(QPalette::Button));
  p.drawRoundedRect(QRectF(c.x() - 9, c.y() - 12, 18, 24), 4, 4);
  p.drawLine(c, QPointF(c.x(), c.y() - 18));
}

}  // namespace lintel
