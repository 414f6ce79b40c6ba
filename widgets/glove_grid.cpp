#include "widgets/glove_grid.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <algorithm>

namespace lintel {

GloveGrid::GloveGrid(QWidget* parent) : QWidget(parent) {
  setAccessibleName("Glove tactors");
  setToolTip("The back of the right hand: fingers up, thumb on the left.");
}

void GloveGrid::SetEditable(bool editable) {
  editable_ = editable;
  setFocusPolicy(editable ? Qt::StrongFocus : Qt::NoFocus);
  update();
}

void GloveGrid::SetIntensities(const std::array<uint8_t, protocol::kTactors>& v) {
  if (v == v_) return;
  v_ = v;
  update();
}

void GloveGrid::SetSelected(int tactor) {
  selected_ = std::clamp(tactor, 0, protocol::kTactors - 1);
  update();
}

// Room for the hand's labels (fingers, wrist, thumb) when the grid is large enough to read them.
static bool Labelled(const QWidget& w) { return std::min(w.width(), w.height()) >= 150; }

QRectF GloveGrid::Cell(int tactor) const {
  const double margin = Labelled(*this) ? 2 * fontMetrics().height() + 4 : 8.0;
  const double side = std::min(width(), height()) - margin;
  const double cell = side / 3;
  const QPointF origin((width() - side) / 2, (height() - side) / 2);
  return QRectF(origin.x() + (tactor % 3) * cell + 3, origin.y() + (tactor / 3) * cell + 3,
                cell - 6, cell - 6);
}

void GloveGrid::Set(int tactor, int value) {
  value = std::clamp(value, 0, 255);
  if (v_[size_t(tactor)] == value) return;
  v_[size_t(tactor)] = uint8_t(value);
  update();
  emit edited(tactor, value);
}

void GloveGrid::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.setRenderHint(QPainter::Antialiasing);
  p.fillRect(rect(), palette().color(QPalette::Window));
  if (Labelled(*this)) {
    // The back of a right hand: fingers up, wrist down, thumb on the left.
    const QRectF grid = Cell(0).united(Cell(protocol::kTactors - 1)).adjusted(-3, -3, 3, 3);
    const qreal line = fontMetrics().height();
    p.setPen(palette().color(QPalette::PlaceholderText));
    p.drawText(QRectF(grid.left(), grid.top() - line - 2, grid.width(), line), Qt::AlignCenter,
               "fingers");
    p.drawText(QRectF(grid.left(), grid.bottom() + 2, grid.width(), line), Qt::AlignCenter,
               "wrist");
    p.save();
    p.translate(grid.left() - 4, grid.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-grid.height() / 2, -line, grid.height(), line), Qt::AlignCenter, "thumb");
    p.restore();
  }
  for (int t = 0; t < protocol::kTactors; ++t) {
    const QRectF r = Cell(t);
    const int v = v_[size_t(t)];
    QColor on(230, 120, 30);
    QColor fill = palette().color(QPalette::Base);
    if (v > 0) {
      const double a = 0.25 + 0.75 * v / 255.0;
      fill = QColor::fromRgbF(float(fill.redF() * (1 - a) + on.redF() * a),
                              float(fill.greenF() * (1 - a) + on.greenF() * a),
                              float(fill.blueF() * (1 - a) + on.blueF() * a));
    }
    p.setBrush(fill);
    const bool sel = editable_ && t == selected_;
    p.setPen(QPen(sel ? palette().color(QPalette::Highlight) : palette().color(QPalette::Mid),
                  sel ? 3 : 1));
    p.drawEllipse(r.adjusted(2, 2, -2, -2));
    p.setPen(palette().color(QPalette::Text));
    if (v > 0 || editable_) p.drawText(r, Qt::AlignCenter, QString::number(v));
  }
}

void GloveGrid::mousePressEvent(QMouseEvent* e) {
  if (!editable_) return;
  for (int t = 0; t < protocol::kTactors; ++t) {
    if (!Cell(t).contains(e->position())) continue;
    if (t == selected_) Set(t, v_[size_t(t)] ? 0 : 255);
    SetSelected(t);
    return;
  }
}

void GloveGrid::wheelEvent(QWheelEvent* e) {
  if (!editable_) return;
  Set(selected_, v_[size_t(selected_)] + (e->angleDelta().y() > 0 ? 16 : -16));
}

void GloveGrid::keyPressEvent(QKeyEvent* e) {
  if (!editable_) return QWidget::keyPressEvent(e);
  const int k = e->key();
  if (k >= Qt::Key_0 && k <= Qt::Key_9) {
    Set(selected_, (k - Qt::Key_0) == 9 ? 255 : (k - Qt::Key_0) * 255 / 9);
  } else if (k == Qt::Key_Plus || k == Qt::Key_Equal) {
    Set(selected_, v_[size_t(selected_)] + 16);
  } else if (k == Qt::Key_Minus) {
    Set(selected_, v_[size_t(selected_)] - 16);
  } else if (k == Qt::Key_Left) {
    SetSelected(selected_ % 3 ? selected_ - 1 : selected_);
  } else if (k == Qt::Key_Right) {
    SetSelected(selected_ % 3 < 2 ? selected_ + 1 : selected_);
  } else if (k == Qt::Key_Up) {
    SetSelected(selected_ >= 3 ? selected_ - 3 : selected_);
  } else if (k == Qt::Key_Down) {
    SetSelected(selected_ < 6 ? selected_ + 3 : selected_);
  } else {
    QWidget::keyPressEvent(e);
  }
}

}  // namespace lintel
