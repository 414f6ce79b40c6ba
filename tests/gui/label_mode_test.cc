// The labelling mode as a user drives it, offscreen, with real mouse events on the Original
// and Doors panes of the real main window: draw, move, resize, delete, undo, near and
// visible, a candidate turned into a label, copy of the previous labelled frame, save and
// reload (JSON lines for a video, YOLO for a folder), and the metrics scoring what was saved.
// And the bench's Record button: what a live source showed, opened again as a source.
#include "app/gui/label_mode.h"

#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QtTest>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "app/gui/main_window.h"
#include "app/gui/metrics_panel.h"
#include "core/eval/eval.h"
#include "core/eval/video_labels.h"
#include "core/record/recording.h"
#include "tests/support/qt/qt_sandbox.h"
#include "tests/support/temp_dir.h"
#include "tests/support/test_scenes.h"
#include "widgets/image_view.h"

using namespace lintel;

namespace {

using lintel::test::WaitFor;

bool ShowFrame(MainWindow& w, int frame) {
  w.GoToFrame(frame);
  return WaitFor([&] { return w.shown() && w.shown()->frame == frame && w.idle(); });
}

// The widget point over frame point `f` (the inverse of ImageView::ToFrame, which is affine).
QPoint At(ImageView* pane, QPointF f) {
  const QPointF o = pane->ToFrame({0, 0}), u = pane->ToFrame({1, 1});
  return QPoint(int(std::lround((f.x() - o.x()) / (u.x() - o.x()))),
                int(std::lround((f.y() - o.y()) / (u.y() - o.y()))));
}

void Drag(ImageView* pane, QPointF from, QPointF to, Qt::KeyboardModifiers mods = {}) {
  QTest::mousePress(pane, Qt::LeftButton, mods, At(pane, from));
  QTest::mouseMove(pane, At(pane, (from + to) / 2));
  QTest::mouseMove(pane, At(pane, to));
  QTest::mouseRelease(pane, Qt::LeftButton, mods, At(pane, to));
}

QAction* Action(MainWindow& w, const QString& text) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->text() == text) return a;
  return nullptr;
}

QAction* UndoAction(MainWindow& w) {
  for (QAction* a : w.findChildren<QAction*>())
    if (a->shortcut() == QKeySequence(QKeySequence::Undo)) return a;
  return nullptr;
}

// An MJPEG video of `frames` drawn doorways, jambs at x0 + step * i and x1 + step * i.
void WriteDoorVideo(const QString& path, int frames, int x0, int x1, int step) {
  cv::VideoWriter out(path.toStdString(), cv::CAP_FFMPEG,
                      cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15, cv::Size(640, 480));
  for (int i = 0; i < frames; ++i)
    out.write(test::DrawDoor(x0 + step * i, x1 + step * i, 90, 440).frame);
}

// Video labels for WriteDoorVideo's doorways: one door a frame, where the video draws it.
void WriteDoorLabels(const QString& path, int frames, int x0, int x1, int step) {
  std::ofstream out(path.toStdString());
  for (int i = 0; i < frames; ++i)
    out << "{\"frame\": " << i << ", \"doors\": [{\"bbox\": [" << x0 + step * i << ", 90, "
        << x1 + step * i << ", 440]}]}\n";
}

// One pane pixel is a frame pixel or more; boxes land within a couple of them.
constexpr float kPx = 2.5f;

}  // namespace

class LabelModeTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  MainWindowOptions Options() {
    MainWindowOptions o;
    o.restore_settings = false;
    return o;
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    test::EnterQtSandbox(dir_);
  }

  // Saving over the labels the metrics panel scores against asks first; Cancel writes
  // nothing, Yes replaces them and keeps the old file as .bak.
  void aSaveOverTheReferenceLabelsAsksFirstAndKeepsABackup() {
    const QString video = dir_.filePath("reference.avi");
    WriteDoorVideo(video, 4, 150, 330, 20);
    const QString labels = dir_.filePath("reference.jsonl");
    WriteDoorLabels(labels, 4, 150, 330, 20);
    const std::string original = test::ReadFile(labels.toStdString());
    MainWindow w(Options());
    w.resize(1400, 900);
    w.show();
    w.OpenSource(video);
    QVERIFY(ShowFrame(w, 0));
    w.AttachMetrics(video, labels);
    QVERIFY(WaitFor([&] { return w.metrics_panel()->current() != nullptr; }, 60000));
    LabelMode* m = w.label_mode();
    QString error;
    QVERIFY2(m->Open(labels, &error), qPrintable(error));
    w.findChild<QAction*>("action-label-mode")->trigger();
    Drag(w.panes()[0], {400, 40}, {460, 300});  // a second door on frame 0
    QVERIFY(m->dirty());
    auto answer = [](QMessageBox::StandardButton b) {
      QTimer::singleShot(0, [b] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (box) box->button(b)->click();
      });
    };
    answer(QMessageBox::Cancel);
    QVERIFY(!m->Save(&error));
    QVERIFY2(error.contains("was kept as it is"), qPrintable(error));
    QCOMPARE(test::ReadFile(labels.toStdString()), original);
    QVERIFY(!QFile::exists(labels + ".bak"));
    answer(QMessageBox::Yes);
    QVERIFY2(m->Save(&error), qPrintable(error));
    QVERIFY(test::ReadFile(labels.toStdString()) != original);
    QCOMPARE(test::ReadFile((labels + ".bak").toStdString()), original);
  }

  // A labels file opened in the Labels dock is the one the metrics panel scores, as a saved
  // one is: the figures are never counted on another file than the one being edited.
  void openingLabelsInTheDockAttachesThemToTheMetrics() {
    const QString video = dir_.filePath("opened.avi");
    WriteDoorVideo(video, 4, 150, 330, 20);
    const QString labels = dir_.filePath("opened.jsonl");
    WriteDoorLabels(labels, 4, 150, 330, 20);
    MainWindow w(Options());
    w.resize(1400, 900);
    w.show();
    w.OpenSource(video);
    QVERIFY(ShowFrame(w, 0));
    QVERIFY(!w.metrics_panel()->set());
    QString error;
    QVERIFY2(w.label_mode()->OpenChosen(labels, &error), qPrintable(error));
    QVERIFY(WaitFor(
        [&] {
          const auto set = w.metrics_panel()->set();
          return set && QFileInfo(QString::fromStdString(set->labels_dir)) == QFileInfo(labels);
        },
        60000));
    QCOMPARE(int(w.metrics_panel()->set()->items.size()), 4);
  }

  void drawEditUndoSaveReloadOnAVideo() {
    const QString video = dir_.filePath("walk.avi");
    WriteDoorVideo(video, 8, 150, 330, 20);
    MainWindow w(Options());
    w.resize(1400, 900);
    w.show();
    w.OpenSource(video);
    QVERIFY(ShowFrame(w, 0));
    LabelMode* m = w.label_mode();
    QVERIFY(!m->active());
    QAction* mode = w.findChild<QAction*>("action-label-mode");
    QVERIFY(mode);
    QCOMPARE(mode->shortcut(), QKeySequence(Qt::Key_L));
    ImageView* original = w.panes()[0];
    ImageView* doors = w.panes()[3];

    // Off: a drag pans, nothing is drawn.
    Drag(original, {60, 60}, {120, 200});
    QVERIFY(m->current().doors.empty());
    QVERIFY(!m->labels().Has(0));
    Action(w, "&Fit")->trigger();

    mode->trigger();
    QVERIFY(m->active());
    // Draw: a door from (60, 40) to (120, 300), near proposed from its 261 px height.
    Drag(original, {60, 40}, {120, 300});
    QCOMPARE(int(m->current().doors.size()), 1);
    cv::Rect2f b = m->current().doors[0].box;
    QVERIFY2(std::abs(b.x - 60) < kPx && std::abs(b.y - 40) < kPx,
             "the box starts where the drag did");
    QVERIFY(std::abs(b.x + b.width - 1 - 120) < kPx && std::abs(b.y + b.height - 1 - 300) < kPx);
    QVERIFY(m->current().doors[0].near);
    QVERIFY(m->current().doors[0].full);
    QVERIFY(m->labels().Has(0));
    QVERIFY(m->dirty());
    // The keyboard undoes and redoes a label edit (Ctrl+Shift+Z was once ambiguous).
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(int(m->current().doors.size()), 0);
    QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(int(m->current().doors.size()), 1);
    // A short box is proposed as not near.
    Drag(doors, {400, 100}, {440, 200});
    QCOMPARE(int(m->current().doors.size()), 2);
    QVERIFY(!m->current().doors[1].near);
    QCOMPARE(m->selected_door(), 1);

    // Move the first by its inside, then resize it by its right edge.
    const cv::Rect2f before = m->current().doors[0].box;
    Drag(original, {90, 170}, {110, 180});
    b = m->current().doors[0].box;
    QVERIFY(std::abs(b.x - (before.x + 20)) < kPx && std::abs(b.y - (before.y + 10)) < kPx);
    QVERIFY(std::abs(b.width - before.width) < 0.01f);
    const float right = b.x + b.width;
    Drag(original, {right - 0.5, 170}, {right + 40, 170});
    QVERIFY(std::abs(m->current().doors[0].box.width - (before.width + 40)) < kPx);
    QVERIFY2(std::abs(m->current().doors[0].box.x - b.x) < 0.01f, "only the grabbed edge moves");

    // Undo (Edit > Undo, on the labels while labelling): the resize, then the move.
    QAction* undo = UndoAction(w);
    QVERIFY(undo);
    undo->trigger();
    QVERIFY(std::abs(m->current().doors[0].box.width - before.width) < 0.01f);
    undo->trigger();
    QVERIFY(std::abs(m->current().doors[0].box.x - before.x) < 0.01f);
    QCOMPARE(w.undo_stack()->count(), 0);  // the parameters' history is untouched

    // Select the small one, toggle near and visible with the keys' actions, delete, undo.
    Drag(original, {420, 150}, {420, 150});  // a click selects
    QCOMPARE(m->selected_door(), 1);
    Action(w, "Toggle near")->trigger();
    QVERIFY(m->current().doors[1].near);
    Action(w, "Toggle fully visible")->trigger();
    QVERIFY(!m->current().doors[1].full);
    Action(w, "Delete the selected box")->trigger();
    QCOMPARE(int(m->current().doors.size()), 1);
    undo->trigger();
    QCOMPARE(int(m->current().doors.size()), 2);
    QVERIFY(!m->current().doors[1].full);

    // A candidate becomes a label with one Ctrl+click on it (the Doors pane draws them).
    QVERIFY(ShowFrame(w, 3));
    QVERIFY(!w.shown()->result.doors.empty());
    const double k = w.shown()->result.working_to_frame;
    const cv::Rect2f c = w.shown()->result.doors[0].bbox;
    const cv::Rect2f want(float(c.x * k), float(c.y * k), float(c.width * k), float(c.height * k));
    QTest::mouseClick(doors, Qt::LeftButton, Qt::ControlModifier,
                      At(doors, {want.x + want.width / 2, want.y + want.height / 2}));
    QCOMPARE(int(m->current().doors.size()), 1);
    QVERIFY(std::abs(m->current().doors[0].box.x - want.x) < 0.5f);
    QVERIFY(std::abs(m->current().doors[0].box.height - want.height) < 0.5f);
    QVERIFY(m->current().doors[0].near);

    // Copy the previous labelled frame (frame 3's boxes onto frame 5); navigation.
    QVERIFY(ShowFrame(w, 5));
    Action(w, "Copy the previous labelled frame")->trigger();
    QCOMPARE(int(m->current().doors.size()), 1);
    QCOMPARE(m->current().doors[0].box, m->labels().Get(3).doors[0].box);
    QCOMPARE(*m->PreviousLabelled(), 3);
    QVERIFY(!m->NextLabelled().has_value());
    Action(w, "Previous labelled frame")->trigger();
    QVERIFY(WaitFor([&] { return w.shown() && w.shown()->frame == 3 && w.idle(); }));
    QCOMPARE(m->NextSampled(), 15);  // every 15 frames by default
    // Undo on another frame goes back to it and undoes there.
    undo->trigger();
    QVERIFY(WaitFor([&] { return w.shown() && w.shown()->frame == 5 && w.idle(); }));
    QVERIFY(!m->labels().Has(5));

    // Save: atomic JSON lines, read back by the labels reader; the metrics score them.
    const QString path = dir_.filePath("walk.labels.jsonl");
    QCOMPARE(m->path(), path);  // the default place: beside the video
    QString error;
    QVERIFY2(m->Save(&error), qPrintable(error));
    QVERIFY(!m->dirty());
    std::string why;
    const auto read = LoadVideoLabels(path.toStdString(), &why);
    QVERIFY2(read.has_value(), why.c_str());
    QCOMPARE(int(read->size()), 2);  // frames 0 and 3
    QCOMPARE((*read)[0].frame, 0);
    QCOMPARE(int((*read)[0].doors.size()), 2);
    QVERIFY(!(*read)[0].doors[1].full && (*read)[0].doors[1].near);
    QCOMPARE((*read)[1].frame, 3);
    MetricsPanel* panel = w.metrics_panel();
    QVERIFY(WaitFor(
        [&] { return panel->current() != nullptr && panel->current()->metrics.items == 2; }));
    QCOMPARE(panel->current()->metrics.doors, 2);  // the near, fully visible ones

    // Reload: a new window over the same video finds the file beside it.
    MainWindow again(Options());
    again.show();
    again.OpenSource(video);
    QVERIFY(ShowFrame(again, 0));
    QCOMPARE(again.label_mode()->labels().size(), 2);
    QCOMPARE(again.label_mode()->current().doors[0].box, m->labels().Get(0).doors[0].box);
    QVERIFY(!again.label_mode()->dirty());
  }

  void theDoorsPaneTellsFoundFromMissed() {
    const QString video = dir_.filePath("missed.avi");
    WriteDoorVideo(video, 2, 150, 330, 0);
    MainWindow w(Options());
    w.resize(1400, 900);
    w.show();
    w.OpenSource(video);
    QVERIFY(ShowFrame(w, 0));
    auto magenta = [&] {
      const QImage img = w.panes()[3]->Render(QSizeF(640, 480));
      int n = 0;
      for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
          const QColor c = img.pixelColor(x, y);
          n += c.red() > 230 && c.green() < 90 && c.blue() > 170;
        }
      return n;
    };
    QCOMPARE(magenta(), 0);
    // A door where no candidate is: missed, drawn thick magenta on the Doors pane.
    VideoFrameLabels f;
    f.doors.push_back(ProposeDoor({430, 60, 60, 300}));
    w.label_mode()->ReplaceCurrent(f, "test");
    QVERIFY(magenta() > 200);
    // Undone, the frame is unlabelled again and nothing is drawn.
    w.label_undo_stack()->undo();
    QCOMPARE(magenta(), 0);
  }

  void aBadLabelsFileLoadsNothingAndSaysWhere() {
    const QString video = dir_.filePath("bad.avi");
    WriteDoorVideo(video, 3, 150, 330, 0);
    const QString labels = dir_.filePath("bad.jsonl");
    std::ofstream(labels.toStdString())
        << "{\"frame\": 0, \"doors\": []}\n{\"frame\": 1, \"doors\": [{\"bbox\": [1, 2]}]}\n";
    MainWindow w(Options());
    w.show();
    w.OpenSource(video);
    QVERIFY(ShowFrame(w, 0));
    QString error;
    QVERIFY(!w.label_mode()->Open(labels, &error));
    QVERIFY2(error.contains("bad.jsonl:2"), qPrintable(error));
    QCOMPARE(w.label_mode()->labels().size(), 0);
  }

  void aFolderIsLabelledAsYolo() {
    QDir().mkpath(dir_.filePath("photos/images"));
    const QString images = dir_.filePath("photos/images");
    for (int i = 0; i < 2; ++i) {
      // 1280x960: the bench shows it at 640x480, the labels are in the photo's own pixels.
      cv::Mat big;
      cv::resize(test::DrawDoor(200, 400, 90, 440).frame, big, cv::Size(1280, 960));
      cv::imwrite((images + "/p" + QString::number(i) + ".png").toStdString(), big);
    }
    MainWindow w(Options());
    w.resize(1400, 900);
    w.show();
    w.OpenSource(images);
    QVERIFY(ShowFrame(w, 0));
    LabelMode* m = w.label_mode();
    QCOMPARE(m->path(), dir_.filePath("photos/labels"));
    w.SetLabelMode(true);
    Drag(w.panes()[0], {100, 50}, {200, 400});
    QCOMPARE(int(m->current().doors.size()), 1);
    const cv::Rect2f b = m->current().doors[0].box;
    QVERIFY2(std::abs(b.x - 200) < 2 * kPx && std::abs(b.y - 100) < 2 * kPx,
             "source pixels: twice the frame's");
    QString error;
    QVERIFY2(m->Save(&error), qPrintable(error));
    std::string why;
    const auto yolo = LoadYoloLabels(dir_.filePath("photos/labels/p0.txt").toStdString(),
                                     cv::Size(1280, 960), &why);
    QVERIFY2(yolo.has_value(), why.c_str());
    QCOMPARE(int(yolo->size()), 1);
    QCOMPARE((*yolo)[0].cls, 0);
    QVERIFY(std::abs((*yolo)[0].box.x - b.x) < 0.5f &&
            std::abs((*yolo)[0].box.height - b.height) < 0.5f);
    QVERIFY(
        !QFile::exists(dir_.filePath("photos/labels/p1.txt")));  // never labelled, never written
    // A distractor type YOLO has no class for is refused, naming it; nothing is lost.
    MainWindow again(Options());
    again.show();
    again.OpenSource(images);
    QVERIFY(ShowFrame(again, 0));
    QCOMPARE(int(again.label_mode()->current().doors.size()), 1);  // read back from the YOLO file
    VideoFrameLabels f = again.label_mode()->current();
    f.distractors.push_back({cv::Rect2f(10, 10, 50, 50), "bulletin_board"});
    again.label_mode()->ReplaceCurrent(f, "test");
    QVERIFY(!again.label_mode()->Save(&error));
    QVERIFY2(error.contains("bulletin_board"), qPrintable(error));
    QVERIFY(LoadYoloLabels(dir_.filePath("photos/labels/p0.txt").toStdString(), cv::Size(1280, 960),
                           &why)
                ->size() == 1);
  }

  void recordWhatIsShownAndStepItAsASource() {
    MainWindow w(Options());
    w.show();
    w.OpenSource("sim:corridor");
    QVERIFY(ShowFrame(w, 0));
    auto* button = w.findChild<QToolButton*>("record");
    QVERIFY(button);
    QCOMPARE(button->focusPolicy(), Qt::NoFocus);
    const QString path = dir_.filePath("bench.rec");
    QString error;
    QVERIFY2(w.StartRecording(path, &error), qPrintable(error));
    QVERIFY(button->isChecked());
    std::vector<cv::Mat> shown = {w.shown()->camera.image.clone()};
    for (int f : {1, 2, 3, 4}) {
      QVERIFY(ShowFrame(w, f));
      shown.push_back(w.shown()->camera.image.clone());
    }
    // A parameter change re-shows frame 4: not a new frame, not recorded again.
    w.SetParam("vertical.edge_threshold", w.params().vertical.edge_threshold + 2);
    QVERIFY(WaitFor([&] { return w.idle(); }));
    QCOMPARE(w.recorded_frames(), 5);
    QVERIFY(!test::PartialOf(path.toStdString()).empty());
    QVERIFY(!QFile::exists(path));  // only a finished recording has the name
    QVERIFY2(w.StopRecording(&error), qPrintable(error));
    QVERIFY(!button->isChecked());
    QVERIFY(QFile::exists(path));

    // Its records: five frames with the devices' state (none connected here: laser unknown).
    std::string why;
    auto reader = loop::RecordingReader::Open(path.toStdString(), &why);
    QVERIFY2(reader, why.c_str());
    QCOMPARE(QString::fromStdString(reader->header().source), QString("sim:corridor"));
    int steps = 0;
    while (auto r = reader->Next(&why)) {
      if (auto* in = std::get_if<loop::StepInput>(&*r)) {
        QVERIFY(in->frame.has_value());
        QVERIFY(!in->devices.controller_ok);
        QVERIFY(!in->devices.laser_on.has_value());
        ++steps;
      }
    }
    QVERIFY2(why.empty(), why.c_str());
    QCOMPARE(steps, 5);

    // The bench opens it as a source and steps it frame by frame, pixel for pixel.
    w.OpenSource(path);
    QVERIFY(WaitFor([&] { return w.source() == path && w.frame_count() == 5; }));
    for (int f : {3, 0, 4}) {
      QVERIFY(ShowFrame(w, f));
      QCOMPARE(cv::norm(w.shown()->camera.image, shown[size_t(f)], cv::NORM_INF), 0.0);
    }
  }
};

QTEST_MAIN(LabelModeTest)
#include "label_mode_test.moc"
