// The metrics panel: a labelled set attached (YOLO images or a sim: scene), detection
// quality over all of it recomputed in the background on every parameter change, the
// change from the previous parameters, the precision-recall curve over the score threshold,
// and the missed doors and false positives, each a click away from its image.
#pragma once

#include <QWidget>
#include <memory>
#include <optional>

#include "app/gui/metrics_engine.h"

class QChartView;
class QLabel;
class QLineSeries;
class QListWidget;
class QProgressBar;
class QPushButton;
class QScatterSeries;
class QComboBox;
class QValueAxis;

class QVBoxLayout;

namespace lintel {

class MetricsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit MetricsPanel(QWidget* parent = nullptr);

  // Attaches a set; evaluation follows SetParams.
  void AttachImages(const QString& images_dir, const QString& labels_dir, FrameFit fit);
  void AttachSim(const QString& spec, int max_frames = -1);
  // A video (or recording) with a video labels file (JSON lines), frames first..last.
  void AttachVideo(const QString& source, const QString& labels_file, FrameFit fit, int first = 0,
                   int last = -1);
  void SetParams(const DetectorParams& params);
  // What the changes are measured against: the parameters before the current undo step (the
  // bench sets them when a drag or an edit starts), not whatever was computed last (a value
  // mid-drag). Results are kept per parameter set, so the baseline's is shown once known.
  void SetBaseline(const DetectorParams& params);
  // A baseline the user pins (Compare with: a preset): changes are measured against it until
  // Unpin(), whatever the undo steps; it is evaluated first if it never was.
  void PinBaseline(const DetectorParams& params, const QString& name);
  void Unpin();
  bool pinned() const { return pinned_; }
  // The names offered in "Compare with" after "before this step".
  void SetBaselineChoices(const QStringList& presets);

  MetricsEngine* engine() { return engine_; }
  std::shared_ptr<const MetricsResult> current() const { return current_; }
  QString status_text() const;
  std::shared_ptr<const MetricsResult> previous() const { return previous_; }
  std::shared_ptr<const LabelledSet> set() const { return engine_->set(); }
  QString MetricText(const QString& name) const;  // "recall", "precision", ... as shown
  QListWidget* findings() const { return findings_; }
  QChartView* chart() const { return chart_; }

 signals:
  // A missed door or false positive was clicked: show item `source_index` of `source`.
  void jumpTo(QString source, int source_index);
  void tuneRequested();
  void attachImagesRequested();
  void attachSimRequested();
  void attachVideoRequested();
  void baselineRequested(const QString& preset);  // "" = before this step

 private:
  void BuildHeader(QVBoxLayout* layout);
  void BuildNumbers(QVBoxLayout* layout);
  void BuildChart();
  void ConnectEngine();
  void OnFinished(std::shared_ptr<const MetricsResult> r);
  void ShowMetrics();
  void ShowCurve();
  void ShowFindings();

  MetricsEngine* engine_;
  std::optional<DetectorParams> params_;
  std::shared_ptr<const MetricsResult> current_, previous_;  // previous_: the baseline's result
  std::vector<double> baseline_;
  bool pinned_ = false;
  bool evaluating_baseline_ = false;  // the engine runs the pinned baseline; then params_ again
  QComboBox* compare_ = nullptr;
  std::map<std::vector<double>, std::shared_ptr<const MetricsResult>> seen_;  // the last few
  QLabel* set_label_;
  QProgressBar* progress_;
  QLabel* status_;
  std::map<QString, QLabel*> values_, titles_;
  QChartView* chart_;
  QLineSeries* curve_;
  QLineSeries* previous_curve_;
  QScatterSeries* at_threshold_;
  QScatterSeries* best_;
  QListWidget* findings_;
  QPushButton* tune_;
};

}  // namespace lintel
