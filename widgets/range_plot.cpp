#include "widgets/range_plot.h"

#include <QPainter>
#include <QPixmap>
#include <algorithm>

#include "widgets/colours.h"

namespace lintel {

RangePlot::RangePlot(QWidget* parent) : QWidget(parent) {
  setObjectName("range-plot");
  setMinimumHeight(140);
}

void RangePlot::SetData(const std::optional<LaserFrame>& laser,
                        std::vector<RangeCandidate> candidates, int width) {
  laser_ = laser;
  candidates_ = std::move(candidates);
  width_ = std::max(1, width);
  message_.clear();
  update();
}

void RangePlot::SetMessage(const QString& message) {
  message_ = message;
  laser_.reset();
  candidates_.clear();
  update();
}

void RangePlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().color(QPalette::Base));
  const QRectF plot = QRectF(rect()).adjusted(44, 8, -8, -22);
  const double zmax = 6.0;  // m shown
  auto X = [&](double column) { return plot.left() + column / width_ * plot.width(); };
  auto Y = [&](double z) { return plot.bottom() - std::clamp(z / zmax, 0.0, 1.0) * plot.height(); };
  p.setPen(palette().color(QPalette::Mid));
  for (int m = 0; m <= 6; ++m) {
    p.drawLine(QPointF(plot.left(), Y(m)), QPointF(plot.right(), Y(m)));
    p.drawText(QRectF(0, Y(m) - 8, 40, 16), Qt::AlignRight | Qt::AlignVCenter,
               QString("%1 m").arg(m));
  }
  p.drawText(QRectF(plot.left(), plot.bottom() + 4, plot.width(), 16), Qt::AlignCenter,
             "image column; forward range of the laser return");
  if (!message_.isEmpty() || !laser_) {
    p.setPen(palette().color(QPalette::Text));
    // Wrapped inside the plot: a long message is never cut at the right edge.
    p.drawText(plot.adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap,
               message_.isEmpty() ? "no laser data" : message_);
    return;
  }
  // Candidates: green verified, red refused, with the reason; one text line each, stacked
  // so that neighbouring candidates' reasons do not print over each other.
  const qreal line = p.fontMetrics().height();
  std::vector<const RangeCandidate*> by_column;
  for (const RangeCandidate& c : candidates_) by_column.push_back(&c);
  std::sort(by_column.begin(), by_column.end(),
            [](const RangeCandidate* a, const RangeCandidate* b) { return a->u0 < b->u0; });
  int row = 0;
  for (const RangeCandidate* candidate : by_column) {
    const RangeCandidate& c = *candidate;
    const QColor colour = InkColour(c.verdict.verified ? Ink::kVerified : Ink::kRefused,
                                    c.verdict.verified ? 60 : 50);
    const QRectF span(QPointF(X(c.u0), plot.top()), QPointF(X(c.u1), plot.bottom()));
    p.fillRect(span, colour);
    p.setPen(InkColour(c.verdict.verified ? Ink::kVerified : Ink::kRefused));
    const QString text = c.verdict.verified ? QString("verified %1 m wide at %2 m")
                                                  .arg(c.verdict.width_m, 0, 'f', 2)
                                                  .arg(c.verdict.distance_m, 0, 'f', 1)
                                            : QString::fromStdString(c.verdict.reason);
    // Inside the plot: a reason next to the right edge is moved left, not cut.
    const qreal w = std::min<qreal>(p.fontMetrics().horizontalAdvance(text) + 6, plot.width());
    const QRectF where(std::min(span.left() + 2, plot.right() - w), plot.top() + 2 + line * row++,
                       w, line);
    p.fillRect(where, InkColour(Ink::kPlate, 200));
    p.drawText(where.adjusted(3, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, text);
  }
  // Returns: one pre-drawn dot blitted per return. 640 drawEllipse calls were about half of a
  // slider step's repaint (each ellipse is flattened from Bezier curves).
  static const QPixmap dot = [] {
    QPixmap d(4, 4);
    d.fill(Qt::transparent);
    QPainter dp(&d);
    dp.setRenderHint(QPainter::Antialiasing);
    dp.setPen(Qt::NoPen);
    dp.setBrush(InkColour(Ink::kStripe));
    dp.drawEllipse(QPointF(2, 2), 1.6, 1.6);
    return d;
  }();
  for (const RangePoint& q : laser_->range.points)
    p.drawPixmap(QPointF(X(q.column) - 2, Y(q.z) - 2), dot);
  // Wall segments as lines through their end points.
  QPen seg(InkColour(Ink::kWall), 2.5);
  p.setPen(seg);
  for (const WallSegment& s : laser_->walls) {
    const RangePoint& a = laser_->range.points[size_t(s.first)];
    const RangePoint& b = laser_->range.points[size_t(s.last)];
    p.drawLine(QPointF(X(a.column), Y(a.z)), QPointF(X(b.column), Y(b.z)));
  }
  // Legend, top right.
  const QString returns = "laser returns", walls = "wall segments";
  const qreal lw =
      p.fontMetrics().horizontalAdvance(returns) + p.fontMetrics().horizontalAdvance(walls) + 70;
  const QRectF legend(plot.right() - lw, plot.bottom() - line - 4, lw, line + 2);
  p.setPen(Qt::NoPen);
  p.setBrush(InkColour(Ink::kPlate, 210));
  p.drawRect(legend);
  p.setBrush(InkColour(Ink::kStripe));
  p.drawEllipse(QPointF(legend.left() + 8, legend.center().y()), 3, 3);
  p.setPen(palette().color(QPalette::Text));
  const qreal rw = p.fontMetrics().horizontalAdvance(returns);
  p.drawText(QPointF(legend.left() + 16, legend.center().y() + line / 3), returns);
  p.setPen(seg);
  const qreal sx = legend.left() + 28 + rw;
  p.drawLine(QPointF(sx, legend.center().y()), QPointF(sx + 14, legend.center().y()));
  p.setPen(palette().color(QPalette::Text));
  p.drawText(QPointF(sx + 20, legend.center().y() + line / 3), walls);
}

}  // namespace lintel
