// Glove patterns: the built-in vocabulary (read-only) and the user's own (saved in the
// config), a 3x3 editor for the selected frame, a timeline of frames with durations and
// repeats, an animated preview, and Send to the glove.
#pragma once

#include <QWidget>

#include "app/devices/device_hub.h"
#include "core/config/devices_config.h"
#include "core/devices/glove_patterns.h"

class QLabel;
class QListWidget;
class QPushButton;
class QSpinBox;
class QTimer;

class QGroupBox;

namespace lintel {

class GloveGrid;
class PortPicker;

class GloveEditor : public QWidget {
  Q_OBJECT
 public:
  GloveEditor(DeviceHub* hub, QWidget* parent = nullptr);
  PortPicker* port_picker() { return picker_; }

  void SetUserPatterns(const devices::GlovePatterns& patterns);
  const devices::GlovePatterns& user_patterns() const { return user_; }
  bool Select(const QString& name);  // a built-in or user pattern by name
  QString selected_name() const;
  const protocol::GlovePattern& pattern() const { return pattern_; }
  bool editable() const;
  // Copies the selected pattern into the user's patterns under a new name and selects it.
  QString Duplicate();
  void SetFrame(int index);
  int frame() const { return frame_; }
  void SetTactor(int tactor, int intensity);  // in the selected frame of a user pattern
  void AddFrame();
  void RemoveFrame();
  void SetDuration(int ms);
  void SetRepeats(int repeats);
  bool Send(QString* error);
  void StartPreview();
  void StopPreview();
  bool previewing() const;
  std::array<uint8_t, protocol::kTactors> preview_intensities() const;

 signals:
  void patternsChanged(const devices::GlovePatterns& patterns);  // the user's, to save

 private:
  QGroupBox* BuildFrameEditor();
  QGroupBox* BuildPreview();
  void RebuildList();
  void ShowPattern();
  void Store();  // the edited pattern back into user_
  void PreviewStep();

  DeviceHub* hub_;
  PortPicker* picker_ = nullptr;
  devices::GlovePatterns user_;
  std::vector<devices::NamedPattern> builtin_;
  protocol::GlovePattern pattern_;
  int frame_ = 0;
  QListWidget* list_ = nullptr;
  QListWidget* timeline_ = nullptr;
  GloveGrid* grid_ = nullptr;
  GloveGrid* preview_ = nullptr;
  QSpinBox* duration_ = nullptr;
  QSpinBox* repeats_ = nullptr;
  QLabel* info_ = nullptr;
  QLabel* send_status_ = nullptr;
  QPushButton* play_ = nullptr;
  QList<QWidget*> edit_widgets_;
  QTimer* preview_timer_ = nullptr;
  int preview_frame_ = 0, preview_repeat_ = 0;
};

}  // namespace lintel
