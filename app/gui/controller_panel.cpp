#include "app/gui/controller_panel.h"

#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>
#include <QVBoxLayout>

#include "app/gui/port_picker.h"
#include "app/gui/stop_banner.h"
#include "widgets/colours.h"
#include "widgets/icons.h"
#include "widgets/sonar_ring.h"

namespace lintel {

using protocol::PacketType;

QString HexBytes(const protocol::Packet& p) {
  QString s;
  for (uint8_t b : protocol::Encode(p)) s += QString("%1 ").arg(b, 2, 16, QChar('0')).toUpper();
  return s.trimmed();
}

ControllerPanel::ControllerPanel(DeviceHub* hub, QWidget* parent) : QWidget(parent), hub_(hub) {
  auto* top = new QVBoxLayout(this);
  // The latched stop is shown here too: this window covers the bench's own banner.
  QPushButton* reset = nullptr;
  stopped_ = MakeStopBanner("devices-stop-banner", "devices-stop-reset",
                            "<b>STOPPED</b>: emergency stop latched. Laser off, servos held; "
                            "commands are refused until Reset.",
                            &reset);
  connect(reset, &QPushButton::clicked, hub_, &DeviceHub::ResetStop);
  stopped_->setVisible(hub_->stopped());
  connect(hub_, &DeviceHub::stoppedChanged, this, [this](bool stopped) {
    stopped_->setVisible(stopped);
    if (!stopped) ShowRefusal({});
    Refresh();
  });
  top->addWidget(stopped_);
  refused_ = new QLabel;
  refused_->setObjectName("refused");
  refused_->setWordWrap(true);
  refused_->setStyleSheet("color: " + ToneColour(Tone::kError).name() + ";");
  refused_->hide();
  top->addWidget(refused_);
  auto* link = new QGroupBox("Main controller");
  auto* link_layout = new QVBoxLayout(link);
  picker_ = new PortPicker(hub, true);
  link_layout->addWidget(picker_);
  top->addWidget(link);

  auto* middle = new QHBoxLayout;
  auto* servos = new QGroupBox("Pan / tilt / laser");
  auto* sv = new QVBoxLayout(servos);
  sv->addWidget(MakeAxis("Pan", true, &pan_));
  sv->addWidget(MakeAxis("Tilt", false, &tilt_));

  sv->addLayout(BuildLaserRow());
  sv->addWidget(BuildStopButton());
  sv->addStretch();
  middle->addWidget(servos, 3);

  middle->addWidget(BuildSensors(), 2);
  top->addLayout(middle, 1);
  Refresh();
}

// The laser's switch, its on-time against the limit, its state and the bytes sent.
QGridLayout* ControllerPanel::BuildLaserRow() {
  auto* laser_row = new QGridLayout;
  laser_ = new QPushButton(ThemeIcon("lintel-laser"), "Laser on");
  laser_->setObjectName("laser");
  laser_->setCheckable(true);
  // Never keyboard focus: Space (play/pause elsewhere) or Enter must not command the laser;
  // only a deliberate click does (issue 17).
  laser_->setFocusPolicy(Qt::NoFocus);
  laser_->setAutoDefault(false);
  laser_->setToolTip("The laser switches itself off after the configured maximum on-time");
  laser_time_ = new QProgressBar;
  laser_time_->setObjectName("laser-time");
  laser_time_->setTextVisible(true);
  laser_state_ = new QLabel;
  laser_bytes_ = new QLabel;
  laser_bytes_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  laser_row->addWidget(new QLabel("Laser"), 0, 0);
  laser_row->addWidget(laser_, 0, 1);
  laser_row->addWidget(laser_time_, 0, 2);
  laser_row->addWidget(laser_state_, 1, 1, 1, 2);
  laser_row->addWidget(laser_bytes_, 2, 1, 1, 2);
  laser_row->setColumnStretch(2, 1);
  connect(laser_, &QPushButton::toggled, this, [this](bool on) {
    devices::Controller& c = hub_->controller();
    if (on != c.laser_commanded()) c.SetLaser(on, hub_->now_s());
    ShowRefusal(on && !c.laser_commanded()
                    ? "Laser not switched on: " + QString::fromStdString(c.last_error())
                    : QString());
    Refresh();
  });

  return laser_row;
}

QPushButton* ControllerPanel::BuildStopButton() {
  auto* stop = new QPushButton(ThemeIcon("process-stop"), "EMERGENCY STOP  (Esc)");
  stop->setObjectName("emergency-stop");
  stop->setMinimumHeight(44);
  stop->setStyleSheet("QPushButton { background: " + ToneColour(Tone::kError).name() +
                      "; color: white; font-weight: bold; }");
  stop->setToolTip("Laser off, servos hold where they are, glove stops");
  connect(stop, &QPushButton::clicked, hub_, &DeviceHub::EmergencyStop);
  return stop;
}

// The sonar ring, the gyro's and accelerometer's readings and the link's counts.
QGroupBox* ControllerPanel::BuildSensors() {
  auto* sensors = new QGroupBox("Sonars and inertial sensors");
  auto* sn = new QVBoxLayout(sensors);
  ring_ = new SonarRing;
  sn->addWidget(ring_, 1);
  gyro_ = new QLabel;
  gyro_->setObjectName("gyro");
  accel_ = new QLabel;
  accel_->setObjectName("accel");
  counts_ = new QLabel;
  counts_->setObjectName("link-counts");
  // The long status lines wrap: the panel's width is set by its controls, not by a sentence
  // (the devices window fits a 1024 px screen with room for a wider font).
  counts_->setWordWrap(true);
  sn->addWidget(gyro_);
  sn->addWidget(accel_);
  sn->addWidget(counts_);
  return sensors;
}

QWidget* ControllerPanel::MakeAxis(const QString& name, bool pan, Axis* axis) {
  auto* w = new QWidget;
  auto* g = new QGridLayout(w);
  g->setContentsMargins(0, 0, 0, 0);
  const auto& l = hub_->limits();
  const int lo = pan ? l.pan_min : l.tilt_min, hi = pan ? l.pan_max : l.tilt_max;
  const int centre = pan ? protocol::kPanCentre : protocol::kTiltCentre;
  axis->slider = new QSlider(Qt::Horizontal);
  axis->slider->setObjectName(pan ? "pan" : "tilt");
  axis->slider->setFocusPolicy(Qt::NoFocus);  // arrow keys meant for playback move no servo
  axis->slider->setRange(lo, hi);
  axis->slider->setValue(centre);
  // Pan grows to the left (180 ahead): the slider runs the same way as the chair sees it.
  if (pan) axis->slider->setInvertedAppearance(true);
  axis->spin = new QSpinBox;
  axis->spin->setObjectName(pan ? "pan-spin" : "tilt-spin");
  axis->spin->setRange(lo, hi);
  axis->spin->setValue(centre);
  axis->commanded = centre;
  axis->spin->setSuffix(" deg");
  axis->reported = new QLabel;
  axis->reported->setWordWrap(true);
  axis->bytes = new QLabel;
  axis->bytes->setTextInteractionFlags(Qt::TextSelectableByMouse);
  g->addWidget(new QLabel(name), 0, 0);
  g->addWidget(axis->slider, 0, 1, 1, 5);
  g->addWidget(axis->spin, 0, 6);
  const QString minus = pan ? "right" : "down", plus = pan ? "left" : "up";
  int col = 1;
  for (int d : {-10, -1, 1, 10}) {
    auto* b = new QToolButton;
    b->setText(QString("%1 %2").arg(d > 0 ? plus : minus).arg(std::abs(d)));
    b->setObjectName(QString("%1-nudge%2").arg(pan ? "pan" : "tilt").arg(d));
    b->setAutoRepeat(true);
    b->setFocusPolicy(Qt::NoFocus);  // a device command: a click, never a key
    connect(b, &QToolButton::clicked, this, [this, pan, d] { Nudge(pan, d); });
    g->addWidget(b, 1, col++);
  }
  auto* centre_b = new QToolButton;
  centre_b->setText(pan ? "ahead" : "level");
  centre_b->setFocusPolicy(Qt::NoFocus);
  connect(centre_b, &QToolButton::clicked, this, [this, pan, centre] { Command(pan, centre); });
  g->addWidget(centre_b, 1, col);
  g->addWidget(axis->reported, 2, 1, 1, 6);
  g->addWidget(axis->bytes, 3, 1, 1, 6);
  g->setColumnStretch(1, 1);
  connect(axis->slider, &QSlider::valueChanged, this, [this, pan](int v) { Command(pan, v); });
  connect(axis->spin, &QSpinBox::valueChanged, this, [this, pan](int v) { Command(pan, v); });
  return w;
}

void ControllerPanel::Command(bool pan, int degrees) {
  Axis& a = pan ? pan_ : tilt_;
  // A refused command (the stop latched) leaves the controls at what was last sent, and says
  // why: the display never shows a position that no packet asked for.
  const bool refused = hub_->stopped();
  if (!refused) {
    // The controller clamps and rate-limits; a dragged slider sends its latest value only.
    if (pan)
      hub_->controller().SetPan(degrees);
    else
      hub_->controller().SetTilt(degrees);
    a.commanded = degrees;
  }
  {
    const QSignalBlocker b1(a.slider), b2(a.spin);
    a.slider->setValue(a.commanded);
    a.spin->setValue(a.commanded);
  }
  ShowRefusal(refused ? QString("%1 %2 deg not sent: %3")
                            .arg(pan ? "Pan" : "Tilt")
                            .arg(degrees)
                            .arg(QString::fromStdString(
                                "emergency stop latched: the servos are held until Reset"))
                      : QString());
}

void ControllerPanel::ShowRefusal(const QString& why) {
  refused_->setText(why);
  refused_->setVisible(!why.isEmpty());
}

void ControllerPanel::Nudge(bool pan, int delta) {
  Axis& a = pan ? pan_ : tilt_;
  Command(pan, a.spin->value() + delta);
}

void ControllerPanel::Refresh() {
  devices::Controller& c = hub_->controller();
  const auto& s = c.state();
  const bool up = c.link_ok();
  auto axis_text = [&](Axis& a, std::optional<int> reported, PacketType type,
                       const char* unit_note) {
    a.reported->setText(
        QString("commanded %1 deg, controller reports %2%3")
            .arg(a.spin->value())
            .arg(reported ? QString::number(*reported) + " deg" : QString("nothing yet"))
            .arg(unit_note));
    const auto sent = c.last_sent(type);
    a.bytes->setText(sent ? "last sent  " + HexBytes(*sent) + "   " +
                                QString::fromStdString(protocol::Describe(*sent))
                          : QString("nothing sent yet"));
  };
  axis_text(pan_, s.pan, PacketType::kPanFixed, "  (180 ahead, larger is left)");
  axis_text(tilt_, s.tilt, PacketType::kTiltFixed, "  (90 level, larger is up)");

  const double max_on = c.limits().laser_max_on_s;
  const double left = c.laser_remaining_s(hub_->now_s());
  {
    const QSignalBlocker b(laser_);
    laser_->setChecked(c.laser_commanded());
    laser_->setText(c.laser_commanded() ? "Laser off" : "Laser on");
  }
  // The controller refuses laser-on until it has confirmed its lease (its own watchdog), so
  // the button waits for that too; switching off is always allowed.
  laser_->setEnabled(c.laser_commanded() || (up && c.lease_confirmed()));
  laser_->setToolTip(up && !c.lease_confirmed()
                         ? "Waiting for the controller to confirm its laser lease"
                         : "The laser switches itself off after the configured maximum on-time");
  laser_time_->setRange(0, int(max_on * 1000));
  laser_time_->setValue(int(left * 1000));
  laser_time_->setFormat(
      c.laser_commanded() ? QString("%1 s left of %2 s").arg(left, 0, 'f', 1).arg(max_on, 0, 'f', 1)
                          : QString("off (at most %1 s on)").arg(max_on, 0, 'f', 1));
  laser_state_->setText(QString("controller reports: %1")
                            .arg(!s.laser   ? "nothing yet"
                                 : *s.laser ? "ON"
                                            : "off"));
  const auto sent = c.last_sent(PacketType::kLaser);
  laser_bytes_->setText(sent ? "last sent  " + HexBytes(*sent) + "   " +
                                   QString::fromStdString(protocol::Describe(*sent))
                             : QString("nothing sent yet"));
  pan_.slider->setEnabled(up);
  tilt_.slider->setEnabled(up);

  ring_->SetRanges(s.sonar_cm);
  gyro_->setText(s.gyro_deg_s
                     ? QString("Gyroscope (yaw rate): %1 deg/s").arg(*s.gyro_deg_s, 0, 'f', 2)
                     : QString("Gyroscope: no reading"));
  accel_->setText(
      s.accel_mm_s2
          ? QString("Accelerometer (forward): %1 m/s²").arg(*s.accel_mm_s2 / 1000.0, 0, 'f', 3)
          : QString("Accelerometer: no reading"));
  counts_->setText(QString("%1 packets received, %2 bytes of line noise skipped, %3 bad packets")
                       .arg(s.packets)
                       .arg(s.garbage_bytes)
                       .arg(s.bad_packets));
}

}  // namespace lintel
