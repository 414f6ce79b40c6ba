// The nine sonars as a ring around the chair seen from above: one wedge per sonar at its
// bearing, filled out to its range (0-6.45 m; grey when there is no echo), nearest in red.
#pragma once

#include <QWidget>
#include <array>
#include <optional>

#include "core/protocol/controller_protocol.h"

namespace lintel {

class SonarRing : public QWidget {
  Q_OBJECT
 public:
  explicit SonarRing(QWidget* parent = nullptr);
  void SetRanges(const std::array<std::optional<int>, protocol::kSonarCount>& cm);
  QSize sizeHint() const override { return {260, 260}; }
  QSize minimumSizeHint() const override { return {160, 160}; }

 protected:
  void paintEvent(QPaintEvent*) override;

 private:
  std::array<std::optional<int>, protocol::kSonarCount> cm_{};
};

}  // namespace lintel
