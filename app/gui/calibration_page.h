// The calibration page: capture samples (a distance typed in; with the controller connected,
// N laser pairs of the flat target taken through it and the camera, the median row kept with
// its frames; without one, a synthetic target rendered here), the front sonar as a check on
// the typed distance, a samples file to save and reopen (the one `calibrate --samples` reads),
// a sample table
// with delete (deleting the last sample restores the previous fit), Fit with progress and
// Cancel, residual and range-uncertainty plots, a hint of where to sample next, and Save
// into the config (only an accepted calibration).
#pragma once

#include <QWidget>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "calibration/laser_calibration.h"
#include "calibration/samples_file.h"
#include "core/laser/target_row.h"
#include "core/params/params.h"
#include "core/rig/pair_taker.h"
#include "core/sources/frame_source.h"
#include "core/util/background_worker.h"

class QDoubleSpinBox;
class QLabel;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

class QVBoxLayout;

namespace lintel {

class DeviceHub;
class RigPairs;

class CalibrationPage : public QWidget {
  Q_OBJECT
 public:
  explicit CalibrationPage(QWidget* parent = nullptr);
  ~CalibrationPage() override;
  void SetStripeParams(const StripeParams& p) { stripe_ = p; }
  void SetLoopParams(const LoopParams& p) { loop_ = p; }
  // The rig: the controller, and the camera for a target at a distance (a sim: camera places
  // the synthetic target there). Without a connected controller captures are synthetic.
  using CameraFactory =
      std::function<std::unique_ptr<FrameSource>(double distance_m, QString* error)>;
  void SetRig(DeviceHub* hub, RigPairs* pairs, CameraFactory camera);
  bool rig_connected() const;
  // Captures a sample at `distance_m`: from the rig (asynchronous: captureDone follows) or
  // synthetic (done at once). False with the reason shown when refused.
  bool Capture(double distance_m);
  bool capturing() const;
  RigPairs* rig_pairs() { return rig_pairs_; }
  // The samples with their frames, as `calibrate --samples` reads them.
  bool SaveSamples(const QString& path, QString* error);
  bool LoadSamples(const QString& path, QString* error);
  // The target's image columns (nullopt: the widest flat run of the stripe).
  void SetTargetColumns(std::optional<ColumnSpan> span);
  // "Mark on Original": while on, a drag across the Original pane sets the target's columns.
  bool marking() const;
  void SetMarking(bool on);
  std::optional<ColumnSpan> target_columns() const;
  void DeleteSample(int row);
  void Fit();  // starts the fit on a worker thread
  bool fitting() const { return fitting_; }
  const std::vector<LaserCalibration::Sample>& samples() const { return samples_; }
  const std::optional<calibration::Report>& report() const { return report_; }
  QString message() const;

 signals:
  void fitted();
  void captureDone(bool ok);
  void saveRequested(const LaserCalibration& calibration);

 private:
  void BuildTargetRows(QVBoxLayout* layout);
  void BuildSampleTable(QVBoxLayout* layout);
  void BuildFitRow(QVBoxLayout* layout);
  void BuildReport(QVBoxLayout* layout);
  void ShowReport();
  void OnFitted(const calibration::Report& r);  // the fit's result, on the UI thread
  void EndFit();                                // the Fit and Cancel buttons as when idle
  bool AddSample(const calibration::StoredSample& s, const QString& how);
  void OnPair(const loop::LaserPair& pair);
  void FinishCapture();
  void ShowPair(const loop::LaserPair& pair, const TargetRow& row);
  void RefreshTable();
  void Plot();

  StripeParams stripe_;
  LoopParams loop_;
  DeviceHub* hub_ = nullptr;
  CameraFactory camera_;
  RigPairs* rig_pairs_ = nullptr;  // shared with the laser pairs mode: one laser
  bool capturing_ = false;
  double capture_distance_m_ = 0;
  std::vector<TargetRow> capture_rows_;
  std::vector<calibration::PairImages> capture_frames_;
  std::vector<LaserCalibration::Sample> samples_;
  // Per sample: how it was measured, and its pairs' frames (empty for synthetic ones).
  std::vector<calibration::StoredSample> stored_;
  std::vector<std::vector<calibration::PairImages>> frames_;
  // The fit for each number of samples, so that removing the last sample restores the fit
  // that was there before it.
  std::vector<std::optional<calibration::Report>> history_;
  std::optional<calibration::Report> report_;
  bool fitting_ = false;
  unsigned seed_ = 200;
  QDoubleSpinBox* distance_ = nullptr;
  QSpinBox* pairs_ = nullptr;
  QPushButton* mark_ = nullptr;
  QSpinBox* first_column_ = nullptr;  // the target's columns; "auto": the widest flat stripe
  QSpinBox* last_column_ = nullptr;
  QLabel* sonar_ = nullptr;
  QLabel* preview_ = nullptr;
  QPushButton* capture_button_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPlainTextEdit* text_ = nullptr;
  QLabel* status_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* fit_ = nullptr;
  QPushButton* cancel_button_ = nullptr;
  QPushButton* save_ = nullptr;
  QWidget* residual_chart_ = nullptr;
  QWidget* sigma_chart_ = nullptr;
  BackgroundWorker fit_worker_{"calibration fit"};  // last: cancelled and joined first
};

}  // namespace lintel
