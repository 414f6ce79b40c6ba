// Runs tune::Tune on its own thread; progress and the result are posted back.
#include "app/gui/tune_dialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QTextBrowser>
#include <QVBoxLayout>
#include <cmath>

#include "app/gui/ui_post.h"
#include "core/config/config.h"
#include "core/params/param_table.h"
#include "core/tune/tune_report.h"

namespace lintel {

TuneDialog::TuneDialog(std::shared_ptr<const LabelledSet> set, const DetectorParams& base,
                       QString preset_dir, QWidget* parent)
    : QDialog(parent), set_(std::move(set)), base_(base), preset_dir_(std::move(preset_dir)) {
  setWindowTitle("Tune parameters");
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(
      "Searches the parameters that decide what is found (CMA-ES over the parameter table's "
      "ranges) to maximise F1 on:\n" +
          QString::fromStdString(set_->Description()) +
          "\nEach fold is tuned without its own images and scored on them.",
      this));
  auto* form = new QFormLayout;
  folds_ = new QSpinBox(this);
  folds_->setRange(1, 10);
  folds_->setValue(5);
  folds_->setToolTip("Cross-validation folds (1: no cross-validation)");
  form->addRow("Folds:", folds_);
  budget_ = new QSpinBox(this);
  budget_->setRange(5, 5000);
  budget_->setValue(100);
  budget_->setSuffix(" evaluations per search");
  form->addRow("Budget:", budget_);
  threshold_ = new QCheckBox("Also choose the score threshold (score.min)", this);
  form->addRow(threshold_);
  layout->addLayout(form);
  progress_ = new QProgressBar(this);
  layout->addWidget(progress_);
  status_ = new QLabel("Not started", this);
  layout->addWidget(status_);
  report_ = new QTextBrowser(this);
  report_->setReadOnly(true);
  report_->setMinimumSize(720, 300);
  layout->addWidget(report_, 1);
  auto* buttons = new QDialogButtonBox(this);
  start_ = buttons->addButton("Start", QDialogButtonBox::AcceptRole);
  cancel_ = buttons->addButton("Cancel", QDialogButtonBox::RejectRole);
  cancel_->setEnabled(false);
  apply_ = buttons->addButton("Apply", QDialogButtonBox::ApplyRole);
  apply_->setObjectName("tune-apply");
  apply_->setEnabled(false);
  apply_->setToolTip("Load the tuned parameters (one undo step) and select their preset");
  connect(apply_, &QPushButton::clicked, this, [this] {
    if (saved_preset_.isEmpty()) return;
    apply_->setEnabled(false);
    emit presetReady(saved_preset_);
  });
  auto* close = buttons->addButton(QDialogButtonBox::Close);
  connect(start_, &QPushButton::clicked, this, &TuneDialog::Start);
  connect(cancel_, &QPushButton::clicked, this, &TuneDialog::Cancel);
  connect(close, &QPushButton::clicked, this, [this] {
    Cancel();
    reject();
  });
  layout->addWidget(buttons);
}

TuneDialog::~TuneDialog() = default;

void TuneDialog::Start() {
  if (running_) return;
  running_ = true;
  start_->setEnabled(false);
  cancel_->setEnabled(true);
  apply_->setEnabled(false);
  saved_preset_.clear();
  tune::TuneOptions& o = options_;  // kept: the report describes the run as it was started
  o = {};
  o.folds = folds_->value();
  o.evaluations = budget_->value();
  o.tune_threshold = threshold_->isChecked();
  const int searches = (set_->groups.size() >= 2 ? int(set_->groups.size())
                        : o.folds >= 2           ? o.folds
                                                 : 0) +
                       1;
  progress_->setRange(0, searches * o.evaluations);
  progress_->setValue(0);
  status_->setText("Evaluating the base parameters...");
  clock_.start();
  report_->clear();
  worker_.Post(0, {[this, o](const JobControl& control) {
                     auto r = std::make_shared<tune::TuneResult>(tune::Tune(
                         *set_, base_, o,
                         [this, o](const tune::TuneProgress& p) {
                           PostToUi(this, [this, p, o] { ShowProgress(p, o); });
                         },
                         control.cancel_flag()));
                     PostToUi(this, [this, r] { OnFinished(r); });
                   },
                   {},
                   [this](const std::string& message) {
                     const QString why = QString::fromStdString(message);
                     PostToUi(this, [this, why] { OnFailed(why); });
                   }});
}

void TuneDialog::ShowProgress(const tune::TuneProgress& p, const tune::TuneOptions& o) {
  const int done = p.search * o.evaluations + p.evaluations;
  progress_->setValue(done);
  const bool fold = p.search + 1 < p.searches;
  // Time left, from the pace so far (evaluations cost alike).
  const double elapsed = double(clock_.elapsed()) / 1000.0;
  const double left = done > 0 ? elapsed / done * (progress_->maximum() - done) : 0;
  status_->setText((fold ? QString("Fold %1 of %2").arg(p.search + 1).arg(p.searches - 1)
                         : QString("Final search")) +
                   QString(": evaluation %1 of %2, best F1 %3; about %4 s left")
                       .arg(p.evaluations)
                       .arg(p.budget)
                       .arg(p.best, 0, 'f', 3)
                       .arg(std::lround(left)));
}

void TuneDialog::OnFailed(const QString& why) {
  running_ = false;
  start_->setEnabled(true);
  cancel_->setEnabled(false);
  progress_->setValue(0);
  status_->setText("Tuning failed: " + why + "; nothing was changed");
  emit done(false);
}

QString TuneDialog::status_text() const { return status_->text(); }

void TuneDialog::Cancel() {
  if (!running_) return;
  worker_.Cancel();
  status_->setText("Cancelling...");
}

void TuneDialog::OnFinished(std::shared_ptr<tune::TuneResult> r) {
  running_ = false;
  start_->setEnabled(true);
  cancel_->setEnabled(false);
  if (r->cancelled) {
    status_->setText("Cancelled: nothing was changed");
    emit done(true);
    return;
  }
  report_->setMarkdown(
      QString::fromStdString(tune::ReportMarkdown(*r, base_, set_->Description(), options_)));
  result_ = *r;
  const QString name = PresetNameFor(*set_);
  QDir().mkpath(preset_dir_);
  Config config;
  config.detector = r->tuned;
  std::string error;
  if (!SaveConfigFile((preset_dir_ + "/" + name + ".json").toStdString(), config, &error)) {
    status_->setText("Cannot save the preset: " + QString::fromStdString(error));
    emit done(false);
    return;
  }
  saved_preset_ = name;
  bool changed = false;
  for (const ParamSpec& spec : ParamTable())
    changed = changed || spec.get(base_) != spec.get(r->tuned);
  apply_->setEnabled(changed);
  status_->setText(
      changed
          ? QString("Done: held-out F1 %1 (base %2); saved as preset %3: Apply to use it")
                .arg(r->MeanTunedTest(), 0, 'f', 3)
                .arg(r->MeanBaseTest(), 0, 'f', 3)
                .arg(name)
          : QString("Done: no change held up (see why below); preset %1 is the base").arg(name));
  emit done(false);
}

QString TuneDialog::PresetNameFor(const LabelledSet& set) {
  QString source = QString::fromStdString(set.source);
  if (source.startsWith("sim:")) source = source.mid(4);
  QString stem = QFileInfo(source).completeBaseName();
  if (stem.isEmpty()) stem = QFileInfo(source).fileName();
  if (stem.isEmpty() || stem == "images") stem = QFileInfo(QFileInfo(source).path()).fileName();
  stem.replace(QRegularExpression("[^A-Za-z0-9_-]+"), "-");
  return "tuned-" + (stem.isEmpty() ? QString("set") : stem.left(40));
}

}  // namespace lintel
