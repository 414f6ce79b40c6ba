// The real rig path on the bench, over ptys: the simulated controller driven through the
// DeviceHub and the synthetic camera linked to it. Calibration captured from laser pairs (not
// rendered by the page), and the laser pairs mode with the sliders acting on the last pair.
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/devices/device_hub.h"
#include "app/gui/calibration_page.h"
#include "app/gui/devices_window.h"
#include "app/gui/main_window.h"
#include "app/gui/rig_pairs.h"
#include "core/detect/pipeline.h"
#include "core/detect/result_json.h"
#include "core/laser/laser_frame.h"
#include "core/rig/recorded_pairs.h"
#include "core/sim/device_server.h"
#include "core/simlab/sim_capture.h"
#include "core/sources/camera_frame.h"
#include "core/sources/sim_source.h"
#include "tests/support/qt/qt_sandbox.h"

using namespace lintel;

namespace {

bool AllOff(const sim::DeviceServer& s) {
  for (const auto& [on, off] : s.LaserSpans())
    if (off < on) return false;
  return !s.Rig().laser_on;
}

}  // namespace

class RigTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> w_;
  sim::DeviceServer* server_ = nullptr;

  // The bench on sim:corridor with the simulated devices started and connected.
  void OpenBench() {
    MainWindowOptions o;
    o.restore_settings = false;
    w_ = std::make_unique<MainWindow>(o);
    w_->show();
    w_->OpenSource("sim:corridor");
    QTRY_VERIFY_WITH_TIMEOUT(w_->shown() != nullptr, 20000);
    QString error;
    QVERIFY2(w_->devices_window()->StartSimulatedDevices("corridor", &error), qPrintable(error));
    QTRY_COMPARE_WITH_TIMEOUT(w_->devices_window()->hub()->controller_link().status,
                              LinkStatus::kConnected, 10000);
    QTRY_VERIFY_WITH_TIMEOUT(w_->devices_window()->hub()->controller().state().laser.has_value(),
                             5000);
    server_ = w_->devices_window()->simulated_server();
    QVERIFY(server_);
  }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    test::EnterQtSandbox(dir_);
  }
  void cleanup() {
    w_.reset();
    server_ = nullptr;
  }

  void CalibrationCapturedFromLaserPairsFitsTheTrueCamera() {
    OpenBench();
    CalibrationPage* page = w_->calibration_page();
    QVERIFY(page->rig_connected());
    page->findChild<QSpinBox*>("calibration-pairs")->setValue(3);
    QSignalSpy done(page, &CalibrationPage::captureDone);
    size_t spans = 0;
    for (double d : kSimCalibrationDistances) {
      QVERIFY2(page->Capture(d), qPrintable(page->message()));
      QVERIFY(page->capturing());  // through the rig, not rendered at once
      QVERIFY(done.wait(30000));
      QVERIFY2(done.takeFirst().at(0).toBool(), qPrintable(page->message()));
      QVERIFY2(page->message().contains("median of 3 laser pairs"), qPrintable(page->message()));
      // The simulated laser lit once per pair, and is off between samples (its own state).
      QTRY_VERIFY_WITH_TIMEOUT(AllOff(*server_), 2000);
      QCOMPARE(server_->LaserSpans().size(), spans + 3);
      spans = server_->LaserSpans().size();
      // The typed distance placed the target for the sonars too: no warning.
      QVERIFY2(!page->message().contains("Warning"), qPrintable(page->message()));
    }
    QCOMPARE(page->samples().size(), std::size(kSimCalibrationDistances));
    QSignalSpy fitted(page, &CalibrationPage::fitted);
    page->Fit();
    QVERIFY(fitted.wait(30000));
    QVERIFY(page->report() && page->report()->accepted);
    const LaserModel truth = SimTrueModel();
    const LaserModel& m = page->report()->calibration.model;
    QVERIFY2(std::abs(m.fy - truth.fy) < 0.005 * truth.fy, qPrintable(QString::number(m.fy)));
    QVERIFY2(std::abs(m.cy - truth.cy) < 2.0, qPrintable(QString::number(m.cy)));

    // The samples file with its frames, as `calibrate --samples` reads it.
    const QString path = dir_.filePath("bench-samples.json");
    QString error;
    QVERIFY2(page->SaveSamples(path, &error), qPrintable(error));
    QProcess fit;
    fit.start(LINTEL_BINARY_PATH, {"--no-gui", "calibrate", "--samples", path});
    QVERIFY(fit.waitForFinished(60000));
    QCOMPARE(fit.exitCode(), 0);
    const auto file = nlohmann::json::parse(std::ifstream(path.toStdString()));
    QVERIFY(QFile::exists(dir_.filePath(
        QString::fromStdString(file["samples"][0]["pairs"][0]["on"].get<std::string>()))));

    // A laser driver that never answers: no sample, a message, the laser off.
    server_->SetLaserDead(true);
    QVERIFY(page->Capture(1.4));
    QVERIFY(done.wait(30000));
    QVERIFY(!done.takeFirst().at(0).toBool());
    QVERIFY2(page->message().contains("did not confirm the laser on"), qPrintable(page->message()));
    QCOMPARE(page->samples().size(), std::size(kSimCalibrationDistances));
    QVERIFY(!w_->devices_window()->hub()->controller().laser_commanded());
  }

  // A pan left from driving the unit by hand: the capture refuses and says what to do; centred,
  // it captures.
  void CaptureRefusesAUnitNotFacingAheadAndLevel() {
    OpenBench();
    CalibrationPage* page = w_->calibration_page();
    page->findChild<QSpinBox*>("calibration-pairs")->setValue(1);
    devices::Controller& c = w_->devices_window()->hub()->controller();
    c.SetPan(202);
    QTRY_COMPARE_WITH_TIMEOUT(c.state().pan, std::optional<int>(202), 10000);
    QVERIFY(!page->Capture(1.4));
    QVERIFY2(page->message().contains("is at pan 202") && page->message().contains("Centre"),
             qPrintable(page->message()));
    QVERIFY(!page->capturing());
    c.SetPan(180);
    QTRY_COMPARE_WITH_TIMEOUT(c.state().pan, std::optional<int>(180), 10000);
    QSignalSpy done(page, &CalibrationPage::captureDone);
    QVERIFY2(page->Capture(1.4), qPrintable(page->message()));
    QVERIFY(done.wait(30000));
    QVERIFY2(done.takeFirst().at(0).toBool(), qPrintable(page->message()));
  }

  // The synthetic camera follows the simulated pan/tilt: a frame shown while panned is never
  // served again once the unit is back ahead, so the bench then shows what the exported
  // command (the runner, no devices, unit ahead) computes for that frame.
  void AFrameAfterAPanBackIsTheUnpannedFrame() {
    OpenBench();
    devices::Controller& c = w_->devices_window()->hub()->controller();
    auto show = [&](int frame) {
      w_->GoToFrame(frame);
      return QTest::qWaitFor(
          [&] {
            return w_->shown() && w_->shown()->frame == frame && w_->shown()->read.index == frame;
          },
          20000);
    };
    // What the runner computes for frame 120: a fresh sim:corridor, no link, the bench's params.
    std::string error;
    auto fresh = OpenSimSource("sim:corridor", {}, &error);
    QVERIFY2(fresh, error.c_str());
    QVERIFY(fresh->Seek(120));
    const FrameRead ahead = fresh->Read();
    QCOMPARE(ahead.status, FrameRead::Status::kFrame);
    const auto runner = DoorBoxesInSource(
        DetectDoorways(ToCameraFrame(ahead.image, FrameFit::kFit).image, w_->params()), {});

    c.SetPan(202);
    QTRY_COMPARE_WITH_TIMEOUT(c.state().pan, std::optional<int>(202), 10000);
    QVERIFY(show(119));
    QVERIFY(show(120));
    QVERIFY2(cv::norm(w_->shown()->read.image, ahead.image, cv::NORM_INF) > 0,
             "panned 22 degrees, frame 120 looks the same as ahead");
    c.SetPan(180);
    QTRY_COMPARE_WITH_TIMEOUT(c.state().pan, std::optional<int>(180), 10000);
    QVERIFY(show(121));
    QVERIFY(show(120));
    QCOMPARE(cv::norm(w_->shown()->read.image, ahead.image, cv::NORM_INF), 0.0);
    const auto bench = DoorBoxesInSource(w_->shown()->result, {});
    QCOMPARE(bench.size(), runner.size());
    for (size_t i = 0; i < bench.size(); ++i) QCOMPARE(bench[i], runner[i]);
  }

  void LaserPairsModeShowsPairsAndTheSlidersActOnTheLastOne() {
    OpenBench();
    QString error;
    const QString rec = dir_.filePath("pairs.rec");
    QVERIFY2(w_->StartRecording(rec, &error), qPrintable(error));
    QVERIFY2(w_->SetLaserPairs(true, &error), qPrintable(error));
    QTRY_VERIFY_WITH_TIMEOUT(w_->shown() && w_->shown()->pair_serial > 0 && w_->shown()->laser,
                             20000);
    QVERIFY(w_->pairs_status().contains("pairs/s"));
    // Esc ends the mode with the laser off (the simulated laser's own state).
    w_->activateWindow();
    QTest::keyClick(w_.get(), Qt::Key_Escape);
    QTRY_VERIFY_WITH_TIMEOUT(!w_->laser_pairs(), 2000);
    QTRY_VERIFY_WITH_TIMEOUT(AllOff(*server_), 2000);
    QVERIFY(w_->error_text().contains("emergency stop"));
    QTRY_VERIFY_WITH_TIMEOUT(w_->idle(), 10000);
    const int serial = w_->shown()->pair_serial;
    const int taken = w_->rig_pairs()->pairs_taken();
    const size_t spans = server_->LaserSpans().size();
    const int found = w_->shown()->laser->stripe.found();
    QVERIFY2(found > 100, qPrintable(QString::number(found)));
    // A stripe slider re-analyses the held pair: no new exposure, the laser stays off.
    w_->SetParam("stripe.min_peak", 250);
    QTRY_VERIFY_WITH_TIMEOUT(w_->idle() && w_->shown()->params.stripe.min_peak == 250, 10000);
    QCOMPARE(w_->shown()->pair_serial, serial);
    QVERIFY(w_->shown()->laser->stripe.found() < found / 2);
    QCOMPARE(w_->rig_pairs()->pairs_taken(), taken);
    QCOMPARE(server_->LaserSpans().size(), spans);
    // The recording holds every pair, as a calibration would find them again.
    QVERIFY2(w_->StopRecording(&error), qPrintable(error));
    std::string e;
    auto reader = loop::RecordingReader::Open(rec.toStdString(), &e);
    QVERIFY2(reader, e.c_str());
    const auto pairs = loop::RecordedPairs(*reader, w_->params().loop.settle_ms, 1.0, &e);
    QVERIFY2(e.empty(), e.c_str());
    QCOMPARE(int(pairs.size()), taken);
    QVERIFY(cv::norm(pairs.back().on.image, pairs.back().off.image, cv::NORM_L1) > 1000);
    // Latched: the mode refuses to start until the stop is reset.
    QVERIFY(!w_->SetLaserPairs(true, &error));
    QVERIFY2(error.contains("Reset"), qPrintable(error));
    QVERIFY(AllOff(*server_));
  }
};

QTEST_MAIN(RigTest)
#include "rig_test.moc"
