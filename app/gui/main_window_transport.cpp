// The main window's transport: the buttons, the timeline on a row of its own, playback, and
// the keys that work wherever the focus is.
#include <QAbstractSpinBox>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QCloseEvent>
#include <QComboBox>
#include <QDateTime>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>
#include <utility>

#include "app/gui/calibration_page.h"
#include "app/gui/devices_window.h"
#include "app/gui/export_dialog.h"
#include "app/gui/label_mode.h"
#include "app/gui/main_window.h"
#include "app/gui/metrics_panel.h"
#include "app/gui/param_command.h"
#include "app/gui/rig_pairs.h"
#include "app/gui/run_window.h"
#include "app/gui/tune_dialog.h"
#include "core/detect/result_json.h"
#include "core/params/param_table.h"
#include "core/record/recording.h"
#include "core/sim/scene_json.h"
#include "core/simlab/sim_capture.h"
#include "widgets/colours.h"
#include "widgets/icons.h"
#include "widgets/image_view.h"
#include "widgets/param_panel.h"
#include "widgets/range_plot.h"
#include "widgets/view_sync.h"

namespace lintel {

// The timeline's row: the slider, go-to, the frame's label, the speed and Loop.
void MainWindow::BuildTimeline(QWidget* row, QHBoxLayout* th) {
  timeline_ = new QSlider(Qt::Horizontal, row);
  timeline_->setObjectName("timeline");
  timeline_->setFocusPolicy(Qt::NoFocus);
  timeline_->setMinimumWidth(200);
  th->addWidget(timeline_, 1);
  connect(timeline_, &QSlider::valueChanged, this, [this](int v) {
    if (v != transport_.frame) GoToFrame(v);
  });
  goto_ = new QSpinBox(row);
  goto_->setObjectName("goto");
  goto_->setToolTip("Go to frame N");
  goto_->setKeyboardTracking(false);
  connect(goto_, &QSpinBox::valueChanged, this, [this](int v) {
    if (v != transport_.frame) GoToFrame(v);
  });
  th->addWidget(goto_);
  frame_label_ = new QLabel(row);
  th->addWidget(frame_label_);
  speed_ = new QComboBox(row);
  speed_->setToolTip("Playback speed");
  for (const char* s : {"0.25x", "0.5x", "1x", "2x", "4x", "max"}) speed_->addItem(s);
  speed_->setCurrentText("1x");
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] {
    if (transport_.playing) SetPlaying(true);
  });
  th->addWidget(speed_);
  loop_ = new QCheckBox("Loop", row);
  th->addWidget(loop_);
}

// The Record button: stops a recording, or asks where to record and starts one.
void MainWindow::ToggleRecording() {
  QString error;
  if (recording()) {
    if (!StopRecording(&error)) ShowError(error);
    return;
  }
  const QString path = QFileDialog::getSaveFileName(
      this, "Record to",
      "lintel-" + QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss") + ".rec",
      "Recordings (*.rec)");
  if (!path.isEmpty() && !StartRecording(path, &error)) ShowError(error);
}

void MainWindow::BuildTransport(QWidget* parent) {
  // The timeline has a row of its own, full width, so the buttons never squeeze it.
  auto* timeline_row = new QWidget(parent);
  auto* th = new QHBoxLayout(timeline_row);
  th->setContentsMargins(0, 0, 0, 0);
  auto* bar = new QWidget(parent);
  auto* h = new QHBoxLayout(bar);
  h->setContentsMargins(0, 0, 0, 0);
  // Icons from the desktop's theme or the bundled ones; the text stays as the accessible name
  // and is shown beside the icon where it says how far (10, 100), alone where no icon draws.
  auto button = [&](const QString& icon, const QString& text, const QString& tip, auto slot,
                    bool text_too = false) {
    auto* b = new QToolButton(bar);
    b->setText(text);
    b->setAccessibleName(tip);
    b->setToolTip(tip);
    b->setAutoRaise(true);
    if (const QIcon i = ThemeIcon(icon); !i.isNull()) {
      b->setIcon(i);
      b->setToolButtonStyle(text_too ? Qt::ToolButtonTextBesideIcon : Qt::ToolButtonIconOnly);
    }
    connect(b, &QToolButton::clicked, this, slot);
    h->addWidget(b);
    return b;
  };
  button("media-skip-backward", "|<", "First frame (Home)", [this] { GoToFrame(0); });
  button(
      "media-seek-backward", "100", "Back 100 frames (Page Up)", [this] { Step(-100); }, true);
  button(
      "media-seek-backward", "10", "Back 10 frames (Shift+Left)", [this] { Step(-10); }, true);
  button("go-previous", "<", "Previous frame (Left)", [this] { Step(-1); });
  play_button_ = button(
      "media-playback-start", "Play", "Play / pause (Space)",
      [this] { SetPlaying(!transport_.playing); }, true);
  play_button_->setObjectName("play");
  button("go-next", ">", "Next frame (Right)", [this] { Step(1); });
  button(
      "media-seek-forward", "10", "Forward 10 frames (Shift+Right)", [this] { Step(10); }, true);
  button(
      "media-seek-forward", "100", "Forward 100 frames (Page Down)", [this] { Step(100); }, true);
  button("media-skip-forward", ">|", "Last frame (End)",
         [this] { GoToFrame(std::max(0, transport_.frame_count - 1)); });
  BuildTimeline(timeline_row, th);
  h->addStretch(1);
  record_button_ = button(
      "media-record", "Record",
      "Record what is shown, with the devices' state, to a .rec file (Ctrl+Shift+R)",
      [this] { ToggleRecording(); }, true);
  record_button_->setObjectName("record");
  record_button_->setCheckable(true);
  record_button_->setFocusPolicy(Qt::NoFocus);
  parent->layout()->addWidget(timeline_row);
  parent->layout()->addWidget(bar);
}

void MainWindow::SetPlaying(bool playing) {
  transport_.playing = playing;
  play_button_->setText(playing ? "Pause" : "Play");
  if (const QIcon i = ThemeIcon(playing ? "media-playback-pause" : "media-playback-start");
      !i.isNull())
    play_button_->setIcon(i);
  if (!playing) {
    play_timer_->stop();
    return;
  }
  const QString s = speed_->currentText();
  const double speed = s == "max" ? 0 : s.chopped(1).toDouble();
  play_timer_->start(speed > 0 ? int(1000.0 / (transport_.fps * speed)) : 0);
}

void MainWindow::PlayTick() {
  if (!idle()) return;  // pace to the pipeline: never skip a frame while playing
  if (transport_.frame_count > 0 && transport_.frame >= transport_.frame_count - 1) {
    if (loop_->isChecked()) {
      GoToFrame(0);
    } else {
      SetPlaying(false);
    }
    return;
  }
  GoToFrame(transport_.frame + 1);
}

void MainWindow::UpdateTransport() {
  const int last = std::max(0, transport_.frame_count - 1);
  {
    const QSignalBlocker a(timeline_), b(goto_);
    timeline_->setRange(0, last);
    timeline_->setValue(transport_.frame);
    goto_->setRange(0, transport_.frame_count > 0 ? last : 1 << 30);
    goto_->setValue(transport_.frame);
  }
  // Frames count from 0: "of 432" for frames 0-431 (not "/ 431", read as 431 frames).
  frame_label_->setText(transport_.frame_count > 0 ? QString("of %1").arg(transport_.frame_count)
                                                   : "of ?");
  frame_label_->setToolTip(transport_.frame_count > 0 ? QString("frames 0 to %1").arg(last)
                                                      : QString("length not known yet"));
}

void MainWindow::AddTransportKeys() {
  // Transport keys work wherever the focus is, except in text fields.
  auto key = [&](QKeySequence seq, const QString& text, auto fn) {
    auto* a = new QAction(text, this);
    a->setShortcut(seq);
    a->setShortcutContext(Qt::WindowShortcut);
    connect(a, &QAction::triggered, this, fn);
    addAction(a);
  };
  key(Qt::Key_Space, "play / pause", [this] { SetPlaying(!transport_.playing); });
  key(Qt::Key_Right, "next frame", [this] { Step(1); });
  key(Qt::Key_Left, "previous frame", [this] { Step(-1); });
  key(QKeySequence(Qt::SHIFT | Qt::Key_Right), "forward 10 frames", [this] { Step(10); });
  key(QKeySequence(Qt::SHIFT | Qt::Key_Left), "back 10 frames", [this] { Step(-10); });
  key(Qt::Key_PageDown, "forward 100 frames", [this] { Step(100); });
  key(Qt::Key_PageUp, "back 100 frames", [this] { Step(-100); });
  key(Qt::Key_Home, "first frame", [this] { GoToFrame(0); });
  key(Qt::Key_End, "last frame", [this] { GoToFrame(std::max(0, transport_.frame_count - 1)); });
}

}  // namespace lintel
