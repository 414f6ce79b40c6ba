// The device panels as a user drives them, on the offscreen platform, connected over real
// pseudo-terminals to the simulated controller and glove; the camera panel generated from
// the control list vivid really reports (captured in the VM test).
#include "app/gui/devices_window.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QSortFilterProxyModel>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>

#include "app/gui/camera_panel.h"
#include "app/gui/controller_panel.h"
#include "app/gui/glove_editor.h"
#include "app/gui/main_window.h"
#include "app/gui/packet_console.h"
#include "app/gui/port_picker.h"
#include "app/gui/speech_panel.h"
#include "core/camera/controls_json.h"
#include "core/sim/device_server.h"
#include "widgets/glove_grid.h"

using namespace lintel;

namespace {

std::vector<camera::ControlInfo> VividControls() {
  QFile f(QString(LINTEL_FIXTURES_DIR) + "/vivid_controls.json");
  if (!f.open(QIODevice::ReadOnly)) return {};
  std::string error;
  return camera::ControlsFromJson(f.readAll().toStdString(), &error);
}

const camera::ControlInfo* Find(const std::vector<camera::ControlInfo>& cs,
                                const std::string& key) {
  for (const auto& c : cs)
    if (c.key == key) return &c;
  return nullptr;
}

}  // namespace

class DevicesWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void init() {
    window_ = std::make_unique<DevicesWindow>();
    QString error;
    QVERIFY2(window_->StartSimulatedDevices("corridor", &error), qPrintable(error));
    QTRY_COMPARE(window_->hub()->controller_link().status, LinkStatus::kConnected);
    QTRY_COMPARE(window_->hub()->glove_link().status, LinkStatus::kConnected);
  }
  void cleanup() { window_.reset(); }

  void ThePanSliderMovesTheSimulatedServoAndShowsTheBytesSent() {
    auto* pan = window_->findChild<QSlider*>("pan");
    QVERIFY(pan);
    pan->setValue(200);  // as a drag ends
    QTRY_COMPARE(window_->hub()->controller().state().pan, std::optional<int>(200));
    auto shows_bytes = [&] {
      for (auto* l : window_->controller_panel()->findChildren<QLabel*>())
        if (l->text().contains("last sent  81 01 00 C8")) return true;  // pan fixed, 200 deg
      return false;
    };
    QTRY_VERIFY(shows_bytes());
    // A nudge is relative to what was commanded, clamped to the configured limit.
    auto* left10 = window_->findChild<QToolButton*>("pan-nudge10");
    QVERIFY(left10);
    for (int i = 0; i < 10; ++i) left10->click();
    QTRY_COMPARE(window_->hub()->controller().state().pan, std::optional<int>(270));
  }

  void TheLaserButtonShowsItsTimeAndTheInterlockTurnsItOff() {
    Config c;
    c.devices.safety.laser_max_on_s = 0.5;
    window_->SetConfig(c, false);
    // Limits take effect on the next connect: reconnect to the simulated controller.
    window_->hub()->ConnectController(
        {window_->simulated_dir().toStdString() + "/controller", 115200});
    QTRY_COMPARE(window_->hub()->controller_link().status, LinkStatus::kConnected);
    auto* laser = window_->findChild<QPushButton*>("laser");
    auto* time = window_->findChild<QProgressBar*>("laser-time");
    QVERIFY(laser && time);
    QTRY_VERIFY(laser->isEnabled());  // enabled once the panel sees the link up
    laser->click();
    QVERIFY(window_->hub()->controller().laser_commanded());
    QTRY_VERIFY(time->value() > 0 && time->format().contains("s left of 0.5 s"));
    // Nobody presses it again: the interlock turns the laser off and the button follows.
    QTRY_VERIFY(!window_->hub()->controller().laser_commanded());
    QTRY_VERIFY(!laser->isChecked());
    QTRY_COMPARE(window_->hub()->controller().state().laser, std::optional<bool>(false));
  }

  // Space (play/pause in the bench) and Enter, pressed with any widget of the devices window
  // focused, never command the laser: the laser button cannot take focus at all.
  void SpaceAndEnterNeverCommandTheLaserFromAnyFocusedWidget() {
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    auto* laser = window_->findChild<QPushButton*>("laser");
    QVERIFY(laser);
    QTRY_VERIFY(laser->isEnabled());
    QCOMPARE(laser->focusPolicy(), Qt::NoFocus);
    // A deliberate click still commands it.
    laser->click();
    QVERIFY(window_->hub()->controller().laser_commanded());
    laser->click();
    QVERIFY(!window_->hub()->controller().laser_commanded());
    const uint64_t before = window_->hub()->controller().log_serial();
    auto laser_on_sent = [&] {
      const auto& log = window_->hub()->controller().log();
      const uint64_t fresh =
          std::min<uint64_t>(window_->hub()->controller().log_serial() - before, log.size());
      for (size_t i = log.size() - fresh; i < log.size(); ++i)
        if (log[i].sent && log[i].packet == protocol::Laser(true)) return true;
      return false;
    };
    int tried = 0;
    for (QWidget* w : window_->findChildren<QWidget*>()) {
      if (w->focusPolicy() == Qt::NoFocus || !w->isVisible() || !w->isEnabled()) continue;
      w->setFocus(Qt::OtherFocusReason);
      if (QApplication::focusWidget() != w) continue;
      ++tried;
      QTest::keyClick(w, Qt::Key_Space);
      QTest::keyClick(w, Qt::Key_Return);
      QVERIFY2(!window_->hub()->controller().laser_commanded(),
               qPrintable(w->objectName() + " " + w->metaObject()->className()));
    }
    QVERIFY(tried > 3);
    QVERIFY(!laser_on_sent());
  }

  void TheStartButtonBecomesStopAndStops() {
    auto* button = window_->findChild<QPushButton*>("start-sim-devices");
    QVERIFY(button);
    QCOMPARE(button->text(), QString("Stop simulated devices"));  // started by init()
    button->click();
    QVERIFY(!window_->simulated_devices_running());
    QCOMPARE(button->text(), QString("Start simulated devices"));
    QVERIFY(window_->hub()->controller_link().status != LinkStatus::kConnected);
    QVERIFY(!window_->hub()->controller().laser_commanded());
    button->click();
    QVERIFY(window_->simulated_devices_running());
    QCOMPARE(button->text(), QString("Stop simulated devices"));
    QTRY_COMPARE(window_->hub()->controller_link().status, LinkStatus::kConnected);
  }

  void EscapeIsTheEmergencyStop() {
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    window_->hub()->controller().SetLaser(true, window_->hub()->now_s());
    QTRY_COMPARE(window_->hub()->controller().state().laser, std::optional<bool>(true));
    QTest::keyClick(window_.get(), Qt::Key_Escape);
    QVERIFY(!window_->hub()->controller().laser_commanded());
    // Latched: the laser refuses until Reset, then obeys again.
    window_->hub()->controller().SetLaser(true, window_->hub()->now_s());
    QVERIFY(!window_->hub()->controller().laser_commanded());
    QVERIFY(window_->hub()->stopped());
    window_->hub()->ResetStop();
    window_->hub()->controller().SetLaser(true, window_->hub()->now_s());
    QVERIFY(window_->hub()->controller().laser_commanded());
    window_->hub()->controller().SetLaser(false, window_->hub()->now_s());
    QTRY_COMPARE(window_->hub()->controller().state().laser, std::optional<bool>(false));
  }

  // The devices window shows a latched stop itself, and a refused command says why and
  // leaves the controls at what was sent (the bench's banner is behind this window).
  void TheLatchedStopIsShownAndARefusedCommandSaysWhy() {
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    auto* banner = window_->findChild<QWidget*>("devices-stop-banner");
    auto* refused = window_->findChild<QLabel*>("refused");
    auto* left1 = window_->findChild<QToolButton*>("pan-nudge1");
    auto* laser = window_->findChild<QPushButton*>("laser");
    QVERIFY(banner && refused && left1 && laser);
    QVERIFY(!banner->isVisible());
    QTRY_VERIFY(laser->isEnabled());
    window_->hub()->EmergencyStop();
    QTRY_VERIFY(banner->isVisible());
    const uint64_t sent_before = window_->hub()->controller().log_serial();
    auto* spin = window_->findChild<QSpinBox*>("pan-spin");
    QVERIFY(spin);
    const int shown = spin->value();
    left1->click();
    QVERIFY(refused->isVisible());
    QVERIFY2(refused->text().contains("not sent: emergency stop latched"),
             qPrintable(refused->text()));
    QCOMPARE(spin->value(), shown);  // not the 1 deg more that was refused
    laser->click();
    QVERIFY2(refused->text().contains("Laser not switched on: emergency stop"),
             qPrintable(refused->text()));
    QVERIFY(!window_->hub()->controller().laser_commanded());
    const auto& log = window_->hub()->controller().log();
    const uint64_t fresh =
        std::min<uint64_t>(window_->hub()->controller().log_serial() - sent_before, log.size());
    for (size_t i = log.size() - fresh; i < log.size(); ++i)
      QVERIFY(!log[i].sent || log[i].packet.type != uint8_t(protocol::PacketType::kPanFixed));
    auto* reset = window_->findChild<QPushButton*>("devices-stop-reset");
    QVERIFY(reset);
    reset->click();
    QTRY_VERIFY(!banner->isVisible());
    QVERIFY(!refused->isVisible());
    QVERIFY(!window_->hub()->stopped());
  }

  // Esc that closes an open drop-down only closes it; Esc on the window is the stop.
  void EscapeClosingADropDownDoesNotStop() {
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    auto* combo = new QComboBox(window_.get());  // any drop-down of the window
    combo->addItems({"115200", "57600"});
    combo->show();
    combo->showPopup();
    QTRY_VERIFY(QApplication::activePopupWidget() != nullptr);
    QTest::keyClick(QApplication::activePopupWidget(), Qt::Key_Escape);
    QTRY_VERIFY(QApplication::activePopupWidget() == nullptr);
    QVERIFY(!window_->hub()->stopped());
    QTest::keyClick(window_.get(), Qt::Key_Escape);
    QVERIFY(window_->hub()->stopped());
    window_->hub()->ResetStop();
  }

  void ThePacketConsoleFiltersPausesAndSaves() {
    PacketConsole* console = window_->console();
    QTRY_VERIFY(console->model()->rowCount() > 30);
    console->SetFilter("Sonar 3");
    QVERIFY(console->filtered()->rowCount() > 0);
    for (int i = 0; i < console->filtered()->rowCount(); ++i)
      QVERIFY(console->filtered()->index(i, 4).data().toString().startsWith("Sonar 3"));
    console->SetPaused(true);
    const int rows = console->model()->rowCount();
    window_->hub()->controller().SetTilt(95);
    QTRY_VERIFY(window_->hub()->controller().state().tilt == std::optional<int>(95));
    QCOMPARE(console->model()->rowCount(), rows);  // paused: nothing added...
    console->SetPaused(false);
    QTRY_VERIFY(console->model()->rowCount() > rows);  // ...and it carries on
    QTemporaryDir dir;
    const QString path = dir.filePath("packets.tsv");
    QString error;
    QVERIFY2(console->Save(path, &error), qPrintable(error));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QStringList lines = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
    QCOMPARE(lines.front(), QString("time_s\tlink\tdirection\tbytes\tmeaning"));
    QCOMPARE(lines.size() - 1, console->filtered()->rowCount());
    QVERIFY(lines[1].contains("\t81 09 "));
  }

  void TheGloveEditorEditsPreviewsAndSendsAPattern() {
    GloveEditor* editor = window_->glove_editor();
    QSignalSpy changed(editor, &GloveEditor::patternsChanged);
    QVERIFY(editor->Select("direction right"));
    QVERIFY(!editor->editable());  // built-ins are read-only
    const QString mine = editor->Duplicate();
    QVERIFY(editor->editable());
    QCOMPARE(editor->selected_name(), mine);
    editor->SetFrame(1);
    editor->SetTactor(4, 0);
    editor->SetTactor(0, 128);
    editor->SetRepeats(3);
    QVERIFY(changed.count() >= 3);
    const devices::GlovePatterns saved = changed.last().at(0).value<devices::GlovePatterns>();
    QCOMPARE(saved.at(mine.toStdString()).frames[1].intensity[0], uint8_t(128));
    QCOMPARE(saved.at(mine.toStdString()).repeats, 3);
    // The preview plays it frame by frame, as the glove will.
    editor->StartPreview();
    QCOMPARE(editor->preview_intensities(), editor->pattern().frames[0].intensity);
    QTRY_COMPARE(editor->preview_intensities(), editor->pattern().frames[1].intensity);
    QString error;
    QVERIFY2(editor->Send(&error), qPrintable(error));
    QTRY_VERIFY(window_->hub()->glove().last_ack_frames().has_value());
    QCOMPARE(*window_->hub()->glove().last_ack_frames(), int(editor->pattern().frames.size()));
  }

  void TheCameraPanelIsGeneratedFromVividsControls() {
    const auto controls = VividControls();
    QVERIFY2(controls.size() > 50, "tests/fixtures/vivid_controls.json");
    CameraPanel* panel = window_->camera_panel();
    panel->BuildControls(controls);
    QVERIFY(qobject_cast<QSlider*>(panel->Editor("brightness")));
    QVERIFY(qobject_cast<QCheckBox*>(panel->Editor("gain_automatic")));
    auto* pattern = qobject_cast<QComboBox*>(panel->Editor("test_pattern"));
    QVERIFY(pattern);
    QCOMPARE(pattern->count(), int(Find(controls, "test_pattern")->menu.size()));
    QVERIFY(qobject_cast<QPushButton*>(panel->Editor("disconnect")));
    QVERIFY(qobject_cast<QSpinBox*>(panel->Editor("integer_32_bits")));  // too wide for a slider
    QVERIFY(!panel->Editor("string"));  // strings are not bench controls
    // Gain under auto gain is greyed, as the driver flags it; read-only is disabled.
    QVERIFY(!panel->Editor("gain")->isEnabled());
    QVERIFY(!panel->Editor("read_only_integer_32_bits")->isEnabled());
    // The driver's events keep it in sync: auto gain off makes gain active.
    const uint32_t gain = Find(controls, "gain")->id;
    panel->ApplyEvent({.id = gain, .flags_changed = true, .inactive = false});
    QVERIFY(panel->Editor("gain")->isEnabled());
    panel->ApplyEvent(
        {.id = Find(controls, "brightness")->id, .value_changed = true, .value = 200});
    QCOMPARE(qobject_cast<QSlider*>(panel->Editor("brightness"))->value(), 200);
    // A user's edit goes out with its control id.
    QSignalSpy edited(panel, &CameraPanel::controlEdited);
    qobject_cast<QSlider*>(panel->Editor("contrast"))->setValue(77);
    QCOMPARE(edited.count(), 1);
    QCOMPARE(edited.at(0).at(0).toUInt(), Find(controls, "contrast")->id);
    QCOMPARE(edited.at(0).at(1).toLongLong(), 77);
    if (qEnvironmentVariableIsSet("LINTEL_SCREENSHOT_DIR")) {
      window_->ShowTab("camera");
      window_->show();
      QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
      window_->grab().save(qEnvironmentVariable("LINTEL_SCREENSHOT_DIR") +
                           "/gui-devices-camera.png");
    }
  }

  // The simulated devices' folder (its link.bin, the ptys' links) goes with them: stopped,
  // and with the window that started them.
  void TheSimulatedDevicesLeaveNothingInTheTemporaryFolder() {
    QString dir;
    {
      MainWindowOptions options;
      options.restore_settings = false;
      MainWindow w(options);
      DevicesWindow* d = w.devices_window();
      QString error;
      QVERIFY2(d->StartSimulatedDevices("corridor", &error), qPrintable(error));
      dir = d->simulated_dir();
      QVERIFY(QFile::exists(dir + "/link.bin"));
      d->StopSimulatedDevices();
      QVERIFY(!QDir(dir).exists());
      QVERIFY2(d->StartSimulatedDevices("corridor", &error), qPrintable(error));
      QVERIFY(QFile::exists(d->simulated_dir() + "/link.bin"));
    }
    QVERIFY(!QDir(dir).exists());
  }

  // The Speech tab: its controls are the notify.* parameters (one undo step each, exported with
  // the config), and Say speaks the phrase with that voice, as the runner would.
  void TheSpeechTabSetsTheNotifyParametersAndSays() {
    MainWindowOptions options;
    options.restore_settings = false;
    MainWindow w(options);
    SpeechPanel* panel = w.devices_window()->speech_panel();
    auto* on = panel->findChild<QCheckBox*>("speech-on");
    QVERIFY(on && !on->isChecked());
    on->click();
    QVERIFY(w.config().detector.notify.speech);
    w.undo_stack()->undo();
    QVERIFY(!w.config().detector.notify.speech);
    QVERIFY(!on->isChecked());  // the panel follows the parameter, whoever changed it
    w.SetParam("notify.rate_wpm", 300);
    panel->phrase_box()->setText("doorway ahead, one metre");
    QVERIFY(panel->findChild<QPushButton*>("speech-say")->isEnabled());
    QTest::mouseClick(panel->findChild<QPushButton*>("speech-say"), Qt::LeftButton);
    QTRY_VERIFY2_WITH_TIMEOUT(panel->status().startsWith("Said"), qPrintable(panel->status()),
                              10000);
    const speech::Clip* clip = panel->last_clip();
    QVERIFY(clip);
    QCOMPARE(QString::fromStdString(clip->text), QString("doorway ahead, one metre"));
    double sum = 0;
    for (const int16_t x : clip->samples) sum += double(x) * x;
    QVERIFY(clip->samples.size() > 2205 && std::sqrt(sum / double(clip->samples.size())) > 500);
    // 300 wpm: four words take about a second, not the two they take at 150.
    QVERIFY2(clip->seconds() < 1.6, qPrintable(QString::number(clip->seconds())));
  }

  void ChosenPortsAndPatternsGoIntoTheExportedConfig() {
    MainWindowOptions options;
    options.restore_settings = false;
    MainWindow w(options);
    DevicesWindow* d = w.devices_window();
    QString error;
    QVERIFY(d->StartSimulatedDevices("corridor", &error));
    d->glove_editor()->Select("doorway verified");
    const QString mine = d->glove_editor()->Duplicate();
    QTemporaryDir dir;
    const QString path = dir.filePath("chair.json");
    QVERIFY2(w.SaveConfig(path, &error), qPrintable(error));
    const ConfigLoad load = LoadConfigFile(path.toStdString(), Config{});
    QVERIFY(load.config);
    QVERIFY(load.config->glove_patterns.count(mine.toStdString()));
    // The simulated ports were connected through the picker's choice.
    d->controller_panel()->port_picker()->SetChoice(
        {d->simulated_dir().toStdString() + "/controller", 57600});
    emit d->controller_panel()->port_picker()->disconnectRequested();
    QTRY_COMPARE(d->hub()->controller_link().status, LinkStatus::kOff);
    emit d->controller_panel()->port_picker()->connectRequested(
        d->controller_panel()->port_picker()->choice());
    QVERIFY2(w.SaveConfig(path, &error), qPrintable(error));
    const ConfigLoad again = LoadConfigFile(path.toStdString(), Config{});
    QVERIFY(again.config && again.config->devices.controller);
    QCOMPARE(again.config->devices.controller->baud, 57600);
    QVERIFY(again.config->devices.controller->port.ends_with("/controller"));
  }

 private:
  std::unique_ptr<DevicesWindow> window_;
};

Q_DECLARE_METATYPE(lintel::devices::GlovePatterns)

QTEST_MAIN(DevicesWindowTest)
#include "devices_window_test.moc"
