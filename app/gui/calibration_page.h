// The calibration page: capture samples (a distance typed in; laser-on and laser-off frames
// of a flat target taken from the synthetic world until devices exist), a sample table
// with delete (deleting the last sample restores the previous fit), Fit with progress and
// Cancel, residual and range-uncertainty plots, a hint of where to sample next, and Save
// into the config (only an accepted calibration).
#pragma once

#include <QWidget>
#include <atomic>
#include <optional>
#include <thread>
#include <vector>

#include "calibration/laser_calibration.h"
#include "core/params.h"

class QDoubleSpinBox;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace lintel {

class CalibrationPage : public QWidget {
  Q_OBJECT
 public:
  explicit CalibrationPage(QWidget* parent = nullptr);
  ~CalibrationPage() override;
  void SetStripeParams(const StripeParams& p) { stripe_ = p; }
  // Captures a sample at `distance_m` (false with the reason shown when refused).
  bool Capture(double distance_m);
  void DeleteSample(int row);
  void Fit();  // starts the fit on a worker thread
  bool fitting() const { return fitting_; }
  const std::vector<LaserCalibration::Sample>& samples() const { return samples_; }
  const std::optional<calibration::Report>& report() const { return report_; }
  QString message() const;

 signals:
  void fitted();
  void saveRequested(const LaserCalibration& calibration);

 private:
  void ShowReport();
  void RefreshTable();
  void Plot();

  StripeParams stripe_;
  std::vector<LaserCalibration::Sample> samples_;
  // The fit for each number of samples, so that removing the last sample restores the fit
  // that was there before it.
  std::vector<std::optional<calibration::Report>> history_;
  std::optional<calibration::Report> report_;
  std::thread fit_thread_;
  std::atomic<bool> cancel_{false};
  bool fitting_ = false;
  unsigned seed_ = 200;
  QDoubleSpinBox* distance_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPlainTextEdit* text_ = nullptr;
  QLabel* status_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* fit_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  QPushButton* save_ = nullptr;
  QWidget* residual_chart_ = nullptr;
  QWidget* sigma_chart_ = nullptr;
};

}  // namespace lintel
