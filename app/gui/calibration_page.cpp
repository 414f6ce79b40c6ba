#include "app/gui/calibration_page.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QScatterSeries>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>
#include <cmath>

#include "core/laser/laser_frame.h"

namespace lintel {

CalibrationPage::CalibrationPage(QWidget* parent) : QWidget(parent) {
  auto* v = new QVBoxLayout(this);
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
  row->addWidget(new QLabel("Target at", this));
  row->addWidget(distance_);
  row->addWidget(capture);
  v->addLayout(row);
  table_ = new QTableWidget(this);
  table_->setColumnCount(5);
  table_->setHorizontalHeaderLabels(
      {"distance m", "row px", "residual px", "residual mm", "leave-one-out mm"});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  v->addWidget(table_, 1);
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
  auto* charts = new QHBoxLayout();
  auto* rc = new QChartView(this);
  auto* sc = new QChartView(this);
  rc->setMinimumHeight(180);
  sc->setMinimumHeight(180);
  residual_chart_ = rc;
  sigma_chart_ = sc;
  charts->addWidget(rc);
  charts->addWidget(sc);
  v->addLayout(charts, 1);
  text_ = new QPlainTextEdit(this);
  text_->setReadOnly(true);
  text_->setFont(QFont("monospace"));
  text_->setMaximumHeight(170);
  v->addWidget(text_);
  connect(capture, &QPushButton::clicked, this, [this] { Capture(distance_->value()); });
  connect(remove, &QPushButton::clicked, this, [this] { DeleteSample(table_->currentRow()); });
  connect(fit_, &QPushButton::clicked, this, &CalibrationPage::Fit);
  connect(cancel_button_, &QPushButton::clicked, this, [this] { cancel_ = true; });
  connect(save_, &QPushButton::clicked, this, [this] {
    if (report_ && report_->accepted) emit saveRequested(report_->calibration);
  });
  history_.push_back(std::nullopt);
  Plot();
}

CalibrationPage::~CalibrationPage() {
  cancel_ = true;
  if (fit_thread_.joinable()) fit_thread_.join();
}

QString CalibrationPage::message() const { return status_->text(); }

bool CalibrationPage::Capture(double distance_m) {
  std::string error;
  LaserCalibration::Sample s;
  s.distance_m = distance_m;
  s.row = std::nan("");
  if (distance_m >= 0.3 && distance_m <= 10) {
    if (auto c = CaptureSimSample(distance_m, seed_++, stripe_, &error)) s = *c;
  }
  if (auto problem = calibration::SampleProblem(s, samples_)) {
    status_->setText("Sample refused: " + QString::fromStdString(*problem));
    return false;
  }
  samples_.push_back(s);
  history_.push_back(std::nullopt);
  status_->setText(QString("Captured %1 m: row %2 over %3 columns")
                       .arg(s.distance_m)
                       .arg(s.row, 0, 'f', 2)
                       .arg(s.columns));
  RefreshTable();
  return true;
}

void CalibrationPage::DeleteSample(int row) {
  if (row < 0 || row >= int(samples_.size()) || fitting_) return;
  const bool last = row == int(samples_.size()) - 1;
  samples_.erase(samples_.begin() + row);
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
  if (fit_thread_.joinable()) fit_thread_.join();
  fitting_ = true;
  cancel_ = false;
  fit_->setEnabled(false);
  cancel_button_->setEnabled(true);
  progress_->show();
  const std::vector<LaserCalibration::Sample> samples = samples_;
  fit_thread_ = std::thread([this, samples] {
    calibration::Options o;
    o.initial = SimTrueModel();
    o.initial.theta = 0;
    o.progress = [this](int) { return !cancel_.load(); };
    auto r = std::make_shared<calibration::Report>(calibration::Calibrate(samples, o));
    QMetaObject::invokeMethod(
        this,
        [this, r] {
          fitting_ = false;
          fit_->setEnabled(true);
          cancel_button_->setEnabled(false);
          progress_->hide();
          if (r->cancelled) {
            status_->setText("Fit cancelled; the previous fit is kept");
          } else {
            report_ = *r;
            history_.back() = report_;
            status_->setText(r->accepted ? "Accepted. " + QString::fromStdString(r->hint)
                                         : "Not accepted: see the failed gates. " +
                                               QString::fromStdString(r->hint));
          }
          ShowReport();
          emit fitted();
        },
        Qt::QueuedConnection);
  });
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
  residuals->setTitle("Residual against distance");
  residuals->legend()->hide();
  auto* points = new QScatterSeries();
  points->setMarkerSize(8);
  auto* band = new QChart();
  band->setTitle("Range uncertainty (1 sigma)");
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
  area->setColor(QColor(60, 130, 220, 110));
  area->setBorderColor(QColor(60, 130, 220));
  band->addSeries(area);
  for (QChart* c : {residuals, band}) {
    auto* x = new QValueAxis();
    x->setRange(0, 5);
    x->setTitleText("distance (m)");
    auto* y = new QValueAxis();
    y->setTitleText(c == residuals ? "residual (mm)" : "+- sigma (mm)");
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
  }
  rc->setChart(residuals);
  sc->setChart(band);
}

}  // namespace lintel
