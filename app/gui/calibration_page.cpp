#include "app/gui/calibration_page.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QLineSeries>
#include <QPainter>
#include <QPixmap>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScatterSeries>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <cmath>

#include "app/devices/device_hub.h"
#include "app/gui/rig_pairs.h"
#include "app/gui/ui_post.h"
#include "core/laser/laser_frame.h"
#include "core/rig/target_capture.h"
#include "core/simlab/sim_capture.h"
#include "widgets/colours.h"

namespace lintel {

CalibrationPage::CalibrationPage(QWidget* parent) : QWidget(parent) {
  auto* v = new QVBoxLayout(this);
  BuildTargetRows(v);
  BuildSampleTable(v);
  BuildFitRow(v);
  BuildReport(v);
  history_.push_back(std::nullopt);
  Plot();
}

// The target's distance, pairs and columns, Capture, and the samples file's buttons.
void CalibrationPage::BuildTargetRows(QVBoxLayout* v) {
  auto* row = new QHBoxLayout();
  distance_ = new QDoubleSpinBox(this);
  distance_->setObjectName("calibration-distance");
  distance_->setRange(0, 200);
  distance_->setDecimals(3);
  distance_->setSingleStep(0.1);
  distance_->setValue(1.0);
  distance_->setSuffix(" m");
  distance_->setToolTip("Tape-measured distance from the laser to the flat target");
  auto* capture = new QPushButton("Capture sample", this);
  capture_button_ = capture;
  pairs_ = new QSpinBox(this);
  pairs_->setObjectName("calibration-pairs");
  pairs_->setRange(1, 20);
  pairs_->setValue(5);
  pairs_->setSuffix(" pairs");
  pairs_->setToolTip("Laser pairs per sample; the sample's row is their median");
  first_column_ = new QSpinBox(this);
  last_column_ = new QSpinBox(this);
  for (QSpinBox* b : {first_column_, last_column_}) {
    b->setRange(-1, 639);
    b->setValue(-1);
    b->setSpecialValueText("auto");
    b->setToolTip("The target's image columns (px); auto: the widest flat run of the laser stripe");
  }
  first_column_->setObjectName("calibration-first-column");
  last_column_->setObjectName("calibration-last-column");
  sonar_ = new QLabel(this);
  sonar_->setToolTip("The front sonar's range: a check on the typed distance (warned beyond 10%)");
  auto* open = new QPushButton("Open samples...", this);
  auto* save_samples = new QPushButton("Save samples...", this);
  // Two rows, so the page fits the right column of a 1024 px wide window.
  row->addWidget(new QLabel("Target at", this));
  row->addWidget(distance_);
  row->addWidget(pairs_);
  row->addWidget(capture);
  row->addWidget(sonar_, 1);
  v->addLayout(row);
  auto* row2 = new QHBoxLayout();
  row2->addWidget(new QLabel("Target columns", this));
  row2->addWidget(first_column_);
  row2->addWidget(new QLabel("to", this));
  row2->addWidget(last_column_);
  mark_ = new QPushButton("Mark on Original", this);
  mark_->setObjectName("calibration-mark");
  mark_->setCheckable(true);
  mark_->setToolTip("Then drag across the target on the Original pane: its columns are measured");
  row2->addWidget(mark_);
  row2->addStretch(1);
  v->addLayout(row2);
  auto* row3 = new QHBoxLayout();  // a row of its own: the page stays narrow
  row3->addStretch(1);
  row3->addWidget(open);
  row3->addWidget(save_samples);
  v->addLayout(row3);
  connect(capture, &QPushButton::clicked, this, [this] { Capture(distance_->value()); });
  connect(open, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Open samples", {}, "Samples (*.json)");
    QString error;
    if (!path.isEmpty() && !LoadSamples(path, &error)) status_->setText(error);
  });
  connect(save_samples, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, "Save samples", "samples.json", "Samples (*.json)");
    QString error;
    if (!path.isEmpty() && !SaveSamples(path, &error)) status_->setText(error);
  });
}

// One row per sample, and the last laser pair under the table.
void CalibrationPage::BuildSampleTable(QVBoxLayout* v) {
  preview_ = new QLabel(this);
  preview_->setMinimumSize(160, 90);
  preview_->setMaximumHeight(150);
  preview_->setAlignment(Qt::AlignCenter);
  preview_->setText("The last laser pair and the stripe it measured show here");
  table_ = new QTableWidget(this);
  table_->setColumnCount(5);
  // Short headers that fit a narrow column, each explained in its tooltip.
  const std::pair<const char*, const char*> headers[] = {
      {"m", "Tape-measured distance to the target (m)"},
      {"row px", "The stripe's row on the target: the median over its columns and pairs (px)"},
      {"res px", "Residual: measured row minus the fitted model's (px)"},
      {"res mm", "The residual as a range error at that distance (mm)"},
      {"LOO mm",
       "Leave-one-out: the range error at that distance when the fit is made without this sample "
       "(mm)"}};
  for (int i = 0; i < 5; ++i) {
    auto* item = new QTableWidgetItem(headers[i].first);
    item->setToolTip(headers[i].second);
    table_->setHorizontalHeaderItem(i, item);
  }
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  // The table full width (its five columns need it), the last pair under it.
  v->addWidget(table_, 1);
  v->addWidget(preview_);
}

// Delete, Fit, Cancel, the fit's progress, Save into config, and the status line.
void CalibrationPage::BuildFitRow(QVBoxLayout* v) {
  auto* buttons = new QHBoxLayout();
  auto* remove = new QPushButton("Delete sample", this);
  fit_ = new QPushButton("Fit", this);
  cancel_button_ = new QPushButton("Cancel", this);
  cancel_button_->setEnabled(false);
  save_ = new QPushButton("Save into config", this);
  save_->setEnabled(false);
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 0);
  progress_->hide();
  buttons->addWidget(remove);
  buttons->addWidget(fit_);
  buttons->addWidget(cancel_button_);
  buttons->addWidget(progress_, 1);
  buttons->addWidget(save_);
  v->addLayout(buttons);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  v->addWidget(status_);
  connect(remove, &QPushButton::clicked, this, [this] { DeleteSample(table_->currentRow()); });
  connect(fit_, &QPushButton::clicked, this, &CalibrationPage::Fit);
  connect(cancel_button_, &QPushButton::clicked, this, [this] { fit_worker_.Cancel(); });
  connect(save_, &QPushButton::clicked, this, [this] {
    if (!report_ || !report_->accepted) return;
    emit saveRequested(report_->calibration);
    status_->setText(QString("Calibration saved into the config (fy %1 px); File > Save config "
                             "writes it to disk")
                         .arg(report_->calibration.model.fy, 0, 'f', 1));
  });
}

// The residual and uncertainty charts and the fit's report.
void CalibrationPage::BuildReport(QVBoxLayout* v) {
  auto* charts = new QHBoxLayout();
  auto* rc = new QChartView(this);
  auto* sc = new QChartView(this);
  rc->setMinimumHeight(170);  // the page scrolls in its dock: the charts keep their axes
  sc->setMinimumHeight(170);
  residual_chart_ = rc;
  sigma_chart_ = sc;
  charts->addWidget(rc);
  charts->addWidget(sc);
  v->addLayout(charts, 1);
  text_ = new QPlainTextEdit(this);
  text_->setReadOnly(true);
  text_->setFont(QFont("monospace"));
  text_->setMaximumHeight(260);
  text_->setMinimumHeight(50);
  // The report's columns are narrower than the dock; a long gate line wraps rather than
  // hiding its end past the right edge.
  text_->setLineWrapMode(QPlainTextEdit::WidgetWidth);
  v->addWidget(text_);
}

CalibrationPage::~CalibrationPage() = default;

QString CalibrationPage::message() const { return status_->text(); }

void CalibrationPage::SetRig(DeviceHub* hub, RigPairs* pairs, CameraFactory camera) {
  hub_ = hub;
  camera_ = std::move(camera);
  rig_pairs_ = pairs;
  connect(rig_pairs_, &RigPairs::pairTaken, this, [this](std::shared_ptr<const loop::LaserPair> p) {
    if (capturing_) OnPair(*p);
  });
  connect(rig_pairs_, &RigPairs::finished, this, [this] {
    if (capturing_) FinishCapture();
  });
  connect(rig_pairs_, &RigPairs::failed, this, [this](const QString& why) {
    if (!capturing_) return;
    capturing_ = false;
    status_->setText("No sample: " + why);
    capture_button_->setEnabled(true);
    emit captureDone(false);
  });
  connect(hub_, &DeviceHub::ticked, this, [this] {
    const auto sonar = loop::FrontSonarM(hub_->controller().state());
    sonar_->setText(hub_->controller().link_ok() && sonar
                        ? QString("front sonar %1 m").arg(*sonar, 0, 'f', 2)
                        : QString());
  });
}

bool CalibrationPage::rig_connected() const {
  return hub_ && camera_ && hub_->controller().link_ok();
}

bool CalibrationPage::capturing() const { return capturing_; }

bool CalibrationPage::AddSample(const calibration::StoredSample& stored, const QString& how) {
  if (auto problem = calibration::SampleProblem(stored.sample, samples_)) {
    status_->setText("Sample refused: " + QString::fromStdString(*problem));
    return false;
  }
  samples_.push_back(stored.sample);
  stored_.push_back(stored);
  frames_.push_back(capture_frames_);
  history_.push_back(std::nullopt);
  // The last verdict was about the samples before this one: it goes (deleting this sample
  // brings it back), so an old FAIL never stands beside new samples.
  report_.reset();
  ShowReport();
  // A new sample makes any earlier verdict stale: the fit must be run again.
  status_->setText(
      QString("Captured %1 m: row %2 over %3 columns%4. Fit again when the samples are in.")
          .arg(stored.sample.distance_m)
          .arg(stored.sample.row, 0, 'f', 2)
          .arg(stored.sample.columns)
          .arg(how));
  RefreshTable();
  return true;
}

bool CalibrationPage::Capture(double distance_m) {
  if (capturing() || fitting_) return false;
  if (!(distance_m >= 0.3 && distance_m <= 10)) {
    status_->setText(
        QString(
            "Sample refused: distance %1 m is outside 0.3 to 10 m (tape-measured, laser to target)")
            .arg(distance_m));
    return false;
  }
  capture_frames_.clear();
  if (rig_connected()) {
    QString error;
    if (rig_pairs_->active()) {
      status_->setText("No sample: laser pairs mode is on (Devices > Laser pairs): end it first");
      return false;
    }
    // The laser model holds for the unit facing ahead and level: a pose left from driving it
    // by hand would spoil the fit without a word.
    const std::string pose = loop::PoseProblem(hub_->controller().state());
    if (!pose.empty()) {
      status_->setText("No sample: " + QString::fromStdString(pose) +
                       " (Devices > Controller: Centre on pan and tilt)");
      return false;
    }
    // From here on captureDone always follows, so whoever placed the synthetic target (or
    // released the camera) for this capture puts things back.
    std::unique_ptr<FrameSource> camera = camera_(distance_m, &error);
    if (!camera) {
      status_->setText("No sample: " + error);
      emit captureDone(false);
      return false;
    }
    loop::PairTakerOptions o = loop::PairTakerOptions::FromLoop(loop_);
    if (!rig_pairs_->Start(std::move(camera), pairs_->value(), o, &error)) {
      status_->setText("No sample: " + error);
      emit captureDone(false);
      return false;
    }
    capturing_ = true;
    capture_distance_m_ = distance_m;
    capture_rows_.clear();
    capture_button_->setEnabled(false);
    status_->setText(QString("Capturing %1 laser pairs of the target at %2 m...")
                         .arg(pairs_->value())
                         .arg(distance_m));
    return true;
  }
  std::string error;
  calibration::StoredSample s;
  s.sample.distance_m = distance_m;
  s.sample.row = std::nan("");
  if (auto c = CaptureSimSample(distance_m, seed_++, stripe_, &error)) s.sample = *c;
  s.source = "synthetic target (no controller connected)";
  const bool ok = AddSample(s, " (synthetic target: no controller connected)");
  emit captureDone(ok);
  return ok;
}

void CalibrationPage::SetTargetColumns(std::optional<ColumnSpan> span) {
  first_column_->setValue(span ? span->first : -1);
  last_column_->setValue(span ? span->last : -1);
}

bool CalibrationPage::marking() const { return mark_->isChecked(); }

void CalibrationPage::SetMarking(bool on) { mark_->setChecked(on); }

std::optional<ColumnSpan> CalibrationPage::target_columns() const {
  const int a = first_column_->value(), b = last_column_->value();
  if (a < 0 || b < 0) return std::nullopt;
  return ColumnSpan{std::min(a, b), std::max(a, b)};
}

void CalibrationPage::OnPair(const loop::LaserPair& pair) {
  const TargetRow row =
      MeasureTargetRow(ExtractStripe(pair.on.image, pair.off.image, stripe_), target_columns());
  capture_rows_.push_back(row);
  capture_frames_.push_back({pair.off.image, pair.on.image});
  ShowPair(pair, row);
}

void CalibrationPage::ShowPair(const loop::LaserPair& pair, const TargetRow& row) {
  const cv::Mat& m = pair.on.image;
  QImage image(m.data, m.cols, m.rows, int(m.step), QImage::Format_BGR888);
  QImage shown = image.copy();
  QPainter p(&shown);
  if (row.error.empty()) {
    // The columns measured, and the row found there.
    p.setPen(QPen(InkColour(Ink::kTarget), 2));
    p.drawLine(QPointF(row.span.first, row.row), QPointF(row.span.last, row.row));
    p.drawLine(QPointF(row.span.first, row.row - 12), QPointF(row.span.first, row.row + 12));
    p.drawLine(QPointF(row.span.last, row.row - 12), QPointF(row.span.last, row.row + 12));
  }
  p.setPen(Qt::white);
  p.setFont(QFont("sans", 14));
  p.drawText(QRectF(8, 8, m.cols - 16, 30),
             row.error.empty()
                 ? QString("pair %1: row %2 px, columns %3-%4")
                       .arg(pair.serial)
                       .arg(row.row, 0, 'f', 2)
                       .arg(row.span.first)
                       .arg(row.span.last)
                 : QString("pair %1: %2").arg(pair.serial).arg(QString::fromStdString(row.error)));
  p.end();
  // Scaled to fit the label whole: a label crops a larger pixmap, and the stripe of a near
  // target (row 445 of 480 at 0.8 m) is at the bottom edge, the first part cropped.
  preview_->setPixmap(QPixmap::fromImage(shown).scaled(
      QSize(320, preview_->maximumHeight()), Qt::KeepAspectRatio, Qt::SmoothTransformation));
}

void CalibrationPage::FinishCapture() {
  capturing_ = false;
  capture_button_->setEnabled(true);
  const CombinedRow c = CombinePairRows(capture_rows_);
  if (!c.error.empty()) {
    status_->setText("No sample: " + QString::fromStdString(c.error));
    emit captureDone(false);
    return;
  }
  calibration::StoredSample s;
  s.sample = {capture_distance_m_, c.row, c.columns};
  for (const TargetRow& r : capture_rows_)
    if (r.error.empty()) {
      s.span_first = r.span.first;
      s.span_last = r.span.last;
      break;
    }
  s.sonar_m = loop::FrontSonarM(hub_->controller().state());
  s.source = "rig";
  for (const TargetRow& r : capture_rows_) s.pairs.push_back({r.row, "", ""});
  const std::string sonar = loop::SonarDisagreement(capture_distance_m_, s.sonar_m);
  const QString how =
      QString(" (median of %1 laser pairs%2)")
          .arg(c.valid)
          .arg(s.sonar_m ? QString(", front sonar %1 m").arg(*s.sonar_m, 0, 'f', 2) : QString());
  const bool ok = AddSample(s, how);
  if (ok && !sonar.empty())
    status_->setText(status_->text() + "\nWarning: " + QString::fromStdString(sonar));
  emit captureDone(ok);
}

bool CalibrationPage::SaveSamples(const QString& path, QString* error) {
  calibration::SamplesFile file;
  std::string e;
  for (size_t i = 0; i < stored_.size(); ++i) {
    calibration::StoredSample s = stored_[i];
    s.sample = samples_[i];
    if (!frames_[i].empty()) {
      const std::vector<calibration::StoredPair> rows = s.pairs;
      if (!calibration::SavePairFrames(path.toStdString(), int(i) + 1, frames_[i], &s, &e)) {
        *error = QString::fromStdString(e);
        return false;
      }
      for (size_t k = 0; k < rows.size() && k < s.pairs.size(); ++k) s.pairs[k].row = rows[k].row;
    }
    file.samples.push_back(s);
  }
  if (!calibration::SaveSamplesFile(path.toStdString(), file, &e)) {
    *error = QString::fromStdString(e);
    return false;
  }
  status_->setText(QString("Saved %1 samples to %2").arg(samples_.size()).arg(path));
  return true;
}

bool CalibrationPage::LoadSamples(const QString& path, QString* error) {
  std::string e;
  const auto file = calibration::LoadSamplesFile(path.toStdString(), false, &e);
  if (!file) {
    *error = "Samples not opened: " + QString::fromStdString(e);
    return false;
  }
  samples_ = file->Plain();
  stored_ = file->samples;
  frames_.assign(samples_.size(), {});
  for (size_t i = 0; i < stored_.size(); ++i)
    for (const calibration::StoredPair& p : stored_[i].pairs)
      frames_[i].push_back({calibration::LoadStoredFrame(path.toStdString(), p.off),
                            calibration::LoadStoredFrame(path.toStdString(), p.on)});
  for (auto& f : frames_)
    if (!f.empty() && (f.front().off.empty() || f.front().on.empty()))
      f.clear();  // frames missing: rows only
  history_.assign(samples_.size() + 1, std::nullopt);
  report_.reset();
  status_->setText(
      QString("Opened %1 samples from %2; Fit to calibrate").arg(samples_.size()).arg(path));
  ShowReport();
  return true;
}

void CalibrationPage::DeleteSample(int row) {
  if (row < 0 || row >= int(samples_.size()) || fitting_ || capturing()) return;
  const bool last = row == int(samples_.size()) - 1;
  samples_.erase(samples_.begin() + row);
  stored_.erase(stored_.begin() + row);
  frames_.erase(frames_.begin() + row);
  history_.erase(history_.begin() + row + 1);
  // The fit for the remaining samples is the one made before the deleted one was added, if
  // it was the last; otherwise there is none until the next Fit.
  report_ = last ? history_.back() : std::nullopt;
  for (size_t i = size_t(row) + 1; !last && i < history_.size(); ++i) history_[i].reset();
  status_->setText(last && report_ ? "Deleted the last sample; the previous fit is back"
                                   : "Deleted; fit again");
  ShowReport();
}

void CalibrationPage::Fit() {
  if (fitting_) return;
  fitting_ = true;
  fit_->setEnabled(false);
  cancel_button_->setEnabled(true);
  progress_->show();
  const std::vector<LaserCalibration::Sample> samples = samples_;
  fit_worker_.Post(
      0, {[this, samples](const JobControl& control) {
            calibration::Options o;
            o.initial = SimTrueModel();
            o.initial.theta = 0;
            o.progress = [&control](int) { return !control.cancelled(); };
            auto r = std::make_shared<calibration::Report>(calibration::Calibrate(samples, o));
            PostToUi(this, [this, r] { OnFitted(*r); });
          },
          {},
          [this](const std::string& message) {
            const QString why = QString::fromStdString(message);
            PostToUi(this, [this, why] {
              EndFit();
              status_->setText("Fit failed: " + why + "; the previous fit is kept");
            });
          }});
}

void CalibrationPage::EndFit() {
  fitting_ = false;
  fit_->setEnabled(true);
  cancel_button_->setEnabled(false);
  progress_->hide();
}

void CalibrationPage::OnFitted(const calibration::Report& r) {
  EndFit();
  if (r.cancelled) {
    status_->setText("Fit cancelled; the previous fit is kept");
  } else {
    report_ = r;
    history_.back() = report_;
    status_->setText(r.accepted
                         ? "Accepted. " + QString::fromStdString(r.hint)
                         : "Not accepted: see the failed gates. " + QString::fromStdString(r.hint));
  }
  ShowReport();
  // The page scrolls in its dock: bring the charts and the report into view, the result the
  // user pressed Fit for.
  for (QWidget* w = parentWidget(); w; w = w->parentWidget())
    if (auto* area = qobject_cast<QScrollArea*>(w)) {
      area->verticalScrollBar()->setValue(area->verticalScrollBar()->maximum());
      break;
    }
  emit fitted();
}

void CalibrationPage::ShowReport() {
  RefreshTable();
  text_->setPlainText(report_ ? QString::fromStdString(report_->Text()) : QString());
  save_->setEnabled(report_ && report_->accepted);
  Plot();
}

void CalibrationPage::RefreshTable() {
  table_->setRowCount(int(samples_.size()));
  for (size_t i = 0; i < samples_.size(); ++i) {
    auto put = [&](int c, const QString& t) {
      table_->setItem(int(i), c, new QTableWidgetItem(t));
    };
    put(0, QString::number(samples_[i].distance_m, 'f', 3));
    put(1, QString::number(samples_[i].row, 'f', 2));
    const bool have = report_ && report_->solved && report_->residual_px.size() == samples_.size();
    put(2, have ? QString::number(report_->residual_px[i], 'f', 3) : "");
    put(3, have ? QString::number(report_->residual_mm[i], 'f', 1) : "");
    put(4, have ? QString::number(report_->loo_error_mm[i], 'f', 1) : "");
  }
}

void CalibrationPage::Plot() {
  auto* rc = static_cast<QChartView*>(residual_chart_);
  auto* sc = static_cast<QChartView*>(sigma_chart_);
  auto* residuals = new QChart();
  residuals->setTitle("Residual (mm)");
  residuals->legend()->hide();
  auto* points = new QScatterSeries();
  points->setMarkerSize(8);
  auto* band = new QChart();
  band->setTitle("Range 1 sigma (mm)");
  band->legend()->hide();
  auto* upper = new QLineSeries();
  auto* lower = new QLineSeries();
  if (report_ && report_->solved && report_->residual_mm.size() == samples_.size()) {
    for (size_t i = 0; i < samples_.size(); ++i)
      points->append(samples_[i].distance_m, report_->residual_mm[i]);
    for (double z = 0.5; z <= 5.0; z += 0.05) {
      const double s =
          calibration::MeasurementSigma(report_->calibration, z, report_->calibration.rms_px) *
          1000;
      upper->append(z, s);
      lower->append(z, -s);
    }
  }
  residuals->addSeries(points);
  auto* area = new QAreaSeries(upper, lower);
  area->setColor(InkColour(Ink::kFitBand, 110));
  area->setBorderColor(InkColour(Ink::kFitBand));
  band->addSeries(area);
  for (QChart* c : {residuals, band}) {
    // Short axis titles with units (the chart's title says what is plotted): a narrow chart
    // clips long ones.
    auto* x = new QValueAxis();
    x->setRange(0, 5);
    x->setTickCount(6);
    x->setLabelFormat("%.0f");
    x->setTitleText("m");
    auto* y = new QValueAxis();
    y->setTitleText("mm");
    c->addAxis(x, Qt::AlignBottom);
    c->addAxis(y, Qt::AlignLeft);
    for (QAbstractSeries* s : c->series()) {
      s->attachAxis(x);
      s->attachAxis(y);
    }
    double lim = 1;
    if (report_ && report_->solved)
      for (double r : c == residuals ? report_->residual_mm : std::vector<double>{})
        lim = std::max(lim, 1.3 * std::abs(r));
    if (c == band && report_ && report_->solved)
      lim = std::max(lim, 1.1 *
                              calibration::MeasurementSigma(report_->calibration, 5.0,
                                                            report_->calibration.rms_px) *
                              1000);
    y->setRange(-lim, lim);
    // Ticks at the data's precision: 0.25 mm reads 0.25, not 0.3.
    y->setTickCount(5);
    y->setLabelFormat(lim < 2 ? "%.2f" : lim < 20 ? "%.1f" : "%.0f");
  }
  rc->setChart(residuals);
  sc->setChart(band);
}

}  // namespace lintel
