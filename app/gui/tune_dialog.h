// The GUI's parameter search: the same tuner as `lintel --no-gui tune`, on the metrics
// panel's set, with progress and Cancel; the result is saved as the set's preset
// (tuned-SETNAME, one per set, replaced by the next run) and applied when the user says so.
#pragma once

#include <QDialog>
#include <QElapsedTimer>
#include <memory>

#include "core/tune/tuner.h"
#include "core/util/background_worker.h"

class QCheckBox;
class QLabel;
class QTextBrowser;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace lintel {

class TuneDialog : public QDialog {
  Q_OBJECT
 public:
  TuneDialog(std::shared_ptr<const LabelledSet> set, const DetectorParams& base, QString preset_dir,
             QWidget* parent = nullptr);
  ~TuneDialog() override;

  void Start();
  void Cancel();
  bool running() const { return running_; }
  QString status_text() const;
  QSpinBox* folds() const { return folds_; }
  QSpinBox* budget() const { return budget_; }
  const std::optional<tune::TuneResult>& result() const { return result_; }
  QString saved_preset() const { return saved_preset_; }
  QPushButton* apply_button() const { return apply_; }
  // The preset name for a set: "tuned-" and its source's name ("tuned-corridor", "tuned-walk").
  static QString PresetNameFor(const LabelledSet& set);

 signals:
  // The user applied the tuned config, saved as preset `name` (in the preset folder).
  void presetReady(QString name);
  void done(bool cancelled);

 private:
  void OnFinished(std::shared_ptr<tune::TuneResult> r);
  void OnFailed(const QString& why);
  void ShowProgress(const tune::TuneProgress& p, const tune::TuneOptions& o);

  std::shared_ptr<const LabelledSet> set_;
  DetectorParams base_;
  QString preset_dir_;
  QSpinBox* folds_;
  QSpinBox* budget_;
  QCheckBox* threshold_;
  QProgressBar* progress_;
  QLabel* status_;
  QTextBrowser* report_;  // the report, rendered from its Markdown
  QPushButton* start_;
  QPushButton* cancel_;
  QPushButton* apply_;
  tune::TuneOptions options_;  // of the run started last
  bool running_ = false;
  std::optional<tune::TuneResult> result_;
  QString saved_preset_;
  QElapsedTimer clock_;              // since Start: the time-left estimate
  BackgroundWorker worker_{"tune"};  // last: cancelled and joined before the rest goes
};

}  // namespace lintel
