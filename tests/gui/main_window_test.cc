// The tuning bench as a user drives it, on the offscreen platform: sliders, undo, exact
// stepping over a real video, config export checked against the runner, bad sources,
// bookmarks checked by the runner, snapshots.
#include "app/gui/main_window.h"

#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLayout>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTemporaryDir>
#include <QtTest>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "app/gui/calibration_page.h"
#include "app/gui/devices_window.h"
#include "app/gui/export_dialog.h"
#include "app/gui/run_window.h"
#include "core/detect/result_json.h"
#include "core/params/param_table.h"
#include "core/util/guarded.h"
#include "tests/support/qt/qt_sandbox.h"
#include "tests/support/test_scenes.h"
#include "widgets/image_view.h"
#include "widgets/param_panel.h"

using namespace lintel;

namespace {

// Waits (running the event loop, not sleeping) until the window shows `frame` with nothing
// pending.
using lintel::test::WaitFor;

bool WaitShown(MainWindow& w, int frame, int timeout_ms = 20000) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < timeout_ms) {
    if (w.idle() && w.shown() && w.shown()->frame == frame) return true;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return false;
}

struct Run {
  int exit_code = -1;
  QString out, err;
};

Run Lintel(const QStringList& args) {
  QProcess p;
  p.start(LINTEL_BINARY_PATH, args);
  p.waitForFinished(120000);
  return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
          QString::fromUtf8(p.readAllStandardError())};
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  QString door_image_, video_;
  std::vector<cv::Mat> video_frames_;  // decoded sequentially, the reference
  MainWindowOptions Options() {
    MainWindowOptions o;
    o.restore_settings = false;
    o.binary =
        LINTEL_BINARY_PATH;  // what the exported command names, as the real bench names itself
    return o;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    test::EnterQtSandbox(dir_);
    door_image_ = dir_.filePath("door.png");
    QVERIFY(cv::imwrite(door_image_.toStdString(), test::DrawDoor().frame));
    // A video whose frames all differ (a moving door and the index as a bar code), MPEG-4
    // part 2 with the encoder's keyframe interval, through OpenCV's FFmpeg backend.
    video_ = dir_.filePath("walk.avi");
    cv::VideoWriter writer(video_.toStdString(), cv::CAP_FFMPEG,
                           cv::VideoWriter::fourcc('X', 'V', 'I', 'D'), 15, cv::Size(640, 480));
    QVERIFY(writer.isOpened());
    for (int i = 0; i < 75; ++i) {
      cv::Mat f = test::DrawDoor(200 + i, 400 + i).frame;
      for (int b = 0; b < 7; ++b)
        cv::rectangle(f, cv::Rect(20 + b * 30, 20, 24, 24), cv::Scalar::all((i >> b) & 1 ? 255 : 0),
                      cv::FILLED);
      writer.write(f);
    }
    writer.release();
    cv::VideoCapture cap(video_.toStdString(), cv::CAP_FFMPEG);
    cv::Mat f;
    while (cap.read(f)) video_frames_.push_back(f.clone());
    QCOMPARE(int(video_frames_.size()), 75);
  }

  void sliderChangesTheParameterAndTheResultAndUndoRestoresIt() {
    MainWindow w(Options());
    w.show();
    w.OpenSource(door_image_);
    QVERIFY(WaitShown(w, 0));
    QVERIFY(w.shown()->result.doors.size() >= 1);
    const double before = w.params().match.min_height;
    auto* slider = w.param_panel()->findChild<QSlider*>("slider:match.min_height");
    QVERIFY(slider);
    slider->setValue(slider->maximum());  // a keyboard-like change: one step
    QVERIFY(w.params().match.min_height > before);
    QVERIFY(WaitShown(w, 0));
    QCOMPARE(int(w.shown()->result.doors.size()), 0);  // no door is that tall
    QCOMPARE(w.undo_stack()->count(), 1);
    QVERIFY(w.isWindowModified());
    w.undo_stack()->undo();
    QCOMPARE(w.params().match.min_height, before);
    const ParamSpec* spec = FindParam("match.min_height");
    QCOMPARE(slider->value(), int(std::lround((before - spec->min) / spec->step)));
    QVERIFY(WaitShown(w, 0));
    QVERIFY(w.shown()->result.doors.size() >= 1);
    QVERIFY(!w.isWindowModified());
    w.undo_stack()->redo();
    QVERIFY(w.params().match.min_height > before);
  }

  // Ctrl+Z and Ctrl+Shift+Z from the keyboard: each key once on its action (a key given twice
  // is an "ambiguous shortcut" that Qt ignores).
  void undoAndRedoWorkFromTheKeyboard() {
    MainWindow w(Options());
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QAction* redo = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
      if (a->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z))) redo = a;
    QVERIFY(redo);
    const QList<QKeySequence> keys = redo->shortcuts();
    for (const QKeySequence& k : keys) QCOMPARE(keys.count(k), 1);
    const double before = w.params().match.min_height;
    w.SetParam("match.min_height", before + 10);
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(w.params().match.min_height, before);
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(w.params().match.min_height, before + 10);
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QTest::keyClick(&w, Qt::Key_Y, Qt::ControlModifier);
    QCOMPARE(w.params().match.min_height, before + 10);
  }

  void oneSliderDragIsOneUndoStep() {
    MainWindow w(Options());
    w.OpenSource(door_image_);
    QVERIFY(WaitShown(w, 0));
    auto* slider = w.param_panel()->findChild<QSlider*>("slider:vertical.edge_threshold");
    QVERIFY(slider);
    const int start = w.params().vertical.edge_threshold;
    slider->setSliderDown(true);  // the user grabs the handle...
    for (int i = 1; i <= 12; ++i) slider->setValue(slider->value() + 1);  // ...drags...
    QVERIFY(w.params().vertical.edge_threshold > start);                  // live while dragging
    QCOMPARE(w.undo_stack()->count(), 0);
    slider->setSliderDown(false);  // ...and lets go
    QCOMPARE(w.undo_stack()->count(), 1);
    w.undo_stack()->undo();
    QCOMPARE(w.params().vertical.edge_threshold, start);
  }

  // A press beside the handle moves the handle there and is one change with its release, not a
  // page step committed at once and repeated while the button is held.
  void onePressBesideASlidersHandleIsOneUndoStep() {
    MainWindow w(Options());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    auto* slider = w.param_panel()->findChild<QSlider*>("slider:vertical.edge_threshold");
    QVERIFY(slider);
    slider->setMinimumWidth(200);
    QTRY_VERIFY(slider->width() >= 200);
    const double start = w.params().vertical.edge_threshold;
    const QPoint beside(slider->width() * 3 / 4, slider->height() / 2);
    QTest::mousePress(slider, Qt::LeftButton, {}, beside);
    QVERIFY(slider->isSliderDown());
    QVERIFY(w.params().vertical.edge_threshold > start);  // live while pressed
    QCOMPARE(w.undo_stack()->count(), 0);                 // nothing committed yet
    QTest::mouseMove(slider, QPoint(slider->width() * 2 / 3, slider->height() / 2));
    QTest::mouseRelease(slider, Qt::LeftButton, {},
                        QPoint(slider->width() * 2 / 3, slider->height() / 2));
    QCOMPARE(w.undo_stack()->count(), 1);
    const double now = w.params().vertical.edge_threshold;
    const ParamSpec* spec = FindParam("vertical.edge_threshold");
    // About two thirds of the range: where the press ended, not one page from the start.
    QVERIFY2(std::abs((now - spec->min) / (spec->max - spec->min) - 2.0 / 3) < 0.1,
             qPrintable(QString::number(now)));
    w.undo_stack()->undo();
    QCOMPARE(w.params().vertical.edge_threshold, start);
  }

  void steppingBackAndForthShowsExactlyTheSequentiallyDecodedFrames() {
    MainWindow w(Options());
    w.OpenSource(video_);
    QVERIFY(WaitShown(w, 0));
    const int path[] = {1, 2, 3, 13, 12, 11, 40, 39, 74, 73, 5, 4, 0, 30, 31, 29, 60, 10, 61};
    for (int f : path) {
      w.GoToFrame(f);
      QVERIFY2(WaitShown(w, f), qPrintable(QString("frame %1").arg(f)));
      QCOMPARE(cv::norm(w.shown()->read.image, video_frames_[size_t(f)], cv::NORM_INF), 0.0);
    }
    QCOMPARE(w.frame_count(), 75);
  }

  void syntheticScenesStepExactlyAndCarryTheirTruth() {
    MainWindow w(Options());
    w.OpenSource("sim:cabinet");
    QVERIFY(WaitShown(w, 0));
    w.GoToFrame(50);
    QVERIFY(WaitShown(w, 50));
    const cv::Mat a = w.shown()->read.image.clone();
    QVERIFY(w.shown()->truth.has_value());
    QCOMPARE(w.shown()->truth->frame, 50);
    w.GoToFrame(49);
    QVERIFY(WaitShown(w, 49));
    w.GoToFrame(50);
    QVERIFY(WaitShown(w, 50));
    QCOMPARE(cv::norm(a, w.shown()->read.image, cv::NORM_INF), 0.0);
  }

  void syntheticScenesAreVerifiedWithTheLaserAndShownInTheRangePane() {
    MainWindow w(Options());
    w.OpenSource("sim:cabinet");
    QVERIFY(WaitShown(w, 0));
    w.GoToFrame(40);
    QVERIFY(WaitShown(w, 40));
    QVERIFY(w.shown()->laser.has_value());
    QVERIFY(w.shown()->laser->stripe.found() > 300);
    QCOMPARE(w.shown()->verifications.size(), w.shown()->result.doors.size());
    for (const Verification& v : w.shown()->verifications)
      QVERIFY2(!v.verified, v.reason.c_str());  // cabinets only
  }

  void calibrationPageCapturesFitsAndRestoresThePreviousFit() {
    MainWindow w(Options());
    CalibrationPage* page = w.calibration_page();
    QVERIFY(!page->Capture(0.0));  // typed as 0
    QVERIFY(page->message().contains("outside 0.3 to 10 m"));
    QVERIFY(!page->Capture(150.0));  // typed in centimetres
    for (double d : {0.8, 1.2, 1.6, 2.0, 2.5, 3.0, 3.6}) QVERIFY(page->Capture(d));
    QVERIFY(!page->Capture(2.0));  // a duplicate
    QVERIFY(page->message().contains("exists already"));
    QSignalSpy fitted(page, &CalibrationPage::fitted);
    page->Fit();
    QVERIFY(fitted.wait(30000));
    QVERIFY(page->report() && page->report()->accepted);
    const double fy7 = page->report()->calibration.model.fy;
    QVERIFY(page->Capture(4.2));
    page->Fit();
    QVERIFY(fitted.wait(30000));
    QCOMPARE(int(page->report()->calibration.samples.size()), 8);
    page->DeleteSample(7);  // the last one: the 7-sample fit comes back
    QVERIFY(page->report());
    QCOMPARE(page->report()->calibration.model.fy, fy7);
    emit page->saveRequested(page->report()->calibration);
    QVERIFY(w.config().calibration.has_value());
    QVERIFY(w.isWindowModified());
  }

  // A worker that throws shows its error and goes on: the window stays up (issue 16).
  void anExceptionInTheWorkersIsShownAndTheBenchGoesOn() {
    MainWindow w(Options());
    w.show();
    w.OpenSource("sim:corridor");
    QVERIFY(WaitShown(w, 0));
    ArmFault("pipeline worker");
    w.GoToFrame(1);
    auto* banner = w.findChild<QLabel*>("error-banner");
    QVERIFY(banner);
    QVERIFY(WaitFor([&] { return !banner->isHidden(); }));
    QVERIFY2(banner->text().contains("pipeline worker: injected fault"),
             qPrintable(banner->text()));
    w.GoToFrame(2);  // the worker is still there
    QVERIFY(WaitShown(w, 2));

    CalibrationPage* page = w.calibration_page();
    for (double d : {0.8, 1.6, 2.5, 3.6}) QVERIFY(page->Capture(d));
    ArmFault("calibration fit");
    page->Fit();
    QVERIFY(WaitFor([&] { return page->message().contains("Fit failed"); }));
    QVERIFY(page->message().contains("injected fault in the calibration fit"));
    QSignalSpy fitted(page, &CalibrationPage::fitted);
    page->Fit();  // and fits again
    QVERIFY(fitted.wait(30000));
    QVERIFY(page->report());
  }

  void aDragOnTheOriginalPaneMarksTheCalibrationTarget() {
    MainWindow w(Options());
    w.resize(1400, 900);
    w.show();
    w.OpenSource("sim:corridor");
    QVERIFY(WaitShown(w, 0));
    CalibrationPage* page = w.calibration_page();
    QVERIFY(!page->target_columns());
    page->SetMarking(true);
    ImageView* original = w.panes()[0];
    const QPoint a(original->width() / 3, original->height() / 2),
        b(2 * original->width() / 3, original->height() / 2);
    QTest::mousePress(original, Qt::LeftButton, {}, a);
    QTest::mouseMove(original, b);
    QTest::mouseRelease(original, Qt::LeftButton, {}, b);
    const auto span = page->target_columns();
    QVERIFY(span.has_value());
    QCOMPARE(span->first, int(std::lround(original->ToFrame(a).x())));
    QCOMPARE(span->last, int(std::lround(original->ToFrame(b).x())));
    QVERIFY(span->last - span->first > 100);
    QVERIFY(!page->marking());  // one drag, then the pane pans again
  }

  void exportedConfigGivesTheRunnerTheSameDetections() {
    MainWindow w(Options());
    w.OpenSource("sim:corridor");
    QVERIFY(WaitShown(w, 0));
    w.GoToFrame(90);
    w.SetParam("vertical.edge_threshold", 10);
    w.SetParam("match.min_height", 80);
    QVERIFY(WaitShown(w, 90));
    const auto gui = DoorBoxesInSource(w.shown()->result, {});
    QVERIFY(!gui.empty());
    QString command, error;
    const QString config = dir_.filePath("exported.json");
    QVERIFY2(w.ExportForHeadless(config, &command, &error), qPrintable(error));
    QVERIFY(command.contains("--config " + config));
    QVERIFY(command.contains("--source sim:corridor"));
    QVERIFY(!w.isWindowModified());
    QVERIFY2(command.startsWith(QString(LINTEL_BINARY_PATH) + " --no-gui"), qPrintable(command));
    // Run the command exactly as the dialog shows it (a shell, in a fresh folder: it writes
    // results.jsonl there) and compare frame 90's detections.
    QTemporaryDir run_dir;
    QProcess shell;
    shell.setWorkingDirectory(run_dir.path());
    shell.start("/bin/sh", {"-c", command});
    QVERIFY(shell.waitForFinished(300000));
    QCOMPARE(shell.exitCode(), 0);
    QFile results(run_dir.filePath("results.jsonl"));
    QVERIFY(results.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(results.readAll()).split('\n', Qt::SkipEmptyParts);
    QVERIFY(lines.size() > 90);
    const QJsonObject last = QJsonDocument::fromJson(lines[90].toUtf8()).object();
    QCOMPARE(last["frame"].toInt(), 90);
    const QJsonArray doors = last["doors"].toArray();
    QCOMPARE(doors.size(), qsizetype(gui.size()));
    for (qsizetype i = 0; i < doors.size(); ++i) {
      const QJsonArray b = doors[i].toObject()["bbox"].toArray();  // [x0, y0, x1, y1]
      QVERIFY(std::abs(b[0].toDouble() - gui[size_t(i)].x) < 0.01);
      QVERIFY(std::abs(b[3].toDouble() - (gui[size_t(i)].y + gui[size_t(i)].height)) < 0.01);
    }
    // Run now does the same from the dialog, in its own folder, and shows what the runner said.
    QTemporaryDir now_dir;
    ExportDialog dialog(command, now_dir.path(), "");
    QSignalSpy done(&dialog, &ExportDialog::finished);
    dialog.RunNow();
    QVERIFY(done.wait(300000));
    QCOMPARE(done.at(0).at(0).toInt(), 0);
    QVERIFY2(dialog.output().contains("recall"), qPrintable(dialog.output()));
    QFile again(now_dir.filePath("results.jsonl"));
    QVERIFY(again.open(QIODevice::ReadOnly));
    QCOMPARE(QString::fromUtf8(again.readAll()).split('\n', Qt::SkipEmptyParts).size(),
             lines.size());
  }

  void everyLayoutFitsA1024By700ScreenWithTheTimelineWhole() {
    MainWindow w(Options());
    w.show();
    w.OpenSource("sim:corridor");
    QVERIFY(WaitShown(w, 0));
    auto* timeline = w.findChild<QSlider*>("timeline");
    QVERIFY(timeline);
    for (const QString layout : {"tune", "metrics"}) {
      w.resize(1024, 700);
      w.ApplyLayout(layout);
      w.resize(1024, 700);
      QCoreApplication::processEvents();
      QVERIFY2(w.minimumSizeHint().width() <= 1024 && w.minimumSizeHint().height() <= 700,
               qPrintable(QString("%1: %2x%3")
                              .arg(layout)
                              .arg(w.minimumSizeHint().width())
                              .arg(w.minimumSizeHint().height())));
      QCOMPARE(w.width(), 1024);
      QVERIFY2(timeline->width() >= 200, qPrintable(QString::number(timeline->width())));
    }
    w.ApplyLayout("devices");
    QVERIFY(w.devices_window()->isVisible());
    QVERIFY(w.devices_window()->minimumSizeHint().width() <= 1024 &&
            w.devices_window()->minimumSizeHint().height() <= 700);
    w.ApplyLayout("run");
    QVERIFY(w.run_window()->isVisible());
    QVERIFY(w.run_window()->minimumSizeHint().width() <= 1024 &&
            w.run_window()->minimumSizeHint().height() <= 700);
  }

  // The window keeps its size while the user works: no widening by a few pixels per change
  // (a label or a value growing must not push the window out).
  void theWindowKeepsItsSizeThroughChangesAndSteps() {
    MainWindow w(Options());
    w.resize(1024, 700);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.OpenSource("sim:corridor");
    QVERIFY(WaitShown(w, 0));
    const QSize size = w.size();
    for (int i = 1; i <= 12; ++i) {
      w.SetParam("vertical.edge_threshold", 12 + (i % 2 ? 25 : 0));  // a changed label, bold
      w.GoToFrame(i * 30);
      QVERIFY(WaitShown(w, i * 30));
      QCOMPARE(w.size(), size);
    }
    w.undo_stack()->undo();
    QVERIFY(WaitShown(w, 360));
    QCOMPARE(w.size(), size);
  }

  void theParameterPanelFiltersAndShiftDragsInFineSteps() {
    MainWindow w(Options());
    ParamPanel* panel = w.param_panel();
    const int all = panel->visible_rows();
    auto* search = panel->findChild<QLineEdit*>("param-search");
    search->setText("max_gap");
    QCOMPARE(panel->visible_rows(), 2);  // vertical.max_gap and horizontal.max_gap
    search->setText("");
    QCOMPARE(panel->visible_rows(), all);
    w.SetParam("vertical.edge_threshold", 30);
    panel->findChild<QCheckBox*>("changed-only")->setChecked(true);
    QCOMPARE(panel->visible_rows(), 1);
    panel->findChild<QCheckBox*>("changed-only")->setChecked(false);
    // A changed parameter's name is bold with a dot, in a column of fixed width: no slider moves.
    auto* slider = panel->findChild<QSlider*>("slider:vertical.edge_threshold");
    auto* other = panel->findChild<QSlider*>("slider:vertical.hough_min_votes");
    QVERIFY(slider && other);
    w.resize(1600, 1000);
    w.show();
    QCoreApplication::processEvents();
    const int x = other->mapTo(panel, QPoint(0, 0)).x();
    w.SetParam("vertical.hough_min_votes", 60);
    QCoreApplication::processEvents();
    QCOMPARE(other->mapTo(panel, QPoint(0, 0)).x(), x);
    // A 40 px drag with Shift held moves a tenth as far as without.
    auto drag = [&](Qt::KeyboardModifiers mods) {
      const int start = slider->value();
      QStyleOptionSlider opt;
      opt.initFrom(slider);
      opt.orientation = slider->orientation();
      opt.minimum = slider->minimum();
      opt.maximum = slider->maximum();
      opt.sliderPosition = opt.sliderValue = start;
      const QPoint handle =
          slider->style()
              ->subControlRect(QStyle::CC_Slider, &opt, QStyle::SC_SliderHandle, slider)
              .center();
      QMouseEvent press(QEvent::MouseButtonPress, handle, slider->mapToGlobal(handle),
                        Qt::LeftButton, Qt::LeftButton, mods);
      QApplication::sendEvent(slider, &press);
      const QPoint to = handle + QPoint(40, 0);
      QMouseEvent move(QEvent::MouseMove, to, slider->mapToGlobal(to), Qt::NoButton, Qt::LeftButton,
                       mods);
      QApplication::sendEvent(slider, &move);
      QMouseEvent release(QEvent::MouseButtonRelease, to, slider->mapToGlobal(to), Qt::LeftButton,
                          Qt::NoButton, mods);
      QApplication::sendEvent(slider, &release);
      return slider->value() - start;
    };
    const int coarse = drag(Qt::NoModifier);
    w.SetParam("vertical.edge_threshold", 30);
    const int fine = drag(Qt::ShiftModifier);
    QVERIFY2(coarse >= 20 && fine >= 1 && fine * 5 <= coarse,
             qPrintable(QString("coarse %1, fine %2").arg(coarse).arg(fine)));
  }

  void aClickOnAPaneGivesTheArrowKeysBackToTheTransport() {
    MainWindow w(Options());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    w.OpenSource("sim:corridor");
    QVERIFY(WaitShown(w, 0));
    auto* field = w.findChild<QSpinBox*>("goto");
    QVERIFY(field);
    QTest::mouseClick(field, Qt::LeftButton);
    QCOMPARE(QApplication::focusWidget() == field ||
                 QApplication::focusWidget()->parentWidget() == field,
             true);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Right);  // moves the cursor in the field
    QCOMPARE(w.frame(), 0);
    ImageView* pane = w.panes()[2];
    QTest::mouseClick(pane, Qt::LeftButton, {}, pane->rect().center());
    QCOMPARE(QApplication::focusWidget(), static_cast<QWidget*>(pane));
    QTest::keyClick(pane, Qt::Key_Right);
    QCOMPARE(w.frame(), 1);
    // Enter in a field commits it and hands the keys back too.
    QTest::mouseClick(field, Qt::LeftButton);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Return);
    QTRY_VERIFY(qobject_cast<ImageView*>(QApplication::focusWidget()) != nullptr);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Right);
    QCOMPARE(w.frame(), 2);
  }

  void anEmergencyStopShowsABannerUntilReset() {
    MainWindow w(Options());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    DeviceHub* hub = w.devices_window()->hub();
    QVERIFY(!w.stop_banner_shown());
    QTest::keyClick(&w, Qt::Key_Escape);
    QVERIFY(hub->stopped());
    QVERIFY(w.stop_banner_shown());
    for (int i = 0; i < 20; ++i) QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    QVERIFY2(w.stop_banner_shown(), "the banner lasts");
    hub->controller().SetLaser(true, hub->now_s());
    QVERIFY2(!hub->controller().laser_commanded(), "latched: the laser stays off");
    QVERIFY(QString::fromStdString(hub->controller().last_error()).contains("Reset"));
    auto* reset = w.findChild<QPushButton*>("stop-reset");
    QVERIFY(reset);
    QCOMPARE(reset->focusPolicy(), Qt::NoFocus);
    QTest::mouseClick(reset, Qt::LeftButton);
    QVERIFY(!w.stop_banner_shown());
    QVERIFY(!hub->stopped());
    // Unlatched: a laser-on is no longer refused for the stop (with no controller connected it
    // is refused for want of a confirmed lease, as it must be).
    hub->controller().SetLaser(true, hub->now_s());
    QVERIFY(!QString::fromStdString(hub->controller().last_error()).contains("emergency stop"));
    hub->controller().SetLaser(false, hub->now_s());
  }

  void aBadSourceShowsWhyAndTheWindowStaysUsable() {
    MainWindow w(Options());
    w.OpenSource(door_image_);
    QVERIFY(WaitShown(w, 0));
    QSignalSpy opened(&w, &MainWindow::sourceOpened);
    w.OpenSource(dir_.filePath("no-such-video.mp4"));
    QVERIFY(opened.wait(10000));
    QCOMPARE(opened.takeFirst().at(0).toBool(), false);
    QVERIFY(w.error_text().contains("Cannot open"));
    QVERIFY(w.error_text().contains("no such file"));
    QCOMPARE(w.source(), door_image_);  // the previous source is still there
    QFile garbage(dir_.filePath("garbage.mp4"));
    QVERIFY(garbage.open(QIODevice::WriteOnly));
    garbage.write(QByteArray(4096, 'x'));
    garbage.close();
    w.OpenSource(garbage.fileName());
    QVERIFY(opened.wait(10000));
    QVERIFY(w.error_text().contains("cannot open as video"));
    w.SetParam("match.min_height", 60);  // still usable
    QVERIFY(WaitShown(w, 0));
    w.OpenSource("sim:elevator");
    QVERIFY(opened.wait(10000));
    QVERIFY(WaitShown(w, 0));
    QVERIFY(w.error_text().isEmpty());
  }

  void bookmarksExportAndTheRunnerChecksThem() {
    MainWindow w(Options());
    w.OpenSource("sim:corridor");
    QVERIFY(WaitShown(w, 0));
    w.GoToFrame(90);
    QVERIFY(WaitShown(w, 90));
    QVERIFY(!w.shown()->result.doors.empty());
    w.AddBookmark("both doors found", BookmarkKind::kCorrect);
    w.GoToFrame(30);
    QVERIFY(WaitShown(w, 30));
    w.AddBookmark("door 2 missed", BookmarkKind::kMissedDoor);
    const QString file = dir_.filePath("bookmarks.json");
    QString error;
    QVERIFY2(w.ExportBookmarks(file, &error), qPrintable(error));
    Run ok = Lintel({"--no-gui", "check", "--bookmarks", file});
    QCOMPARE(ok.exit_code, 0);
    QVERIFY2(ok.out.contains("frame    90  \"both doors found\" (correct): as noted"),
             qPrintable(ok.out));
    QVERIFY(ok.out.contains("2 bookmarks"));
    // A configuration that finds nothing breaks the frame marked correct.
    Run bad = Lintel({"--no-gui", "check", "--bookmarks", file, "--set", "match.min_height=240",
                      "--set", "leaf.enabled=false"});
    QCOMPARE(bad.exit_code, 4);
    QVERIFY2(bad.out.contains("regressed"), qPrintable(bad.out));
  }

  void theNextStartRestoresSourceFrameAndParameters() {
    QSettings().clear();
    MainWindowOptions o;
    o.restore_settings = true;
    {
      MainWindow w(o);
      w.OpenSource("sim:junction");
      QVERIFY(WaitShown(w, 0));
      w.GoToFrame(33);
      w.SetParam("match.min_height", 90);
      QVERIFY(WaitShown(w, 33));
      QString error;
      QVERIFY2(w.SaveConfig(dir_.filePath("restore.json"), &error),
               qPrintable(error));  // clean: no prompt
      QVERIFY(w.close());
    }
    MainWindow again(o);
    QVERIFY(WaitShown(again, 33));
    QCOMPARE(again.source(), QString("sim:junction"));
    QCOMPARE(again.params().match.min_height, 90.0);
    QVERIFY(!again.isWindowModified());
  }

  void snapshotWritesAllPanesAndASidecar() {
    MainWindow w(Options());
    w.OpenSource(door_image_);
    QVERIFY(WaitShown(w, 0));
    const QString png = dir_.filePath("snap.png");
    QString error;
    QVERIFY2(w.SaveSnapshot(png, &error), qPrintable(error));
    const QImage image(png);
    QCOMPARE(image.size(), QSize(1280, 960));
    QFile side(dir_.filePath("snap.json"));
    QVERIFY(side.open(QIODevice::ReadOnly));
    const QJsonObject j = QJsonDocument::fromJson(side.readAll()).object();
    QCOMPARE(j["frame"].toInt(), 0);
    QCOMPARE(j["source"].toString(), door_image_);
    QVERIFY(j["config"].toObject()["params"].toObject().contains("match"));
    QVERIFY(!j["version"].toString().isEmpty());
  }
};

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
