// The zoom and pan shared by every image pane, in frame pixels, so all panes show the same
// part of the frame at the same scale.
#pragma once

#include <QObject>
#include <QPointF>
#include <QSizeF>

namespace lintel {

class ViewSync : public QObject {
  Q_OBJECT
 public:
  explicit ViewSync(QObject* parent = nullptr) : QObject(parent) {}
  double zoom() const { return zoom_; }       // screen (logical) pixels per frame pixel
  QPointF centre() const { return centre_; }  // frame pixel at the centre of each pane
  bool fitting() const { return fit_; }
  QSizeF frame_size() const { return frame_; }

  void SetFrameSize(QSizeF size);
  // Zooms by `factor` keeping frame point `anchor` under the same screen point.
  void ZoomAt(double factor, QPointF anchor);
  void PanBy(QPointF frame_delta);
  void Fit(QSizeF pane);  // the whole frame in a pane of this size; stays fitted on resize
  void OneToOne();
  void Set(double zoom, QPointF centre);

 signals:
  void changed();

 private:
  double zoom_ = 1.0;
  QPointF centre_{320, 240};
  QSizeF frame_{640, 480};
  bool fit_ = true;
};

}  // namespace lintel
