#include "widgets/image_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <cmath>

#include "widgets/colours.h"

namespace lintel {

ImageView::ImageView(const QString& title, ViewSync* sync, QWidget* parent)
    : QWidget(parent), title_(title), sync_(sync) {
  setMouseTracking(true);
  // A click on a pane takes the keyboard from a field, so the transport keys work again.
  setFocusPolicy(Qt::ClickFocus);
  setMinimumSize(160, 120);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setObjectName("pane:" + title);
  connect(sync_, &ViewSync::changed, this, qOverload<>(&QWidget::update));
}

void ImageView::SetImage(const QImage& image, double scale) {
  image_ = image;
  scale_ = scale;
  message_.clear();
  update();
}

void ImageView::SetOverlay(std::function<void(QPainter&)> overlay) {
  overlay_ = std::move(overlay);
  update();
}

void ImageView::SetMessage(const QString& message) {
  message_ = message;
  update();
}

QPointF ImageView::ToFrame(QPointF p) const {
  return sync_->centre() + (p - QPointF(width() / 2.0, height() / 2.0)) / sync_->zoom();
}

QImage ImageView::Render(QSizeF frame) const {
  QImage out(frame.toSize(), QImage::Format_RGB888);
  out.fill(Qt::black);
  QPainter p(&out);
  if (!image_.isNull()) {
    p.drawImage(QRectF(0, 0, image_.width() * scale_, image_.height() * scale_), image_);
    if (overlay_) {
      p.setRenderHint(QPainter::Antialiasing, true);
      overlay_(p);
    }
  }
  const QString label = message_.isEmpty() ? title_ : title_ + ": " + message_;
  p.setRenderHint(QPainter::Antialiasing, false);
  const QRect box = p.fontMetrics()
                        .boundingRect(label)
                        .adjusted(-6, -3, 6, 3)
                        .translated(10, 8 + p.fontMetrics().ascent());
  p.fillRect(box, InkColour(Ink::kShade, 150));
  p.setPen(Qt::white);
  p.drawText(box, Qt::AlignCenter, label);
  return out;
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().color(QPalette::Base).darker(115));
  if (!image_.isNull()) {
    painter.save();
    painter.translate(width() / 2.0, height() / 2.0);
    painter.scale(sync_->zoom(), sync_->zoom());
    painter.translate(-sync_->centre());
    // Exact pixels: nearest-neighbour when magnified; smoothing only when shrinking.
    painter.setRenderHint(QPainter::SmoothPixmapTransform, sync_->zoom() * scale_ < 1.0);
    painter.drawImage(QRectF(0, 0, image_.width() * scale_, image_.height() * scale_), image_);
    if (overlay_) {
      painter.setRenderHint(QPainter::Antialiasing, true);
      overlay_(painter);
    }
    painter.restore();
  }
  painter.setRenderHint(QPainter::Antialiasing, false);
  const QString label = message_.isEmpty() ? title_ : title_ + ": " + message_;
  const QRect box = painter.fontMetrics()
                        .boundingRect(label)
                        .adjusted(-6, -3, 6, 3)
                        .translated(10, 8 + painter.fontMetrics().ascent());
  painter.fillRect(box, InkColour(Ink::kShade, 150));
  painter.setPen(Qt::white);
  painter.drawText(box, Qt::AlignCenter, label);
  painted_serial_ = serial_;
  emit painted(serial_);
}

void ImageView::wheelEvent(QWheelEvent* e) {
  const double steps = e->angleDelta().y() / 120.0;
  if (steps == 0) return;
  sync_->ZoomAt(std::pow(1.25, steps), ToFrame(e->position()));
  e->accept();
}

void ImageView::mousePressEvent(QMouseEvent* e) {
  setFocus(Qt::MouseFocusReason);
  if (e->button() == Qt::LeftButton || e->button() == Qt::MiddleButton) {
    dragging_ = true;
    last_ = e->position();
    setCursor(Qt::ClosedHandCursor);
  }
}

void ImageView::mouseMoveEvent(QMouseEvent* e) {
  if (dragging_) {
    sync_->PanBy((e->position() - last_) / sync_->zoom());
    last_ = e->position();
  }
  emit hovered(ToFrame(e->position()));
}

void ImageView::mouseReleaseEvent(QMouseEvent*) {
  dragging_ = false;
  unsetCursor();
}

void ImageView::mouseDoubleClickEvent(QMouseEvent*) { sync_->Fit(size()); }

void ImageView::leaveEvent(QEvent*) { emit left(); }

void ImageView::resizeEvent(QResizeEvent*) {
  if (sync_->fitting()) sync_->Fit(size());
}

}  // namespace lintel
