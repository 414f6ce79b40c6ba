// The camera's controls, generated from what the driver reports (VIDIOC_QUERY_EXT_CTRL):
// integer - slider and field, boolean - checkbox, menu - combo, button - button; inactive
// controls greyed (gain under auto gain), read-only ones disabled. Kept in sync with the
// device through V4L2_EVENT_CTRL on a controls-only handle, so it works beside the handle
// that streams. Notices the camera leaving and returning (inotify on /dev).
#pragma once

#include <QWidget>
#include <map>
#include <memory>

#include "core/camera/v4l2_camera.h"
#include "core/config/devices_config.h"

class QComboBox;
class QFormLayout;
class QLabel;
class QSocketNotifier;
class QTimer;

namespace lintel {

class CameraPanel : public QWidget {
  Q_OBJECT
 public:
  explicit CameraPanel(QWidget* parent = nullptr);
  ~CameraPanel() override;

  void RefreshDevices();
  bool OpenDevice(const QString& path);  // controls-only handle
  void CloseDevice();
  bool device_open() const;

  // The generated form; public so that it is tested without a device.
  void BuildControls(const std::vector<camera::ControlInfo>& controls);
  void ApplyEvent(const camera::ControlEvent& e);
  QWidget* Editor(const QString& key) const;  // the slider, checkbox, combo or button
  QString status() const;
  // The settings to save: the device (by bus address) and every settable control.
  std::optional<camera::CameraChoice> CurrentChoice() const;

 signals:
  void controlEdited(quint32 id, qint64 value);  // the user moved a control
  void useAsSource(const QString& spec);
  void saveRequested(const camera::CameraChoice& choice);

 private:
  void ResetToDefaults();
  void SaveIntoConfig();
  struct Row {
    camera::ControlInfo info;
    QWidget* editor = nullptr;  // QSlider, QCheckBox, QComboBox or QPushButton
    QWidget* field = nullptr;   // the QSpinBox beside a slider
    QLabel* label = nullptr;
  };
  QWidget* IntegerEditor(const camera::ControlInfo& info, Row* row);
  void Edit(uint32_t id, int64_t value);
  void ShowValue(Row& row);
  void ShowFlags(Row& row);
  void OnEvents();
  void OnHotplug();
  void SetStatus(const QString& text, bool problem = false);

  std::unique_ptr<camera::V4l2Camera> device_;
  std::unique_ptr<camera::CameraWatcher> watcher_;
  QSocketNotifier* events_ = nullptr;
  QSocketNotifier* hotplug_ = nullptr;
  QTimer* backstop_ = nullptr;
  std::string remembered_bus_, remembered_card_;
  QComboBox* devices_ = nullptr;
  QWidget* form_host_ = nullptr;
  QFormLayout* form_ = nullptr;
  QLabel* status_ = nullptr;
  std::map<uint32_t, Row> rows_;
  std::vector<uint32_t> order_;
};

}  // namespace lintel
