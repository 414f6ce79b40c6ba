#include "app/gui/camera_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QSocketNotifier>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include "widgets/colours.h"

namespace lintel {

using camera::ControlInfo;
using T = ControlInfo::Type;

// Reset to defaults: every control that can be written back to its driver's default.
void CameraPanel::ResetToDefaults() {
  if (!device_) return;
  for (uint32_t id : order_) {
    const Row& r = rows_[id];
    if (r.info.type != T::kButton && !r.info.read_only && !r.info.inactive && !r.info.write_only)
      device_->SetControl(id, r.info.default_value);
  }
  BuildControls(device_->QueryControls());
}

void CameraPanel::SaveIntoConfig() {
  if (auto c = CurrentChoice()) {
    emit saveRequested(*c);
    SetStatus(QString("Saved %1 and its %2 controls into the config; File > Save config writes "
                      "it to disk")
                  .arg(QString::fromStdString(c->device))
                  .arg(c->controls.size()),
              false);
  }
}

CameraPanel::CameraPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);
  auto* bar = new QHBoxLayout;
  devices_ = new QComboBox;
  devices_->setObjectName("camera-device");
  devices_->setMinimumContentsLength(30);
  auto* refresh = new QPushButton("Refresh");
  auto* open = new QPushButton("Open");
  auto* use = new QPushButton("Use as source");
  use->setToolTip("Show this camera in the panes (v4l2:DEVICE)");
  bar->addWidget(new QLabel("Camera"));
  bar->addWidget(devices_, 1);
  bar->addWidget(refresh);
  bar->addWidget(open);
  bar->addWidget(use);
  top->addLayout(bar);
  auto* actions = new QHBoxLayout;
  auto* lock = new QPushButton("Lock exposure for laser pairs");
  lock->setToolTip(
      "Automatic exposure, white balance and gain off, so a laser-on and a laser-off "
      "frame differ only by the laser");
  auto* defaults = new QPushButton("Reset to defaults");
  auto* save = new QPushButton("Save into config");
  actions->addWidget(lock);
  actions->addWidget(defaults);
  actions->addWidget(save);
  actions->addStretch();
  top->addLayout(actions);
  status_ = new QLabel;
  status_->setObjectName("camera-status");
  status_->setWordWrap(true);
  top->addWidget(status_);
  auto* scroll = new QScrollArea;
  scroll->setWidgetResizable(true);
  form_host_ = new QWidget;
  form_ = new QFormLayout(form_host_);
  scroll->setWidget(form_host_);
  top->addWidget(scroll, 1);

  connect(refresh, &QPushButton::clicked, this, &CameraPanel::RefreshDevices);
  connect(open, &QPushButton::clicked, this,
          [this] { OpenDevice(devices_->currentData().toString()); });
  connect(use, &QPushButton::clicked, this, [this] {
    if (devices_->currentData().toString().isEmpty())
      return SetStatus(
          "No camera to use: none was found (plug one in and press Refresh, or open a video or "
          "sim: "
          "scene from File)",
          true);
    emit useAsSource("v4l2:" + devices_->currentData().toString());
  });
  connect(lock, &QPushButton::clicked, this, [this] {
    if (!device_) return SetStatus("Open a camera first", true);
    QStringList lines;
    for (const auto& l : device_->LockExposure()) lines << QString::fromStdString(l);
    BuildControls(device_->QueryControls());
    SetStatus(lines.join("; "));
  });
  connect(defaults, &QPushButton::clicked, this, &CameraPanel::ResetToDefaults);
  connect(save, &QPushButton::clicked, this, &CameraPanel::SaveIntoConfig);
  watcher_ = std::make_unique<camera::CameraWatcher>();
  if (watcher_->fd() >= 0) {
    hotplug_ = new QSocketNotifier(watcher_->fd(), QSocketNotifier::Read, this);
    connect(hotplug_, &QSocketNotifier::activated, this, &CameraPanel::OnHotplug);
  }
  backstop_ = new QTimer(this);  // a node can appear before it is usable: look again
  backstop_->setInterval(1000);
  connect(backstop_, &QTimer::timeout, this, &CameraPanel::OnHotplug);
  backstop_->start();
  RefreshDevices();
}

CameraPanel::~CameraPanel() = default;

void CameraPanel::SetStatus(const QString& text, bool problem) {
  status_->setText(text);
  status_->setStyleSheet(problem ? ToneStyle(Tone::kError) : QString());
}

QString CameraPanel::status() const { return status_->text(); }

void CameraPanel::RefreshDevices() {
  const QString keep = devices_->currentData().toString();
  const QSignalBlocker b(devices_);
  devices_->clear();
  for (const auto& d : camera::ListCameras()) {
    devices_->addItem(
        QString("%1  %2 (%3, %4)")
            .arg(QString::fromStdString(d.path), QString::fromStdString(d.card),
                 QString::fromStdString(d.driver), QString::fromStdString(d.bus_info)),
        QString::fromStdString(d.path));
  }
  if (devices_->count() == 0) {
    devices_->addItem("no camera found (/dev/video*)", QString());
    if (!device_)
      SetStatus("No V4L2 capture device is plugged in; one that appears is listed here at once.");
  } else if (!device_ && status_->text().startsWith("No V4L2")) {
    SetStatus(QString("%1 camera(s) found; Open shows the controls").arg(devices_->count()));
  }
  const int i = devices_->findData(keep);
  if (i >= 0) devices_->setCurrentIndex(i);
}

bool CameraPanel::device_open() const { return device_ && device_->IsOpen(); }

bool CameraPanel::OpenDevice(const QString& path) {
  CloseDevice();
  if (path.isEmpty()) {
    SetStatus("No camera to open", true);
    return false;
  }
  auto dev = std::make_unique<camera::V4l2Camera>();
  if (!dev->OpenForControls(path.toStdString())) {
    SetStatus(QString::fromStdString(dev->error()), true);
    return false;
  }
  device_ = std::move(dev);
  remembered_bus_ = device_->info().bus_info;
  remembered_card_ = device_->info().card;
  events_ = new QSocketNotifier(device_->fd(), QSocketNotifier::Exception, this);  // POLLPRI
  connect(events_, &QSocketNotifier::activated, this, &CameraPanel::OnEvents);
  BuildControls(device_->QueryControls());
  SetStatus(QString("%1: %2 (%3, %4), %5 controls")
                .arg(path, QString::fromStdString(device_->info().card),
                     QString::fromStdString(device_->info().driver),
                     QString::fromStdString(device_->info().bus_info))
                .arg(order_.size()));
  return true;
}

void CameraPanel::CloseDevice() {
  delete events_;
  events_ = nullptr;
  device_.reset();
}

std::optional<camera::CameraChoice> CameraPanel::CurrentChoice() const {
  if (!device_) return std::nullopt;
  camera::CameraChoice c;
  c.device = remembered_bus_.empty() ? device_->path() : "bus:" + remembered_bus_;
  c.controls = device_->CurrentSettings();
  return c;
}

QWidget* CameraPanel::Editor(const QString& key) const {
  for (const auto& [id, r] : rows_)
    if (QString::fromStdString(r.info.key) == key) return r.editor;
  return nullptr;
}

// A slider beside the field for an integer control whose range an int holds; the field alone
// for a 64-bit or huge range. Returns the widget for the form's row.
QWidget* CameraPanel::IntegerEditor(const ControlInfo& info, Row* row) {
  const uint32_t id = info.id;
  // A slider needs an int range; 64-bit and huge ranges get the field alone.
  const bool fits = info.minimum >= INT32_MIN / 2 && info.maximum <= INT32_MAX / 2;
  auto* spin = new QSpinBox;
  spin->setRange(int(std::max<int64_t>(info.minimum, INT32_MIN)),
                 int(std::min<int64_t>(info.maximum, INT32_MAX)));
  spin->setSingleStep(int(info.step));
  connect(spin, &QSpinBox::valueChanged, this, [this, id](int v) { Edit(id, v); });
  row->field = spin;
  if (!fits) {
    row->editor = spin;
    return spin;
  }
  auto* slider = new QSlider(Qt::Horizontal);
  slider->setRange(int(info.minimum), int(info.maximum));
  slider->setSingleStep(int(info.step));
  slider->setPageStep(int(std::max<int64_t>(info.step, (info.maximum - info.minimum) / 10)));
  connect(slider, &QSlider::valueChanged, this, [this, id](int v) { Edit(id, v); });
  row->editor = slider;
  auto* line = new QWidget;
  auto* h = new QHBoxLayout(line);
  h->setContentsMargins(0, 0, 0, 0);
  h->addWidget(slider, 1);
  h->addWidget(spin);
  return line;
}

void CameraPanel::BuildControls(const std::vector<ControlInfo>& controls) {
  while (form_->rowCount() > 0) form_->removeRow(0);
  rows_.clear();
  order_.clear();
  for (const ControlInfo& info : controls) {
    Row row;
    row.info = info;
    const uint32_t id = info.id;
    const QString key = QString::fromStdString(info.key);
    QWidget* line = nullptr;
    switch (info.type) {
      case T::kInteger:
      case T::kInteger64:
        line = IntegerEditor(info, &row);
        break;
      case T::kBoolean: {
        auto* check = new QCheckBox;
        connect(check, &QCheckBox::toggled, this, [this, id](bool v) { Edit(id, v ? 1 : 0); });
        row.editor = line = check;
        break;
      }
      case T::kMenu:
      case T::kIntegerMenu: {
        auto* combo = new QComboBox;
        for (const auto& [index, label] : info.menu)
          combo->addItem(QString::fromStdString(label), qlonglong(index));
        connect(combo, &QComboBox::activated, this,
                [this, id, combo](int i) { Edit(id, combo->itemData(i).toLongLong()); });
        row.editor = line = combo;
        break;
      }
      case T::kButton: {
        auto* button = new QPushButton(QString::fromStdString(info.name));
        connect(button, &QPushButton::clicked, this, [this, id] { Edit(id, 1); });
        row.editor = line = button;
        break;
      }
      default:
        continue;  // strings and compound controls: nothing a user tunes on the bench
    }
    row.editor->setObjectName("camera:" + key);
    row.label = new QLabel(QString::fromStdString(info.name));
    row.label->setToolTip(QString("%1 (%2), %3..%4 step %5, default %6")
                              .arg(key, camera::TypeName(info.type))
                              .arg(info.minimum)
                              .arg(info.maximum)
                              .arg(info.step)
                              .arg(info.default_value));
    form_->addRow(row.label, line);
    rows_[id] = row;
    order_.push_back(id);
    ShowValue(rows_[id]);
    ShowFlags(rows_[id]);
  }
  if (!device_) SetStatus(QString("%1 controls, not connected to a device").arg(order_.size()));
}

void CameraPanel::ShowValue(Row& row) {
  const int64_t v = row.info.value;
  const QSignalBlocker b1(row.editor);
  if (auto* s = qobject_cast<QSlider*>(row.editor)) s->setValue(int(v));
  if (auto* s = qobject_cast<QSpinBox*>(row.editor)) s->setValue(int(v));
  if (auto* c = qobject_cast<QCheckBox*>(row.editor)) c->setChecked(v != 0);
  if (auto* c = qobject_cast<QComboBox*>(row.editor)) c->setCurrentIndex(c->findData(qlonglong(v)));
  if (row.field) {
    const QSignalBlocker b2(row.field);
    static_cast<QSpinBox*>(row.field)->setValue(int(v));
  }
}

void CameraPanel::ShowFlags(Row& row) {
  const bool usable = !row.info.inactive && !row.info.read_only && !row.info.disabled;
  row.editor->setEnabled(usable);
  if (row.field) row.field->setEnabled(usable);
  row.label->setEnabled(usable);
}

void CameraPanel::Edit(uint32_t id, int64_t value) {
  auto it = rows_.find(id);
  if (it == rows_.end()) return;
  Row& row = it->second;
  if (row.info.type != T::kButton) row.info.value = value;
  ShowValue(row);  // slider and field agree
  emit controlEdited(id, value);
  if (!device_) return;
  if (!device_->SetControl(id, value)) {
    SetStatus(QString::fromStdString(device_->error()), true);
    if (auto c = device_->Control(id)) {  // show what the device really has
      row.info = *c;
      ShowValue(row);
      ShowFlags(row);
    }
  }
}

void CameraPanel::ApplyEvent(const camera::ControlEvent& e) {
  auto it = rows_.find(e.id);
  if (it == rows_.end()) return;
  Row& row = it->second;
  if (e.value_changed) {
    row.info.value = e.value;
    ShowValue(row);
  }
  if (e.flags_changed) {
    row.info.inactive = e.inactive;
    row.info.read_only = e.read_only;
    ShowFlags(row);
  }
  if (e.range_changed) {
    row.info.minimum = e.minimum;
    row.info.maximum = e.maximum;
    row.info.step = e.step;
    const QSignalBlocker b(row.editor);
    if (auto* s = qobject_cast<QSlider*>(row.editor)) s->setRange(int(e.minimum), int(e.maximum));
    if (row.field) static_cast<QSpinBox*>(row.field)->setRange(int(e.minimum), int(e.maximum));
  }
}

void CameraPanel::OnEvents() {
  if (!device_) return;
  for (const auto& e : device_->ReadEvents()) ApplyEvent(e);
}

void CameraPanel::OnHotplug() {
  if (!watcher_) return;
  const auto change = watcher_->Poll(0);
  if (change.empty()) return;
  RefreshDevices();
  if (device_) {
    for (const auto& p : change.removed) {
      if (p != device_->path()) continue;
      CloseDevice();
      for (uint32_t id : order_) rows_[id].editor->setEnabled(false);
      SetStatus(QString::fromStdString(p) +
                    ": the camera was disconnected; it is reopened when it returns",
                true);
    }
  } else if (!remembered_bus_.empty()) {
    for (const auto& d : camera::ListCameras()) {
      if (d.bus_info == remembered_bus_ && d.card == remembered_card_) {
        OpenDevice(QString::fromStdString(d.path));
        SetStatus(status() + " (reconnected)");
        break;
      }
    }
  }
}

}  // namespace lintel
