// The metrics panel and the tune dialog as a user drives them, offscreen: the panel's
// numbers are `eval`'s, a parameter change cancels and restarts the computation, a click on
// a finding shows its frame, and a tuning run can be cancelled or loaded as a preset.
#include "app/gui/metrics_panel.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineSeries>
#include <QListWidget>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "app/gui/main_window.h"
#include "app/gui/tune_dialog.h"
#include "core/params/param_table.h"
#include "core/util/guarded.h"
#include "tests/support/qt/qt_sandbox.h"
#include "tests/support/test_scenes.h"
#include "widgets/param_panel.h"

using namespace lintel;

namespace {

using lintel::test::WaitFor;

QJsonObject RunEvalSummary(const QStringList& args, const QString& summary) {
  QProcess p;
  p.start(LINTEL_BINARY_PATH,
          QStringList{"--no-gui", "eval", "--quiet", "--summary", summary} + args);
  p.waitForFinished(120000);
  QFile f(summary);
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QJsonDocument::fromJson(f.readAll()).object();
}

// The panel shows three decimals; the values themselves must be eval's exactly.
void CompareWithEval(const MetricsPanel& panel, const QJsonObject& j) {
  const SetMetrics& m = panel.current()->metrics;
  QCOMPARE(m.items, j["items"].toInt());
  QCOMPARE(m.doors, j["doors"].toInt());
  QCOMPARE(m.detections, j["detections"].toInt());
  QCOMPARE(m.true_positives, j["true_positives"].toInt());
  QCOMPARE(m.false_positives, j["false_positives"].toInt());
  QCOMPARE(m.hard_negative_hits, j["hard_negative_hits"].toInt());
  QCOMPARE(m.Recall(), j["recall"].toDouble());
  QCOMPARE(m.Precision(), j["precision"].toDouble());
  QCOMPARE(m.FalsePositivesPerItem(), j["false_positives_per_item"].toDouble());
  QCOMPARE(m.best.f1, j["best"].toObject()["f1"].toDouble());
  QCOMPARE(qsizetype(m.curve.size()), j["curve"].toArray().size());
  QVERIFY(panel.MetricText("recall").startsWith(QString::number(j["recall"].toDouble(), 'f', 3)));
  QVERIFY(
      panel.MetricText("precision").startsWith(QString::number(j["precision"].toDouble(), 'f', 3)));
  QVERIFY(panel.MetricText("hard_negatives")
              .startsWith(QString::number(j["hard_negative_hits"].toInt())));
}

}  // namespace

class MetricsPanelTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  QString images_, labels_;
  MainWindowOptions Options() {
    MainWindowOptions o;
    o.restore_settings = false;
    return o;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    test::EnterQtSandbox(dir_);
    // The shared door photos when they are here, else drawn doorways with YOLO labels.
    const QString shared = QString(LINTEL_FIXTURES_DIR) + "/../../../shared/data/doors";
    if (QDir(shared + "/images").exists()) {
      images_ = shared + "/images";
      labels_ = shared + "/labels";
    } else {
      qInfo("../shared/data/doors not found: using drawn doorways instead of the door photos");
      QDir().mkpath(dir_.filePath("set/images"));
      QDir().mkpath(dir_.filePath("set/labels"));
      images_ = dir_.filePath("set/images");
      labels_ = dir_.filePath("set/labels");
      for (int i = 0; i < 12; ++i) {
        const test::DrawnDoor d = test::DrawDoor(150 + 15 * i, 330 + 20 * i, 70 + 4 * i, 440);
        const QString stem = "d" + QString::number(10 + i);
        cv::imwrite((images_ + "/" + stem + ".png").toStdString(), d.frame);
        std::ofstream((labels_ + "/" + stem + ".txt").toStdString())
            << "0 " << (d.left_top.x + d.right_top.x) / 1280 << " "
            << (d.left_top.y + d.left_bottom.y) / 960 << " " << (d.right_top.x - d.left_top.x) / 640
            << " " << (d.left_bottom.y - d.left_top.y) / 480 << "\n";
      }
    }
  }

  void panelNumbersEqualEvalOnImages() {
    MainWindow w(Options());
    w.show();
    w.AttachMetrics(images_, labels_);
    MetricsPanel* panel = w.metrics_panel();
    QVERIFY(WaitFor([&] { return panel->current() != nullptr; }));
    CompareWithEval(*panel, RunEvalSummary({"--images", images_, "--labels", labels_},
                                           dir_.filePath("images.json")));
    // After a slider change, again equal: eval run with the same --set.
    w.SetParam("vertical.edge_threshold", 20);
    QVERIFY(WaitFor([&] { return panel->current()->params.vertical.edge_threshold == 20; }));
    QVERIFY(panel->previous());
    CompareWithEval(*panel, RunEvalSummary({"--images", images_, "--labels", labels_, "--set",
                                            "vertical.edge_threshold=20"},
                                           dir_.filePath("images20.json")));
    // The change from the previous parameters is shown beside each number.
    QVERIFY(panel->MetricText("recall").contains("(") ||
            panel->MetricText("recall").contains("no change"));
  }

  void panelNumbersEqualEvalOnASimScene() {
    MainWindow w(Options());
    w.show();
    w.AttachMetrics("sim:corridor", {}, 50);
    MetricsPanel* panel = w.metrics_panel();
    QVERIFY(WaitFor([&] { return panel->current() != nullptr; }));
    QCOMPARE(panel->current()->metrics.items, 50);
    CompareWithEval(*panel, RunEvalSummary({"--source", "sim:corridor", "--max-frames", "50"},
                                           dir_.filePath("sim.json")));
  }

  // A video with per-frame labels (the real corridor's format): the panel's numbers, the false
  // positives by distractor among them, are eval's.
  // Every grid line's label is its value; a curve of another set is never shown as previous.
  void thePrCurvesTicksAreTheGridLinesValuesAndNoOtherSetsCurveIsPrevious() {
    MainWindow w(Options());
    w.show();
    MetricsPanel* panel = w.metrics_panel();
    QChart* chart = panel->chart()->chart();
    for (QAbstractAxis* a : chart->axes()) {
      auto* axis = qobject_cast<QValueAxis*>(a);
      QVERIFY(axis);
      const int n = axis->tickCount();
      QVERIFY(n >= 2);
      for (int i = 0; i < n; ++i) {
        const double v = axis->min() + i * (axis->max() - axis->min()) / (n - 1);
        const QString label = QString::asprintf(axis->labelFormat().toLatin1().constData(), v);
        QVERIFY2(std::abs(label.toDouble() - v) < 1e-9,
                 qPrintable(QString("the line at %1 reads %2").arg(v).arg(label)));
      }
    }
    QLineSeries* previous = nullptr;
    for (QAbstractSeries* series : chart->series())
      if (series->name() == "previous") previous = qobject_cast<QLineSeries*>(series);
    QVERIFY(previous);
    w.AttachMetrics("sim:corridor", {}, 20);
    QVERIFY(WaitFor([&] { return panel->current() != nullptr; }));
    w.SetParam("vertical.edge_threshold", 40);  // a change: the curve before it is "previous"
    QVERIFY(WaitFor([&] { return previous->count() > 0; }));
    // Another set: nothing to compare with yet. Waited for until the junction's own result is
    // shown (the engine holds the new set a moment before the panel hears it was loaded, and
    // the corridor's result is still shown then: a loaded machine saw that moment).
    const auto corridor = panel->current();
    w.AttachMetrics("sim:junction", {}, 20);
    QVERIFY(WaitFor([&] {
      return panel->current() && panel->current() != corridor &&
             QString::fromStdString(panel->set()->source) == "sim:junction";
    }));
    QCOMPARE(previous->count(), 0);
  }

  void panelNumbersEqualEvalOnAVideoWithLabels() {
    const QString video = dir_.filePath("doors.avi");
    {
      cv::VideoWriter out(video.toStdString(), cv::CAP_FFMPEG,
                          cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15, cv::Size(640, 480));
      for (int i = 0; i < 8; ++i)
        out.write(test::DrawDoor(150 + 20 * i, 330 + 20 * i, 90, 440).frame);
    }
    const QString labels = dir_.filePath("doors.jsonl");
    {
      std::ofstream out(labels.toStdString());
      for (int i : {1, 3, 5, 7})
        out << "{\"frame\": " << i << ", \"doors\": [{\"bbox\": [" << 150 + 20 * i << ", 90, "
            << 330 + 20 * i
            << ", 440]}], \"distractors\": [{\"bbox\": [0, 0, 100, 479], \"type\": "
               "\"display_case\"}]}\n";
    }
    MainWindow w(Options());
    w.show();
    // Both widths are taken with the window shown and laid out, and the second once the
    // engine is idle with every pending event handled (on a loaded machine the layout's
    // update can come after the result).
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QCoreApplication::processEvents();
    MetricsPanel* panel = w.metrics_panel();
    const int narrowest = panel->minimumSizeHint().width();
    w.AttachMetrics(video, labels, -1, 0, 5);
    QVERIFY(WaitFor([&] { return panel->current() != nullptr && !panel->engine()->busy(); }));
    QCoreApplication::processEvents();
    QCOMPARE(panel->current()->metrics.items, 3);  // frames 1, 3 and 5
    // A video set's summary is a long line: it wraps, and the dock keeps its width.
    QVERIFY2(
        panel->minimumSizeHint().width() <= narrowest,
        qPrintable(QString("%1 > %2 px").arg(panel->minimumSizeHint().width()).arg(narrowest)));
    QCOMPARE(QString::fromStdString(panel->set()->Description()),
             QString("doors.avi: 3 frames, 3 near, fully visible doors"));
    const QJsonObject j = RunEvalSummary({"--source", video, "--labels", labels, "--frames", "0-5"},
                                         dir_.filePath("video.json"));
    CompareWithEval(*panel, j);
    const QJsonObject kinds = j["false_positives_by_kind"].toObject();
    for (const auto& [kind, n] : panel->current()->metrics.false_positives_by_kind)
      QCOMPARE(n, kinds[QString::fromStdString(kind)].toInt());
    QCOMPARE(qsizetype(panel->current()->metrics.false_positives_by_kind.size()), kinds.size());
  }

  void parameterChangeCancelsAndRestarts() {
    MainWindow w(Options());
    w.show();
    w.AttachMetrics("sim:corridor", {}, 80);
    MetricsPanel* panel = w.metrics_panel();
    QVERIFY(WaitFor([&] { return panel->current() != nullptr; }));
    const int started = panel->engine()->runs_started();
    // Change the parameters from inside the next run, after its fifth frame: that run is
    // then certainly in progress, and must give way to one for the new value.
    std::atomic<bool> changed{false};
    DetectorParams next = w.params();
    next.horizontal.edge_threshold = 30;
    panel->engine()->SetItemHookForTest([&](int done, int) {
      if (done == 5 && !changed.exchange(true)) panel->engine()->SetParams(next);
    });
    QSignalSpy finished(panel->engine(), &MetricsEngine::finished);
    w.SetParam("horizontal.edge_threshold", 20);
    QVERIFY(WaitFor([&] { return !finished.isEmpty() && !panel->engine()->busy(); }));
    panel->engine()->SetItemHookForTest({});
    QCOMPARE(panel->engine()->runs_cancelled(), 1);
    QCOMPARE(panel->engine()->runs_started(), started + 2);
    QCOMPARE(finished.count(), 1);  // the cancelled run never reported
    QCOMPARE(panel->current()->params.horizontal.edge_threshold, 30);
    QCOMPARE(panel->current()->metrics.items, 80);
    // Stepping frames is not a parameter change: nothing is recomputed.
    w.OpenSource("sim:corridor");
    QVERIFY(WaitFor([&] { return w.idle() && w.shown(); }));
    w.Step(1);
    QVERIFY(WaitFor([&] { return w.idle() && w.shown() && w.shown()->frame == 1; }));
    QCOMPARE(panel->engine()->runs_started(), started + 2);
  }

  void deltasAfterADragAreAgainstThePreDragValues() {
    MainWindow w(Options());
    w.show();
    w.AttachMetrics("sim:corridor", {}, 40);
    MetricsPanel* panel = w.metrics_panel();
    QVERIFY(WaitFor([&] { return panel->current() != nullptr && !panel->engine()->busy(); }));
    const auto before = panel->current();
    const int v0 = w.params().vertical.edge_threshold;
    // A drag: live values, each computed to the end (so the last computed is mid-drag), then the
    // release commits the last one.
    ParamPanel* params = w.param_panel();
    for (int v : {v0 + 20, v0 + 40}) {
      emit params->liveChange("vertical.edge_threshold", v);
      QVERIFY(WaitFor([&] {
        return panel->current()->params.vertical.edge_threshold == v && !panel->engine()->busy();
      }));
    }
    const auto mid = panel->current();
    emit params->liveChange("vertical.edge_threshold", v0 + 60);
    emit params->committed("vertical.edge_threshold", v0, v0 + 60);
    QVERIFY(WaitFor([&] {
      return panel->current()->params.vertical.edge_threshold == v0 + 60 &&
             !panel->engine()->busy();
    }));
    const SetMetrics& now = panel->current()->metrics;
    QVERIFY(panel->previous());
    QCOMPARE(panel->previous()->params.vertical.edge_threshold, v0);  // not the mid-drag value
    QVERIFY(now.Recall() != mid->metrics.Recall() || now.Recall() != before->metrics.Recall());
    const double d = now.Recall() - before->metrics.Recall();
    const QString shown = panel->MetricText("recall");
    if (std::abs(d) > 1e-9)
      QVERIFY2(shown.contains(QString("%1%2").arg(d > 0 ? "+" : "").arg(d, 0, 'f', 3)),
               qPrintable(shown));
    // Undo is one step: the metrics then compare with the dragged value.
    w.undo_stack()->undo();
    QVERIFY(WaitFor([&] {
      return panel->current()->params.vertical.edge_threshold == v0 && !panel->engine()->busy();
    }));
    QVERIFY(panel->previous());
    QCOMPARE(panel->previous()->params.vertical.edge_threshold, v0 + 60);
  }

  void aPinnedPresetIsTheBaselineWhateverTheUndoSteps() {
    MainWindow w(Options());
    w.show();
    w.AttachMetrics("sim:corridor", {}, 30);
    MetricsPanel* panel = w.metrics_panel();
    QVERIFY(WaitFor([&] { return panel->current() != nullptr && !panel->engine()->busy(); }));
    // "Compare with: thesis": never evaluated, so it is computed first, then the current set again.
    auto* compare = panel->findChild<QComboBox*>("metrics-compare");
    QVERIFY(compare && compare->findText("thesis") > 0);
    emit panel->baselineRequested("thesis");
    const DetectorParams thesis = MakePreset(Preset::kThesis);
    QVERIFY(WaitFor([&] { return panel->previous() != nullptr && !panel->engine()->busy(); }));
    QVERIFY(ParamValues(panel->previous()->params) == ParamValues(thesis));
    QVERIFY(ParamValues(panel->current()->params) == ParamValues(w.params()));
    QCOMPARE(compare->currentText(), QString("thesis"));
    // A parameter step does not move a pinned baseline.
    w.SetParam("vertical.edge_threshold", w.params().vertical.edge_threshold + 10);
    QVERIFY(WaitFor([&] {
      return ParamValues(panel->current()->params) == ParamValues(w.params()) &&
             !panel->engine()->busy();
    }));
    QVERIFY(ParamValues(panel->previous()->params) == ParamValues(thesis));
    const double d = panel->current()->metrics.Recall() - panel->previous()->metrics.Recall();
    QVERIFY2(panel->MetricText("recall").contains(
                 QString("%1%2").arg(d > 0 ? "+" : "").arg(d, 0, 'f', 3)),
             qPrintable(panel->MetricText("recall")));
    // Back to "before this step".
    emit panel->baselineRequested("");
    QVERIFY(!panel->pinned());
    w.SetParam("vertical.edge_threshold", w.params().vertical.edge_threshold + 10);
    QVERIFY(WaitFor([&] {
      return ParamValues(panel->current()->params) == ParamValues(w.params()) &&
             !panel->engine()->busy();
    }));
    QVERIFY(panel->previous());
    QVERIFY(ParamValues(panel->previous()->params) != ParamValues(thesis));
  }

  void clickingAFindingShowsItsFrame() {
    MainWindow w(Options());
    w.show();
    w.AttachMetrics("sim:corridor", {}, 60);
    MetricsPanel* panel = w.metrics_panel();
    QVERIFY(WaitFor([&] { return panel->current() != nullptr; }));
    QListWidget* list = panel->findings();
    QVERIFY(list->count() > 0);
    QListWidgetItem* item = list->item(list->count() - 1);
    const int frame = item->data(Qt::UserRole).toInt();
    QVERIFY(frame > 0);
    const QRect r = list->visualItemRect(item);
    list->scrollToItem(item);
    QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(item).center());
    Q_UNUSED(r);
    QVERIFY(WaitFor([&] { return w.idle() && w.shown() && w.shown()->frame == frame; }));
    QCOMPARE(w.source(), QString("sim:corridor"));
  }

  // The metrics engine and the tune dialog's thread turn an exception into a message and go on.
  void anExceptionInTheMetricsOrTheTuneThreadIsShownAndTheyGoOn() {
    MainWindow w(Options());
    w.show();
    MetricsPanel* panel = w.metrics_panel();
    ArmFault("metrics");
    w.AttachMetrics("sim:corridor", {}, 24);
    QVERIFY(WaitFor([&] { return panel->status_text().contains("injected fault"); }));
    QVERIFY2(panel->status_text().contains("Cannot attach: metrics:"),
             qPrintable(panel->status_text()));
    w.AttachMetrics("sim:corridor", {}, 24);  // the engine is still there
    QVERIFY(WaitFor([&] { return panel->current() != nullptr; }));

    TuneDialog* tune = w.OpenTuneDialog();
    QVERIFY(tune);
    tune->budget()->setValue(15);
    QSignalSpy done(tune, &TuneDialog::done);
    ArmFault("tune");
    tune->Start();
    QVERIFY(WaitFor([&] { return !done.isEmpty(); }));
    QCOMPARE(done.takeFirst().at(0).toBool(), false);
    QVERIFY2(tune->status_text().contains("Tuning failed: tune: injected fault"),
             qPrintable(tune->status_text()));
    QVERIFY(!tune->running());
    QVERIFY(tune->saved_preset().isEmpty());
  }

  void tuneCancelsAndThenLoadsItsResultAsAPreset() {
    MainWindow w(Options());
    w.show();
    w.AttachMetrics("sim:corridor", {}, 48);
    MetricsPanel* panel = w.metrics_panel();
    QVERIFY(WaitFor([&] { return panel->current() != nullptr; }));
    TuneDialog* tune = w.OpenTuneDialog();
    QVERIFY(tune);
    tune->folds()->setValue(2);
    tune->budget()->setValue(1000);
    QSignalSpy done(tune, &TuneDialog::done);
    tune->Start();
    QVERIFY(tune->running());
    tune->Cancel();
    QVERIFY(WaitFor([&] { return !done.isEmpty(); }));
    QCOMPARE(done.takeFirst().at(0).toBool(), true);
    QVERIFY(tune->saved_preset().isEmpty());
    QVERIFY(!tune->apply_button()->isEnabled());
    QCOMPARE(ChangedKeys(w.params()).size(), size_t{0});
  }

  // On a video labels set: the result is offered, applied as the set's own preset (one undo
  // step, selected in the Preset box), and a second run on the same set replaces that preset.
  void tuneOnAVideoSetAppliesItsResultAsTheSetsSelectedPreset() {
    const QString video = dir_.filePath("walk.avi");
    const QString labels = dir_.filePath("walk.jsonl");
    {
      cv::VideoWriter out(video.toStdString(), cv::CAP_FFMPEG,
                          cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15, cv::Size(640, 480));
      std::ofstream l(labels.toStdString());
      for (int i = 0; i < 12; ++i) {
        out.write(test::DrawDoor(120 + 12 * i, 310 + 12 * i, 90, 440).frame);
        l << "{\"frame\": " << i << ", \"doors\": [{\"bbox\": [" << 120 + 12 * i << ", 90, "
          << 310 + 12 * i << ", 440]}]}\n";
      }
    }
    MainWindow w(Options());
    w.show();
    // A base that misses these doors (jambs shorter than asked for): the search must move it.
    w.SetParam("vertical.min_length", 200);
    w.AttachMetrics(video, labels);
    MetricsPanel* panel = w.metrics_panel();
    QVERIFY(WaitFor([&] { return panel->current() != nullptr; }));
    QCOMPARE(panel->current()->metrics.true_positives, 0);
    for (int run = 0; run < 2; ++run) {
      TuneDialog* tune = w.OpenTuneDialog();
      QVERIFY(tune);
      tune->folds()->setValue(2);
      tune->budget()->setValue(60);
      QSignalSpy done(tune, &TuneDialog::done);
      QSignalSpy ready(tune, &TuneDialog::presetReady);
      tune->Start();
      QVERIFY(WaitFor([&] { return !done.isEmpty(); }, 120000));
      QCOMPARE(done.takeFirst().at(0).toBool(), false);
      QCOMPARE(ready.count(), 0);  // offered, not applied
      QCOMPARE(tune->saved_preset(), QString("tuned-walk"));
      QVERIFY2(tune->apply_button()->isEnabled(), qPrintable(tune->status_text()));
      tune->apply_button()->click();
      QCOMPARE(ready.count(), 1);
      for (const ParamSpec& s : ParamTable())
        QCOMPARE(s.get(w.params()), s.get(tune->result()->tuned));
      QCOMPARE(w.undo_stack()->undoText(), QString("preset tuned-walk"));
      QCOMPARE(w.param_panel()->preset_box()->currentText(), QString("tuned-walk"));
      QVERIFY(WaitFor(
          [&] { return panel->current() && panel->current()->metrics.true_positives > 0; }));
      if (run == 0) w.SetParam("vertical.min_length", 200);  // again, for the second run
    }
    // One preset for the set, however often it is tuned.
    int presets = 0;
    for (const QFileInfo& f :
         QDir(QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation) + "/presets")
             .entryInfoList({"tuned-walk*.json"}, QDir::Files))
      presets += f.exists();
    QCOMPARE(presets, 1);
  }
};

QTEST_MAIN(MetricsPanelTest)
#include "metrics_panel_test.moc"
