#include "widgets/view_sync.h"

#include <algorithm>

namespace lintel {

void ViewSync::SetFrameSize(QSizeF size) {
  if (size == frame_ || size.isEmpty()) return;
  frame_ = size;
  if (fit_) centre_ = {size.width() / 2, size.height() / 2};
  emit changed();
}

void ViewSync::ZoomAt(double factor, QPointF anchor) {
  const double z = std::clamp(zoom_ * factor, 0.05, 64.0);
  // Keep `anchor` fixed on screen: its offset from the centre shrinks by the zoom ratio.
  centre_ = anchor + (centre_ - anchor) * (zoom_ / z);
  zoom_ = z;
  fit_ = false;
  emit changed();
}

void ViewSync::PanBy(QPointF d) {
  centre_ -= d;
  fit_ = false;
  emit changed();
}

void ViewSync::Fit(QSizeF pane) {
  if (pane.isEmpty()) return;
  zoom_ = std::min(pane.width() / frame_.width(), pane.height() / frame_.height());
  centre_ = {frame_.width() / 2, frame_.height() / 2};
  fit_ = true;
  emit changed();
}

void ViewSync::OneToOne() {
  zoom_ = 1.0;
  fit_ = false;
  emit changed();
}

void ViewSync::Set(double zoom, QPointF centre) {
  zoom_ = std::clamp(zoom, 0.05, 64.0);
  centre_ = centre;
  fit_ = false;
  emit changed();
}

}  // namespace lintel
