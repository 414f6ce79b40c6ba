// Metrics panel layout and updates.
#include "app/gui/metrics_panel.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QListWidget>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QScatterSeries>
#include <QToolButton>
#include <QVBoxLayout>
#include <QValueAxis>
#include <cmath>

#include "core/params/param_table.h"
#include "widgets/colours.h"

namespace lintel {
namespace {

struct Metric {
  const char* key;
  const char* title;
  bool higher_is_better;
  bool integer;
};
const Metric kMetrics[] = {{"recall", "Recall", true, false},
                           {"precision", "Precision", true, false},
                           {"f1", "F1", true, false},
                           {"fp_per_item", "False positives / image", false, false},
                           {"hard_negatives", "Hard-negative hits", false, true},
                           {"best_f1", "Best F1 (threshold)", true, false}};

double Value(const SetMetrics& m, const QString& key) {
  if (key == "recall") return m.Recall();
  if (key == "precision") return m.Precision();
  if (key == "f1") return m.F1();
  if (key == "fp_per_item") return m.FalsePositivesPerItem();
  if (key == "hard_negatives") return m.hard_negative_hits;
  return m.best.f1;
}

}  // namespace

MetricsPanel::MetricsPanel(QWidget* parent) : QWidget(parent), engine_(new MetricsEngine(this)) {
  auto* layout = new QVBoxLayout(this);
  BuildHeader(layout);
  BuildNumbers(layout);
  BuildChart();
  layout->addWidget(chart_, 2);
  layout->addWidget(new QLabel("Missed doors and false positives (click to show):", this));
  findings_ = new QListWidget(this);
  findings_->setObjectName("findings");
  layout->addWidget(findings_, 1);
  auto jump = [this](QListWidgetItem* item) {
    if (auto s = set())
      emit jumpTo(QString::fromStdString(s->source), item->data(Qt::UserRole).toInt());
  };
  connect(findings_, &QListWidget::itemActivated, this, jump);  // Enter
  connect(findings_, &QListWidget::itemClicked, this, jump);

  ConnectEngine();
}

// The set attached (and Attach set, Tune...), and what the changes are compared with.
void MetricsPanel::BuildHeader(QVBoxLayout* layout) {
  auto* top = new QHBoxLayout;
  auto* attach = new QToolButton(this);
  attach->setText("Attach set");
  attach->setPopupMode(QToolButton::InstantPopup);
  auto* menu = new QMenu(attach);
  menu->addAction("Labelled images (YOLO)...", this, [this] { emit attachImagesRequested(); });
  menu->addAction("Synthetic scene (ground truth)...", this, [this] { emit attachSimRequested(); });
  menu->addAction("Video labels for this video (JSON lines)...", this,
                  [this] { emit attachVideoRequested(); });
  attach->setMenu(menu);
  top->addWidget(attach);
  set_label_ = new QLabel("No labelled set attached", this);
  set_label_->setWordWrap(true);
  top->addWidget(set_label_, 1);
  tune_ = new QPushButton("Tune...", this);
  tune_->setToolTip("Search the parameters on this set, with cross-validation");
  tune_->setEnabled(false);
  connect(tune_, &QPushButton::clicked, this, &MetricsPanel::tuneRequested);
  top->addWidget(tune_);
  layout->addLayout(top);
  auto* compare_row = new QHBoxLayout;
  compare_ = new QComboBox(this);
  compare_->setObjectName("metrics-compare");
  compare_->setToolTip(
      "What the changes (+/-) are measured against: the parameters before the current undo "
      "step, or a preset pinned as the baseline");
  compare_->addItem("before this step");
  connect(compare_, &QComboBox::activated, this,
          [this](int i) { emit baselineRequested(i == 0 ? QString() : compare_->itemText(i)); });
  compare_row->addWidget(new QLabel("Compare with", this));
  compare_row->addWidget(compare_, 1);
  layout->addLayout(compare_row);
}

// The progress, the status line and one row per metric.
void MetricsPanel::BuildNumbers(QVBoxLayout* layout) {
  progress_ = new QProgressBar(this);
  progress_->setTextVisible(true);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  layout->addWidget(progress_);
  status_ = new QLabel(this);
  status_->setWordWrap(true);  // a video set's summary is long: it must not widen the dock
  layout->addWidget(status_);

  auto* grid = new QGridLayout;
  int row = 0;
  for (const Metric& m : kMetrics) {
    auto* title = new QLabel(QString(m.title) + ":", this);
    titles_[m.key] = title;
    grid->addWidget(title, row, 0);
    auto* value = new QLabel("-", this);
    value->setTextFormat(Qt::RichText);
    value->setObjectName(QString("metric-") + m.key);
    grid->addWidget(value, row, 1);
    values_[m.key] = value;
    ++row;
  }
  layout->addLayout(grid);
}

// The precision-recall curve, now and before the last change, with the threshold's point and
// the best F1's.
void MetricsPanel::BuildChart() {
  auto* chart = new QChart;
  chart->setTitle("Precision-recall over the score threshold");
  chart->setMargins(QMargins(2, 2, 2, 2));
  previous_curve_ = new QLineSeries;
  previous_curve_->setName("previous");
  previous_curve_->setPen(QPen(InkColour(Ink::kPlotPrevious), 1.5, Qt::DashLine));
  curve_ = new QLineSeries;
  curve_->setName("now");
  curve_->setPen(QPen(InkColour(Ink::kPlotNow), 2));
  at_threshold_ = new QScatterSeries;
  at_threshold_->setName("score.min");
  at_threshold_->setMarkerSize(10);
  at_threshold_->setColor(InkColour(Ink::kPlotThreshold));
  best_ = new QScatterSeries;
  best_->setName("best F1");
  best_->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
  best_->setMarkerSize(9);
  best_->setColor(InkColour(Ink::kPlotBest));
  for (QAbstractSeries* s :
       std::initializer_list<QAbstractSeries*>{previous_curve_, curve_, best_, at_threshold_})
    chart->addSeries(s);
  auto* x = new QValueAxis;
  x->setRange(0, 1);
  x->setTitleText("recall");
  // Grid lines every 0.2, so that each tick's one decimal is its exact value (at 0.25 a
  // label "0.3" would stand on the wrong line).
  x->setTickCount(6);
  x->setLabelFormat("%.1f");
  auto* y = new QValueAxis;
  y->setRange(0, 1);
  y->setTitleText("precision");
  y->setTickCount(6);
  y->setLabelFormat("%.1f");
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  for (QAbstractSeries* s : chart->series()) {
    s->attachAxis(x);
    s->attachAxis(y);
  }
  chart->legend()->setAlignment(Qt::AlignBottom);
  chart_ = new QChartView(chart, this);
  chart_->setRenderHint(QPainter::Antialiasing);
  chart_->setMinimumHeight(200);
}

void MetricsPanel::ConnectEngine() {
  connect(engine_, &MetricsEngine::progress, this, [this](int done, int total, bool loading) {
    progress_->setRange(0, total);
    progress_->setValue(done);
    progress_->setFormat(loading ? "loading %v / %m" : "evaluating %v / %m");
  });
  connect(engine_, &MetricsEngine::loaded, this,
          [this](const QString& d, const QStringList& problems) {
            set_label_->setText(d);
            tune_->setEnabled(true);
            previous_.reset();
            current_.reset();
            seen_.clear();  // results of another set
            baseline_.clear();
            previous_curve_->clear();
            status_->setText(
                problems.isEmpty()
                    ? QString()
                    : QString("%1 skipped: %2").arg(problems.size()).arg(problems.front()));
          });
  connect(engine_, &MetricsEngine::loadFailed, this, [this](const QString& why) {
    status_->setText(ToneHtml(Tone::kError, "Cannot attach: " + why.toHtmlEscaped()));
    progress_->setRange(0, 1);
    progress_->setValue(0);
  });
  connect(engine_, &MetricsEngine::failed, this, [this](const QString& why) {
    status_->setText(ToneHtml(
        Tone::kError, "Evaluation failed: " + why.toHtmlEscaped() + "; the last result is kept"));
    progress_->setRange(0, 1);
    progress_->setValue(0);
  });
  connect(engine_, &MetricsEngine::finished, this, &MetricsPanel::OnFinished);
}

void MetricsPanel::AttachImages(const QString& images_dir, const QString& labels_dir,
                                FrameFit fit) {
  set_label_->setText("Loading " + images_dir + " ...");
  const std::string images = images_dir.toStdString(), labels = labels_dir.toStdString();
  engine_->Attach([images, labels, fit](const WorkControl& c, std::string* error) {
    return LoadImageSet(images, labels, fit, c, error);
  });
}

void MetricsPanel::AttachSim(const QString& spec, int max_frames) {
  set_label_->setText("Rendering " + spec + " ...");
  const std::string s = spec.toStdString();
  engine_->Attach([s, max_frames](const WorkControl& c, std::string* error) {
    return LoadSimSet(s, {}, max_frames, 1, c, error);
  });
}

void MetricsPanel::AttachVideo(const QString& source, const QString& labels_file, FrameFit fit,
                               int first, int last) {
  set_label_->setText("Decoding " + source + " ...");
  const std::string s = source.toStdString(), labels = labels_file.toStdString();
  engine_->Attach([s, labels, fit, first, last](const WorkControl& c, std::string* error) {
    return LoadVideoSet(s, labels, fit, first, last, c, error);
  });
}

void MetricsPanel::SetParams(const DetectorParams& params) {
  params_ = params;
  engine_->SetParams(params);
}

QString MetricsPanel::MetricText(const QString& name) const {
  auto it = values_.find(name);
  return it == values_.end() ? QString() : it->second->text();
}

void MetricsPanel::SetBaselineChoices(const QStringList& presets) {
  const QString current = compare_->currentText();
  while (compare_->count() > 1) compare_->removeItem(1);
  compare_->addItems(presets);
  const int i = compare_->findText(current);
  compare_->setCurrentIndex(i >= 0 ? i : 0);
}

void MetricsPanel::PinBaseline(const DetectorParams& params, const QString& name) {
  pinned_ = false;  // so that SetBaseline below takes it
  SetBaseline(params);
  pinned_ = true;
  compare_->setCurrentIndex(std::max(0, compare_->findText(name)));
  if (!previous_ && params_ && set() && ParamValues(params) != ParamValues(*params_)) {
    // Never evaluated: the engine runs the baseline first, then the current parameters again.
    evaluating_baseline_ = true;
    engine_->SetParams(params);
  }
}

void MetricsPanel::Unpin() {
  pinned_ = false;
  compare_->setCurrentIndex(0);
}

void MetricsPanel::SetBaseline(const DetectorParams& params) {
  if (pinned_) return;  // the user's baseline stays until unpinned
  baseline_ = ParamValues(params);
  const auto it = seen_.find(baseline_);
  previous_ = it == seen_.end() ? nullptr : it->second;
  if (current_) {
    ShowMetrics();
    ShowCurve();
  }
}

void MetricsPanel::OnFinished(std::shared_ptr<const MetricsResult> r) {
  const std::vector<double> key = ParamValues(r->params);
  if (seen_.size() > 16)
    seen_.clear();  // a bound, not a cache policy: the baseline is re-set often
  seen_[key] = r;
  if (evaluating_baseline_ && key == baseline_) {  // the pinned baseline, known now
    evaluating_baseline_ = false;
    if (params_) engine_->SetParams(*params_);
    if (current_) {
      previous_ = r;
      ShowMetrics();
      ShowCurve();
    }
    return;
  }
  if (baseline_.empty()) baseline_ = key;  // the first result is the first baseline
  const auto base = seen_.find(baseline_);
  previous_ = base != seen_.end() && base->second != r ? base->second : nullptr;
  current_ = std::move(r);
  ShowMetrics();
  ShowCurve();
  ShowFindings();
}

void MetricsPanel::ShowMetrics() {
  const SetMetrics& m = current_->metrics;
  const bool sim = set() && set()->kind != LabelledSet::Kind::kImages;  // frames, not images
  titles_["fp_per_item"]->setText(sim ? "False positives / frame:" : "False positives / image:");
  const bool video = set() && set()->kind == LabelledSet::Kind::kVideo;
  titles_["hard_negatives"]->setText(video ? "Distractor hits:"
                                     : sim ? "Trap hits:"
                                           : "Hard-negative hits:");
  for (const Metric& metric : kMetrics) {
    const double v = Value(m, metric.key);
    QString text =
        metric.integer ? QString::number(static_cast<int>(v)) : QString::number(v, 'f', 3);
    if (QString(metric.key) == "best_f1")
      text += QString(" (score >= %1)").arg(m.best.threshold, 0, 'f', 2);
    if (previous_) {
      const double d = v - Value(previous_->metrics, metric.key);
      if (std::abs(d) > 1e-9) {
        const bool good = (d > 0) == metric.higher_is_better;
        text += " " +
                ToneHtml(good ? Tone::kOk : Tone::kError,
                         QString("(%1%2)").arg(d > 0 ? "+" : "",
                                               metric.integer ? QString::number(static_cast<int>(d))
                                                              : QString::number(d, 'f', 3)));
      } else {
        text += " " + ToneHtml(Tone::kMuted, "(no change)");
      }
    }
    values_[metric.key]->setText(text);
  }
  // Video sets: false positives per frame by what they overlap, as `eval` prints them.
  QString kinds;
  for (const auto& [kind, n] : m.false_positives_by_kind)
    kinds += QString("%1%2 %3").arg(kinds.isEmpty() ? "; false positives/frame: " : ", ",
                                    QString::fromStdString(kind),
                                    QString::number(m.items ? double(n) / m.items : 0.0, 'f', 3));
  status_->setText(QString("%1 %2, %3 %4, %5 detections%6%7")
                       .arg(m.items)
                       .arg(sim ? "frames" : "images")
                       .arg(m.doors)
                       .arg(video ? "near, fully visible doors"
                            : sim ? "doorways to find"
                                  : "doors")
                       .arg(m.detections)
                       .arg(video ? " (hard negatives: labelled distractors)"
                            : sim ? " (hard negatives: traps)"
                                  : " (hard negatives: cabinet and fridge doors)")
                       .arg(kinds));
  progress_->setFormat("done");
}

void MetricsPanel::ShowCurve() {
  auto fill = [](QLineSeries* series, const SetMetrics& m) {
    QList<QPointF> points;
    if (!m.curve.empty()) points << QPointF(0, m.curve.front().precision);
    for (const PrPoint& p : m.curve) points << QPointF(p.recall, p.precision);
    series->replace(points);
  };
  fill(curve_, current_->metrics);
  if (previous_)
    fill(previous_curve_, previous_->metrics);
  else
    previous_curve_->clear();  // nothing to compare with (another set's curve is not one)
  const SetMetrics& m = current_->metrics;
  at_threshold_->replace(QList<QPointF>{QPointF(m.Recall(), m.Precision())});
  best_->replace(QList<QPointF>{QPointF(m.best.recall, m.best.precision)});
}

void MetricsPanel::ShowFindings() {
  findings_->clear();
  auto s = set();
  if (!s) return;
  const SetMetrics& m = current_->metrics;
  for (size_t k = 0; k < m.outcomes.size(); ++k) {
    const LabelledItem& item = s->items[static_cast<size_t>(m.item_index[k])];
    const ItemOutcome& o = m.outcomes[k];
    for (int missed : o.missed) {
      QString what = "door";
      if (item.truth)
        what = QString::fromStdString(item.truth->objects[static_cast<size_t>(missed)].label);
      auto* row = new QListWidgetItem(
          QString("missed   %1: %2").arg(QString::fromStdString(item.name), what));
      row->setData(Qt::UserRole, item.source_index);
      row->setForeground(ToneColour(Tone::kError));
      findings_->addItem(row);
    }
    for (const DetectionOutcome& d : o.detections) {
      if (!d.counted || d.true_positive) continue;
      auto* row = new QListWidgetItem(QString("false    %1: score %2%3")
                                          .arg(QString::fromStdString(item.name))
                                          .arg(d.score, 0, 'f', 2)
                                          .arg(d.hard_negative ? " (hard negative)" : ""));
      row->setData(Qt::UserRole, item.source_index);
      row->setForeground(ToneColour(Tone::kWarning));
      findings_->addItem(row);
    }
  }
}

QString MetricsPanel::status_text() const { return status_->text(); }

}  // namespace lintel
