#include "app/gui/devices_window.h"

#include <QApplication>
#include <QCoreApplication>
#include <QDir>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QShortcut>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "app/gui/camera_panel.h"
#include "app/gui/controller_panel.h"
#include "app/gui/glove_editor.h"
#include "app/gui/packet_console.h"
#include "app/gui/port_picker.h"
#include "app/gui/screen_fit.h"
#include "app/gui/speech_panel.h"
#include "core/sim/device_server.h"
#include "core/sim/scene_json.h"

namespace lintel {

void EscapeStop(DeviceHub* hub) {
  // An open drop-down or menu takes its Esc: it closes, and nothing is stopped (the user was
  // dismissing it). Anywhere else Esc is the emergency stop.
  if (QWidget* popup = QApplication::activePopupWidget()) {
    popup->close();
    return;
  }
  hub->EmergencyStop();
}

DevicesWindow::DevicesWindow(QWidget* parent) : QWidget(parent, Qt::Window) {
  setWindowTitle("Lintel devices");
  setObjectName("devices-window");
  hub_ = std::make_unique<DeviceHub>(devices_.safety);
  auto* top = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  auto* sim = new QPushButton("Start simulated devices");
  sim->setObjectName("start-sim-devices");
  sim->setToolTip(
      "The simulated controller and glove on pseudo-terminals, seeing the synthetic corridor");
  sim_label_ = new QLabel;
  // Two pty paths and two links make a long line: wrapped, it never widens the window past a
  // 1024 px screen.
  sim_label_->setWordWrap(true);
  sim_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  bar->addWidget(sim);
  bar->addWidget(sim_label_, 1);
  top->addLayout(bar);
  tabs_ = new QTabWidget;
  controller_ = new ControllerPanel(hub_.get());
  glove_ = new GloveEditor(hub_.get());
  camera_ = new CameraPanel;
  console_ = new PacketConsole(hub_.get());
  tabs_->addTab(controller_, "Controller");
  tabs_->addTab(glove_, "Glove");
  speech_ = new SpeechPanel;
  tabs_->addTab(speech_, "Speech");
  tabs_->addTab(camera_, "Camera");
  tabs_->addTab(console_, "Packets");
  top->addWidget(tabs_, 1);
  FitToScreen(this, {1000, 720});

  // Esc anywhere in the application: laser off, servos hold, glove stops.
  auto* stop = new QShortcut(QKeySequence(Qt::Key_Escape), this);
  stop->setContext(Qt::ApplicationShortcut);
  connect(stop, &QShortcut::activated, hub_.get(), [hub = hub_.get()] { EscapeStop(hub); });

  connect(sim, &QPushButton::clicked, this, [this, sim] {
    if (sim_) {
      StopSimulatedDevices();
      return;
    }
    QString error;
    if (!StartSimulatedDevices("corridor", &error)) sim_label_->setText(error);
  });
  connect(this, &DevicesWindow::simulatedDevicesStarted, sim,
          [sim] { sim->setText("Stop simulated devices"); });
  connect(this, &DevicesWindow::simulatedDevicesStopped, sim,
          [sim] { sim->setText("Start simulated devices"); });
  connect(controller_->port_picker(), &PortPicker::connectRequested, this,
          [this](const devices::PortChoice& c) {
            hub_->ConnectController(c);
            devices_.controller = c;
            emit devicesChanged(devices_);
          });
  connect(controller_->port_picker(), &PortPicker::disconnectRequested, hub_.get(),
          &DeviceHub::DisconnectController);
  connect(glove_->port_picker(), &PortPicker::connectRequested, this,
          [this](const devices::PortChoice& c) {
            hub_->ConnectGlove(c);
            devices_.glove = c;
            emit devicesChanged(devices_);
          });
  connect(glove_->port_picker(), &PortPicker::disconnectRequested, hub_.get(),
          &DeviceHub::DisconnectGlove);
  connect(glove_, &GloveEditor::patternsChanged, this, &DevicesWindow::glovePatternsChanged);
  connect(camera_, &CameraPanel::useAsSource, this, &DevicesWindow::useAsSource);
  connect(camera_, &CameraPanel::saveRequested, this, [this](const camera::CameraChoice& c) {
    camera::CameraChoice merged = devices_.camera.value_or(camera::CameraChoice{});
    merged.device = c.device;
    merged.controls = c.controls;
    devices_.camera = merged;
    emit devicesChanged(devices_);
  });
  // Panels repaint at a display rate; the hub itself ticks at 100 Hz.
  refresh_ = new QTimer(this);
  refresh_->setInterval(50);
  connect(refresh_, &QTimer::timeout, this, &DevicesWindow::Refresh);
  refresh_->start();
}

DevicesWindow::~DevicesWindow() {
  hub_.reset();  // laser off over the link before the simulator goes
  const QString dir = simulated_dir();
  sim_.reset();
  if (!dir.isEmpty()) QDir(dir).removeRecursively();  // its link.bin is ours, made at start
}

void DevicesWindow::SetConfig(const Config& config, bool connect_now) {
  devices_ = config.devices;
  hub_->SetLimits(config.devices.safety);
  glove_->SetUserPatterns(config.glove_patterns);
  if (devices_.controller) {
    controller_->port_picker()->SetChoice(*devices_.controller);
    if (connect_now) hub_->ConnectController(*devices_.controller);
  }
  if (devices_.glove) {
    glove_->port_picker()->SetChoice(*devices_.glove);
    if (connect_now) hub_->ConnectGlove(*devices_.glove);
  }
}

void DevicesWindow::ShowTab(const QString& name) {
  const QStringList names = {"controller", "glove", "speech", "camera", "packets"};
  const int i = int(names.indexOf(name.toLower()));
  if (i >= 0) tabs_->setCurrentIndex(i);
}

QString DevicesWindow::simulated_dir() const {
  return sim_ ? QString::fromStdString(sim_->link_dir()) : QString();
}

void DevicesWindow::StopSimulatedDevices() {
  if (!sim_) return;
  // The links go first (the laser off while the controller can still hear it), then the ptys.
  hub_->DisconnectController();
  hub_->DisconnectGlove();
  hub_->SetExtraPorts({});
  const QString dir = simulated_dir();
  sim_.reset();
  if (!dir.isEmpty()) QDir(dir).removeRecursively();
  controller_->port_picker()->Refresh();
  glove_->port_picker()->Refresh();
  sim_label_->setText("Simulated devices stopped");
  emit simulatedDevicesStopped();
}

bool DevicesWindow::StartSimulatedDevices(const QString& scene, QString* error) {
  if (sim_) return true;
  std::string e;
  const sim::SceneLoad world = sim::ResolveScene(scene.toStdString());
  if (!world.scene) {
    *error = QString::fromStdString(world.errors.empty() ? "no such scene" : world.errors.front());
    return false;
  }
  const QString dir = QDir::temp().filePath(
      QString("lintel-sim-devices-%1").arg(QCoreApplication::applicationPid()));
  QDir(dir).removeRecursively();
  sim::DeviceServerOptions options;
  options.dir = dir.toStdString();
  options.scene = *world.scene;
  sim_ = sim::DeviceServer::Start(options, &e);
  if (!sim_) {
    *error = "simulated devices: " + QString::fromStdString(e);
    return false;
  }
  const QString ctl = QString::fromStdString(sim_->controller_path());
  const QString glv = QString::fromStdString(sim_->glove_path());
  hub_->SetExtraPorts({ctl, glv});
  controller_->port_picker()->Refresh();
  glove_->port_picker()->Refresh();
  controller_->port_picker()->SetChoice({ctl.toStdString(), 115200});
  glove_->port_picker()->SetChoice({glv.toStdString(), 115200});
  hub_->ConnectController({ctl.toStdString(), 115200});
  hub_->ConnectGlove({glv.toStdString(), 115200});
  sim_label_->setText(QString("Simulated controller %1 (%2), glove %3 (%4), scene %5")
                          .arg(ctl, QString::fromStdString(sim_->controller_pty()), glv,
                               QString::fromStdString(sim_->glove_pty()), scene));
  emit simulatedDevicesStarted(dir);
  return true;
}

void DevicesWindow::Refresh() {
  controller_->Refresh();
  console_->Collect();
}

}  // namespace lintel
