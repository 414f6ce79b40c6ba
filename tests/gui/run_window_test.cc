// Run mode on the offscreen platform: the runner started from the window and followed live
// over its recording, and a finished recording stepped through, with the same decisions the
// runner logged.
#include "app/gui/run_window.h"

#include <QFile>
#include <QProcess>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>
#include <nlohmann/json.hpp>

using namespace lintel;

class RunWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void FollowsTheRunnerLive() {
    RunWindow w;
    w.SetRunner(LINTEL_BINARY_PATH);
    QSignalSpy finished(&w, &RunWindow::liveFinished);
    QString error;
    QVERIFY2(w.StartLive("cabinet", 4, &error), qPrintable(error));
    QVERIFY(finished.wait(30000));
    QCOMPARE(finished.at(0).at(0).toInt(), 0);
    QTRY_VERIFY(w.steps().size() > 40);  // 4 s at 15 fps, read as it was written
    QVERIFY(w.decisions() > 0);
    w.ShowStep(int(w.steps().size()) - 1);
    QVERIFY(!w.state_text().isEmpty());
    // The end says what happened, and the temporary recording can be kept.
    QVERIFY2(w.summary_text().contains("verifications") && w.summary_text().contains("laser duty"),
             qPrintable(w.summary_text()));
    QVERIFY2(w.summary_text().contains("Run finished") &&
                 w.summary_text().contains("The recording is temporary"),
             qPrintable(w.summary_text()));
    QTemporaryDir keep;
    QString saved_error;
    QVERIFY2(w.SaveRecording(keep.filePath("kept.rec"), &saved_error), qPrintable(saved_error));
    // Once kept, the summary no longer calls it temporary.
    QVERIFY2(!w.summary_text().contains("temporary") &&
                 w.summary_text().contains(keep.filePath("kept.rec")),
             qPrintable(w.summary_text()));
    RunWindow again;
    QVERIFY2(again.OpenRecording(keep.filePath("kept.rec"), &saved_error), qPrintable(saved_error));
    QCOMPARE(again.steps().size(), w.steps().size());
  }

  // With speech on, the live run speaks as the chair would (loop --speech with the bench's
  // voice), and what it said is in the recording and beside the decisions.
  void SpeaksAsTheChairWouldWithSpeechOn() {
    RunWindow w;
    w.SetRunner(LINTEL_BINARY_PATH);
    NotifyParams n;
    n.speech = true;
    n.rate_wpm = 300;
    w.SetNotify(n);
    const QStringList args = w.LiveArguments("corridor", 3);
    QVERIFY(args.contains("--speech"));
    QVERIFY(args.contains("notify.rate_wpm=300"));
    QSignalSpy finished(&w, &RunWindow::liveFinished);
    QString error;
    QVERIFY2(w.StartLive("corridor", 3, &error), qPrintable(error));
    QVERIFY(finished.wait(30000));
    QCOMPARE(finished.at(0).at(0).toInt(), 0);
    int said = 0;
    for (const RunStep& s : w.steps())
      for (const auto& sp : s.speech)
        said += sp.what == "begun" && sp.text.rfind("doorway ", 0) == 0;
    QVERIFY(said >= 1);
    w.ShowStep(int(w.steps().size()) - 1);
    QVERIFY2(w.decision_lines().join("\n").contains("speech  said \"doorway"),
             qPrintable(w.decision_lines().join("\n")));
    QVERIFY2(w.summary_text().contains("spoke"), qPrintable(w.summary_text()));
  }

  // A run the user stopped says so: it did not run its course.
  void AStoppedRunSaysItWasStopped() {
    RunWindow w;
    w.SetRunner(LINTEL_BINARY_PATH);
    QSignalSpy finished(&w, &RunWindow::liveFinished);
    QString error;
    QVERIFY2(w.StartLive("cabinet", 0, &error), qPrintable(error));  // 0: until stopped
    QTRY_VERIFY_WITH_TIMEOUT(w.steps().size() > 5, 30000);           // running, its recording read
    w.StopLive();
    QVERIFY(finished.wait(30000));
    QVERIFY2(w.summary_text().contains("Run stopped") && !w.summary_text().contains("finished"),
             qPrintable(w.summary_text()));
  }

  void TheTemporaryRecordingGoesWithTheWindow() {
    QString dir;
    {
      RunWindow w;
      w.SetRunner(LINTEL_BINARY_PATH);
      QSignalSpy finished(&w, &RunWindow::liveFinished);
      QString error;
      QVERIFY2(w.StartLive("cabinet", 1, &error), qPrintable(error));
      QVERIFY(finished.wait(30000));
      dir = w.temp_dir();
      QVERIFY(QFile::exists(dir + "/live.rec"));
    }
    QVERIFY(!QDir(dir).exists());
  }

  void SteppingThroughARecordingShowsTheRunnersDecisions() {
    QTemporaryDir dir;
    const QString rec = dir.filePath("s.rec"), log = dir.filePath("s.jsonl");
    QProcess p;
    p.start(LINTEL_BINARY_PATH, {"--no-gui", "loop", "--source", "sim:corridor", "--duration", "6",
                                 "--record", rec, "--log", log});
    QVERIFY(p.waitForFinished(60000));
    QCOMPARE(p.exitCode(), 0);
    int logged = 0;
    QFile f(log);
    QVERIFY(f.open(QIODevice::ReadOnly));
    while (!f.atEnd()) {
      const auto j = nlohmann::json::parse(f.readLine().toStdString());
      const std::string e = j["event"];
      logged += e == "state" || e == "verify" || e == "announce" || e == "fault" || e == "skip" ||
                e == "aimed";
    }
    RunWindow w;
    QString error;
    QVERIFY2(w.OpenRecording(rec, &error), qPrintable(error));
    QVERIFY(w.steps().size() > 60);
    QCOMPARE(w.decisions(), logged);
    // Each verification's step carries its laser measurement for the range pane.
    int verified_steps = 0;
    for (const auto& s : w.steps()) verified_steps += s.laser.has_value();
    QVERIFY(verified_steps > 0);
    w.ShowStep(10);
    QCOMPARE(w.shown(), 10);
  }
};

QTEST_MAIN(RunWindowTest)
#include "run_window_test.moc"
