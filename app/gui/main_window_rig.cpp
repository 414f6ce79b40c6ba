// The main window's rig: laser pairs mode and the calibration page's camera.
#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QMouseEvent>
#include <QStatusBar>
#include <QToolBar>
#include <QToolButton>
#include <cmath>

#include "app/devices/device_hub.h"
#include "app/gui/calibration_page.h"
#include "app/gui/devices_window.h"
#include "app/gui/main_window.h"
#include "app/gui/rig_pairs.h"
#include "core/record/recording.h"
#include "core/sim/calibration_target.h"
#include "core/sim/device_server.h"
#include "core/sim/scene_json.h"
#include "core/sources/sim_source.h"
#include "widgets/image_view.h"

namespace lintel {

namespace {

// While the Calibration page is marking, a drag across the Original pane sets the target's
// columns (frame pixels); the pane does not pan meanwhile.
class ColumnMarker : public QObject {
 public:
  ColumnMarker(ImageView* pane, CalibrationPage* page) : QObject(pane), pane_(pane), page_(page) {
    pane->installEventFilter(this);
  }

 protected:
  bool eventFilter(QObject*, QEvent* event) override {
    const QEvent::Type t = event->type();
    if (!page_->marking() || (t != QEvent::MouseButtonPress && t != QEvent::MouseMove &&
                              t != QEvent::MouseButtonRelease))
      return false;
    auto* e = static_cast<QMouseEvent*>(event);
    const double x = std::clamp(pane_->ToFrame(e->position()).x(), 0.0, 639.0);
    if (t == QEvent::MouseButtonPress) {
      if (e->button() != Qt::LeftButton) return false;
      start_ = x;
      dragging_ = true;
      return true;
    }
    if (!dragging_) return false;
    page_->SetTargetColumns(
        ColumnSpan{int(std::lround(std::min(start_, x))), int(std::lround(std::max(start_, x)))});
    if (t == QEvent::MouseButtonRelease) {
      dragging_ = false;
      page_->SetMarking(false);
    }
    return true;
  }

 private:
  ImageView* pane_;
  CalibrationPage* page_;
  double start_ = 0;
  bool dragging_ = false;
};

}  // namespace

void MainWindow::BuildRig() {
  DeviceHub* hub = devices_window_->hub();
  rig_pairs_ = new RigPairs(hub, this);
  pairs_action_ = new QAction("Laser &pairs", this);
  pairs_action_->setObjectName("action-laser-pairs");
  pairs_action_->setCheckable(true);
  pairs_action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
  pairs_action_->setShortcutContext(Qt::WindowShortcut);
  pairs_action_->setToolTip(
      "Laser-off / laser-on pairs from the camera and controller, analysed live (Ctrl+Shift+P; Esc "
      "stops)");
  connect(pairs_action_, &QAction::triggered, this, [this](bool on) {
    QString error;
    if (!SetLaserPairs(on, &error) && on) ShowError("Laser pairs: " + error);
  });
  auto* bar = addToolBar("Rig");
  bar->setObjectName("toolbar-rig");
  bar->addAction(pairs_action_);
  // A device command never takes the keyboard: Space stays play/pause.
  if (QWidget* button = bar->widgetForAction(pairs_action_)) button->setFocusPolicy(Qt::NoFocus);
  pairs_status_ = new QLabel(this);
  pairs_status_->setObjectName("pairs-status");
  statusBar()->addPermanentWidget(pairs_status_);
  connect(rig_pairs_, &RigPairs::pairTaken, this,
          [this](std::shared_ptr<const loop::LaserPair> pair) {
            if (!pairs_action_->isChecked()) return;  // a calibration capture's
            RecordPair(*pair);
            rig_.last_pair = std::move(pair);
            pairs_status_->setText(pairs_status());
            Request();
          });
  connect(rig_pairs_, &RigPairs::failed, this, [this](const QString& why) {
    if (!pairs_action_->isChecked()) return;
    pairs_action_->setChecked(false);
    pairs_status_->setText(pairs_status());
    ShowError("Laser pairs ended: " + why);
    ReturnCamera();
  });

  calibration_page_->SetLoopParams(doc_.config.detector.loop);
  new ColumnMarker(panes_[0], calibration_page_);
  calibration_page_->SetRig(hub, rig_pairs_, [this](double distance_m, QString* error) {
    return RigCamera(distance_m, error);
  });
  connect(calibration_page_, &CalibrationPage::captureDone, this, [this] {
    // The simulated sonars see the bench's scene again, and a released camera goes back.
    if (sim::DeviceServer* server = devices_window_->simulated_server())
      if (opened_.source.startsWith("sim:"))
        if (auto scene = sim::ResolveScene(opened_.source.mid(4).toStdString()).scene)
          server->SetScene(*scene);
    ReturnCamera();
  });
}

void MainWindow::RecordPair(const loop::LaserPair& pair) {
  if (!recording_.writer) return;
  DeviceHub* hub = devices_window_->hub();
  const devices::ControllerState& c = hub->controller().state();
  // As the pair was taken (its own clock): the off frame with the laser reported off, the
  // report of it on settle_ms before the on frame's exposure, the on frame, the laser off again.
  // A recording calibrates from these (`calibrate --capture --source FILE.rec`).
  const double settle_s = doc_.config.detector.loop.settle_ms / 1000;
  auto step = [&](double t, std::optional<bool> laser, const loop::CameraFrame* f) {
    loop::StepInput in;
    in.now_s = t;
    if (f) in.frame = loop::CameraFrame{f->time_s, recording_.frames++, f->image.clone()};
    in.devices.controller_ok = true;
    in.devices.glove_ok = hub->glove_link().status == LinkStatus::kConnected;
    in.devices.laser_on = laser;
    in.devices.pan = c.pan.value_or(180);
    in.devices.last_report_s = t;
    recording_.writer->Step(in);
  };
  step(pair.off.time_s, false, &pair.off);
  step(pair.on.time_s - settle_s, true, nullptr);
  step(pair.on.time_s, true, &pair.on);
  step(pair.on.time_s + 1e-3, false, nullptr);
  record_button_->setText(QString("Stop (%1)").arg(recording_.frames));
}

bool MainWindow::laser_pairs() const {
  return rig_pairs_ && rig_pairs_->active() && pairs_action_->isChecked();
}

QString MainWindow::pairs_status() const {
  if (!rig_pairs_ || rig_pairs_->pairs_taken() == 0)
    return laser_pairs() ? "Laser pairs: waiting for the first" : "";
  return QString("Laser pairs%1: %2 taken, %3 pairs/s, duty %4% (limit %5%)")
      .arg(laser_pairs() ? "" : " (off; the last is held)")
      .arg(rig_pairs_->pairs_taken())
      .arg(rig_pairs_->pair_rate_hz(), 0, 'f', 1)
      .arg(100 * rig_pairs_->duty(), 0, 'f', 0)
      .arg(100 * doc_.config.detector.loop.laser_duty_max, 0, 'f', 0);
}

std::unique_ptr<FrameSource> MainWindow::RigCamera(std::optional<double> target_m, QString* error) {
  std::string e;
  if (opened_.source.startsWith("sim:")) {
    sim::DeviceServer* server = devices_window_->simulated_server();
    if (options_.sim.sim_link.empty() || !server) {
      *error = "a sim: camera needs the simulated devices (Devices > Start simulated devices)";
      return nullptr;
    }
    std::unique_ptr<SimSource> camera;
    if (target_m) {
      // The typed distance places the synthetic target, for the camera and the sonars alike.
      const sim::Scene target = sim::CalibrationTargetScene(*target_m);
      server->SetScene(target);
      camera = std::make_unique<SimSource>(target, options_.sim);
    } else {
      camera = OpenSimSource(opened_.source.toStdString(), options_.sim, &e);
    }
    if (!camera || !camera->AttachLink(options_.sim.sim_link, &e)) {
      *error = QString::fromStdString(e);
      return nullptr;
    }
    return camera;
  }
  if (!opened_.source.startsWith("v4l2:")) {
    *error =
        "the source is a file; laser pairs need a camera: open v4l2:/dev/videoN, or a sim: scene "
        "with the "
        "simulated devices";
    return nullptr;
  }
  // The camera is the worker's: it lets it go, and gets it back when the rig is done.
  worker_->Close();
  rig_.camera_released = true;
  SourceOptions options = options_.sim;
  if (doc_.config.devices.camera) options.camera = *doc_.config.devices.camera;
  options.camera.lock_exposure = true;  // two frames that differ only by the laser
  auto camera = OpenFrameSource(opened_.source.toStdString(), &e, options);
  if (!camera) {
    *error = QString::fromStdString(e);
    ReturnCamera();
  }
  return camera;
}

void MainWindow::ReturnCamera() {
  if (!rig_.camera_released) return;
  rig_.camera_released = false;
  worker_->Open(opened_.source.toStdString(), options_.sim);
}

bool MainWindow::SetLaserPairs(bool on, QString* error) {
  QString e;
  if (!on) {
    const bool was = rig_pairs_->active();
    rig_pairs_->Stop();  // laser off
    pairs_action_->setChecked(false);
    pairs_status_->setText(pairs_status());
    if (was) ReturnCamera();
    return true;
  }
  if (calibration_page_->capturing()) {
    if (error) *error = "a calibration capture is taking pairs";
    pairs_action_->setChecked(false);
    return false;
  }
  if (label_mode_ && label_action_->isChecked()) SetLabelMode(false);
  SetPlaying(false);
  std::unique_ptr<FrameSource> camera = RigCamera(std::nullopt, &e);
  if (camera && !rig_pairs_->Start(std::move(camera), 0,
                                   loop::PairTakerOptions::FromLoop(doc_.config.detector.loop), &e))
    ReturnCamera();
  const bool ok = rig_pairs_->active();
  pairs_action_->setChecked(ok);
  if (!ok && error) *error = e;
  if (ok) ClearError();
  pairs_status_->setText(pairs_status());
  return ok;
}

}  // namespace lintel
