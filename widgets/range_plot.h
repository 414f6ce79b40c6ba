// The range pane: the laser's range per image column (forward distance, m) under the image,
// the wall segments found in it, and each candidate's column span coloured by its verdict.
#pragma once

#include <QWidget>
#include <optional>

#include "core/laser/laser_frame.h"

namespace lintel {

struct RangeCandidate {
  double u0 = 0, u1 = 0;  // frame columns
  Verification verdict;
};

class RangePlot : public QWidget {
  Q_OBJECT
 public:
  explicit RangePlot(QWidget* parent = nullptr);
  void SetData(const std::optional<LaserFrame>& laser, std::vector<RangeCandidate> candidates,
               int width);
  void SetMessage(const QString& message);
  QSize sizeHint() const override { return {640, 220}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  std::optional<LaserFrame> laser_;
  std::vector<RangeCandidate> candidates_;
  int width_ = 640;
  QString message_;
};

}  // namespace lintel
