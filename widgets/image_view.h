// One image pane: an image drawn in frame coordinates with the shared zoom and pan, exact
// pixels when zoomed in (no smoothing), overlays drawn on top in frame coordinates, and the
// frame pixel under the mouse reported for the inspector.
#pragma once

#include <QImage>
#include <QWidget>
#include <functional>

#include "widgets/view_sync.h"

namespace lintel {

class ImageView : public QWidget {
  Q_OBJECT
 public:
  ImageView(const QString& title, ViewSync* sync, QWidget* parent = nullptr);
  // `scale`: frame pixels per image pixel (2 for the half-resolution working images).
  void SetImage(const QImage& image, double scale = 1.0);
  // Drawn after the image, with the painter already in frame coordinates.
  void SetOverlay(std::function<void(QPainter&)> overlay);
  void SetMessage(const QString& message);  // shown over an empty pane
  const QImage& image() const { return image_; }
  double image_scale() const { return scale_; }
  QString title() const { return title_; }
  // The image and overlays at 1:1 over a whole frame of `frame` pixels, titled (snapshots).
  QImage Render(QSizeF frame) const;
  // Frame point under widget point `p`.
  QPointF ToFrame(QPointF p) const;
  uint64_t paint_serial() const { return painted_serial_; }
  void SetSerial(uint64_t serial) { serial_ = serial; }

 signals:
  void hovered(QPointF frame_point);
  void left();
  void painted(uint64_t serial);

 protected:
  void paintEvent(QPaintEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void leaveEvent(QEvent*) override;
  void resizeEvent(QResizeEvent*) override;

 private:
  QString title_;
  ViewSync* sync_;
  QImage image_;
  double scale_ = 1.0;
  std::function<void(QPainter&)> overlay_;
  QString message_;
  bool dragging_ = false;
  QPointF last_;
  uint64_t serial_ = 0, painted_serial_ = 0;
};

}  // namespace lintel
