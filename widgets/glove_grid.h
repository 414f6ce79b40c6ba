// The glove's 3x3 tactors as the back of a right hand (fingers up, thumb on the left): each
// cell shows its intensity. Editable: click selects a tactor, a click on a selected one
// toggles it full/off, the wheel or +/- changes its intensity, 0-9 set it in tenths.
#pragma once

#include <QWidget>
#include <array>

#include "core/protocol/glove_protocol.h"

namespace lintel {

class GloveGrid : public QWidget {
  Q_OBJECT
 public:
  explicit GloveGrid(QWidget* parent = nullptr);
  void SetIntensities(const std::array<uint8_t, protocol::kTactors>& v);
  const std::array<uint8_t, protocol::kTactors>& intensities() const { return v_; }
  void SetEditable(bool editable);
  int selected() const { return selected_; }
  void SetSelected(int tactor);
  QSize sizeHint() const override { return {180, 180}; }
  QSize minimumSizeHint() const override { return {96, 96}; }

 signals:
  void edited(int tactor, int intensity);

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;
  void wheelEvent(QWheelEvent* e) override;
  void keyPressEvent(QKeyEvent* e) override;

 private:
  QRectF Cell(int tactor) const;
  void Set(int tactor, int value);
  std::array<uint8_t, protocol::kTactors> v_{};
  bool editable_ = false;
  int selected_ = 4;
};

}  // namespace lintel
