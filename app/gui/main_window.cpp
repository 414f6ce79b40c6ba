// The main window: construction, sources, transport, parameters and configuration.
// Pane drawing is in panes.cpp, bookmarks and snapshots in bookmarks_snapshots.cpp.
#include "app/gui/main_window.h"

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
#include <QScrollArea>
#include <QScrollBar>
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
#include "app/gui/rig_pairs.h"
#include "app/gui/metrics_panel.h"
#include "app/gui/run_window.h"
#include "app/gui/tune_dialog.h"
#include "app/gui/param_command.h"
#include "core/loop/recording.h"
#include "core/param_table.h"
#include "core/result_json.h"
#include "core/sim/scene_json.h"
#include "widgets/image_view.h"
#include "widgets/param_panel.h"
#include "widgets/range_plot.h"
#include "widgets/view_sync.h"

namespace lintel {
namespace {

// A dock's page in a scroll area: a tall page scrolls instead of making the window taller
// than a 700 px screen.
QScrollArea* Scrolled(QWidget* page) {
  auto* area = new QScrollArea;
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  area->setWidget(page);
  // Only vertically: a page cut at the right says nothing; its width is the dock's minimum.
  area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  area->setMinimumWidth(page->minimumSizeHint().width() + area->verticalScrollBar()->sizeHint().width());
  return area;
}

double Ms(SteadyTime a, SteadyTime b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

// The system palette (Qt follows the desktop's light or dark scheme through its platform
// theme), or Fusion with a fixed light or dark palette.
void ApplyTheme(const QString& theme) {
  static const QPalette system = QApplication::palette();
  static const QString system_style = QApplication::style()->name();
  if (theme == "system") {
    QApplication::setStyle(system_style);
    QApplication::setPalette(system);
    return;
  }
  QApplication::setStyle("Fusion");
  if (theme == "light") {
    QApplication::setPalette(QApplication::style()->standardPalette());
    return;
  }
  QPalette p;
  p.setColor(QPalette::Window, QColor(45, 45, 48));
  p.setColor(QPalette::WindowText, QColor(230, 230, 230));
  p.setColor(QPalette::Base, QColor(30, 30, 32));
  p.setColor(QPalette::AlternateBase, QColor(45, 45, 48));
  p.setColor(QPalette::Text, QColor(230, 230, 230));
  p.setColor(QPalette::Button, QColor(55, 55, 58));
  p.setColor(QPalette::ButtonText, QColor(230, 230, 230));
  p.setColor(QPalette::Highlight, QColor(42, 130, 218));
  p.setColor(QPalette::HighlightedText, Qt::white);
  p.setColor(QPalette::ToolTipBase, QColor(55, 55, 58));
  p.setColor(QPalette::ToolTipText, QColor(230, 230, 230));
  p.setColor(QPalette::Disabled, QPalette::Text, QColor(120, 120, 120));
  p.setColor(QPalette::Disabled, QPalette::ButtonText, QColor(120, 120, 120));
  QApplication::setPalette(p);
}

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
  config_.detector = MakePreset(Preset::kDefault);
  setAcceptDrops(true);
  resize(1400, 900);
  BuildPanes();
  BuildDocks();
  BuildDevices();
  BuildRig();
  BuildMenus();
  play_timer_ = new QTimer(this);
  play_timer_->setTimerType(Qt::PreciseTimer);
  connect(play_timer_, &QTimer::timeout, this, &MainWindow::PlayTick);
  connect(&undo_, &QUndoStack::cleanChanged, this, [this] { UpdateTitle(); });
  // Worker callbacks arrive on the worker thread; re-post them to this (the UI) thread.
  worker_ = std::make_unique<PipelineWorker>(
      [this](std::shared_ptr<WorkResult> r) {
        QMetaObject::invokeMethod(
            this, [this, r] { OnResult(r); }, Qt::QueuedConnection);
      },
      [this](OpenResult r) {
        QMetaObject::invokeMethod(
            this, [this, r] { OnOpened(r); }, Qt::QueuedConnection);
      });
  qApp->installEventFilter(this);
  RefreshPresets();
  if (options_.restore_settings) {
    ApplyTheme(QSettings().value("theme", "system").toString());
    RestoreSettings();
  }
  UpdateTitle();
  UpdateTransport();
}

MainWindow::~MainWindow() {
  // The rig first: its laser goes off through the hub, which the devices window owns.
  if (rig_pairs_) rig_pairs_->Stop();
  QString error;
  StopRecording(&error);  // a recording is finished, never left as .partial by a close
  worker_.reset();
}

// --- layout -----------------------------------------------------------------------------

void MainWindow::BuildPanes() {
  auto* central = new QWidget(this);
  auto* v = new QVBoxLayout(central);
  v->setContentsMargins(4, 4, 4, 4);
  banner_ = new QLabel(central);
  banner_->setObjectName("error-banner");
  banner_->setWordWrap(true);
  banner_->setStyleSheet(
      "QLabel { background: #b3261e; color: white; padding: 6px; border-radius: 3px; }");
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  banner_->hide();
  v->addWidget(banner_);
  // After an emergency stop, until Reset: the rig is latched (laser off, servos held).
  stop_banner_ = new QWidget(central);
  stop_banner_->setObjectName("stop-banner");
  stop_banner_->setStyleSheet("#stop-banner { background: #7f0000; border-radius: 3px; } QLabel { color: white; }");
  auto* sh = new QHBoxLayout(stop_banner_);
  sh->setContentsMargins(8, 4, 8, 4);
  auto* stop_text = new QLabel(
      "<b>STOPPED</b>: emergency stop. Laser off, servos held, glove stopped; device commands are "
      "refused until Reset.",
      stop_banner_);
  stop_text->setWordWrap(true);
  sh->addWidget(stop_text, 1);
  auto* reset = new QPushButton("Reset", stop_banner_);
  reset->setObjectName("stop-reset");
  reset->setFocusPolicy(Qt::NoFocus);  // a deliberate click, never a stray Space or Enter
  sh->addWidget(reset);
  stop_banner_->hide();
  v->addWidget(stop_banner_);
  sync_ = new ViewSync(this);
  auto* grid = new QGridLayout();
  grid->setSpacing(4);
  const char* names[] = {"Original", "Edges", "Lines", "Doors"};
  for (int i = 0; i < 4; ++i) {
    auto* pane = new ImageView(names[i], sync_, central);
    panes_.push_back(pane);
    grid->addWidget(pane, i / 2, i % 2);
    connect(pane, &ImageView::hovered, this, &MainWindow::Inspect);
    connect(pane, &ImageView::left, this, [this] { inspector_->clear(); });
    connect(pane, &ImageView::painted, this, &MainWindow::OnPainted);
  }
  v->addLayout(grid, 1);
  BuildTransport(central);
  setCentralWidget(central);
  inspector_ = new QLabel(this);
  inspector_->setObjectName("inspector");
  inspector_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  statusBar()->addPermanentWidget(inspector_, 1);
}

void MainWindow::BuildTransport(QWidget* parent) {
  // The timeline has a row of its own, full width, so the buttons never squeeze it.
  auto* timeline_row = new QWidget(parent);
  auto* th = new QHBoxLayout(timeline_row);
  th->setContentsMargins(0, 0, 0, 0);
  auto* bar = new QWidget(parent);
  auto* h = new QHBoxLayout(bar);
  h->setContentsMargins(0, 0, 0, 0);
  auto button = [&](const QString& text, const QString& tip, auto slot) {
    auto* b = new QToolButton(bar);
    b->setText(text);
    b->setToolTip(tip);
    b->setAutoRaise(true);
    connect(b, &QToolButton::clicked, this, slot);
    h->addWidget(b);
    return b;
  };
  button("|<", "First frame (Home)", [this] { GoToFrame(0); });
  button("-100", "Back 100 frames (Page Up)", [this] { Step(-100); });
  button("-10", "Back 10 frames (Shift+Left)", [this] { Step(-10); });
  button("<", "Previous frame (Left)", [this] { Step(-1); });
  play_button_ = button("Play", "Play / pause (Space)", [this] { SetPlaying(!playing_); });
  play_button_->setObjectName("play");
  button(">", "Next frame (Right)", [this] { Step(1); });
  button("+10", "Forward 10 frames (Shift+Right)", [this] { Step(10); });
  button("+100", "Forward 100 frames (Page Down)", [this] { Step(100); });
  button(">|", "Last frame (End)", [this] { GoToFrame(std::max(0, frame_count_ - 1)); });
  timeline_ = new QSlider(Qt::Horizontal, timeline_row);
  timeline_->setObjectName("timeline");
  timeline_->setFocusPolicy(Qt::NoFocus);
  timeline_->setMinimumWidth(200);
  th->addWidget(timeline_, 1);
  h->addStretch(1);
  connect(timeline_, &QSlider::valueChanged, this, [this](int v) {
    if (v != frame_) GoToFrame(v);
  });
  goto_ = new QSpinBox(timeline_row);
  goto_->setObjectName("goto");
  goto_->setToolTip("Go to frame N");
  goto_->setKeyboardTracking(false);
  connect(goto_, &QSpinBox::valueChanged, this, [this](int v) {
    if (v != frame_) GoToFrame(v);
  });
  th->addWidget(goto_);
  frame_label_ = new QLabel(timeline_row);
  th->addWidget(frame_label_);
  speed_ = new QComboBox(timeline_row);
  speed_->setToolTip("Playback speed");
  for (const char* s : {"0.25x", "0.5x", "1x", "2x", "4x", "max"}) speed_->addItem(s);
  speed_->setCurrentText("1x");
  connect(speed_, &QComboBox::currentIndexChanged, this, [this] {
    if (playing_) SetPlaying(true);
  });
  th->addWidget(speed_);
  loop_ = new QCheckBox("Loop", timeline_row);
  th->addWidget(loop_);
  record_button_ = button("Record", "Record what is shown, with the devices' state, to a .rec file (Ctrl+Shift+R)", [this] {
    QString error;
    if (recording()) {
      if (!StopRecording(&error)) ShowError(error);
      return;
    }
    const QString path = QFileDialog::getSaveFileName(this, "Record to", "lintel-" +
                                                          QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss") + ".rec",
                                                      "Recordings (*.rec)");
    if (!path.isEmpty() && !StartRecording(path, &error)) ShowError(error);
  });
  record_button_->setObjectName("record");
  record_button_->setCheckable(true);
  record_button_->setFocusPolicy(Qt::NoFocus);
  parent->layout()->addWidget(timeline_row);
  parent->layout()->addWidget(bar);
}

void MainWindow::BuildDocks() {
  auto* params = new QDockWidget("Parameters", this);
  params->setObjectName("dock-parameters");
  panel_ = new ParamPanel(params);
  params->setWidget(panel_);
  addDockWidget(Qt::RightDockWidgetArea, params);
  connect(panel_, &ParamPanel::liveChange, this, [this](const QString& key, double v) {
    if (!dragging_) {  // a drag starts: its metrics are measured against the values before it
      dragging_ = true;
      metrics_->SetBaseline(config_.detector);
    }
    DetectorParams p = config_.detector;
    FindParam(key.toStdString())->set(p, v);
    config_.detector = p;
    Request();
  });
  connect(panel_, &ParamPanel::committed, this, [this](const QString& key, double old, double now) {
    if (!dragging_) {  // a typed value: no live changes came first
      DetectorParams before = config_.detector;
      FindParam(key.toStdString())->set(before, old);
      metrics_->SetBaseline(before);
    }
    dragging_ = false;
    undo_.push(new ParamCommand(key, old, now, [this](const QString& k, double v) {
      DetectorParams p = config_.detector;
      FindParam(k.toStdString())->set(p, v);
      ApplyParams(p);
    }));
  });
  connect(panel_, &ParamPanel::resetAllRequested, this, [this] {
    undo_.push(new ParamsCommand<DetectorParams>(
        "reset all", config_.detector, MakePreset(Preset::kDefault),
        [this](const DetectorParams& p) { ApplyParams(p); }));
  });
  connect(panel_, &ParamPanel::presetRequested, this, &MainWindow::LoadPreset);
  connect(panel_, &ParamPanel::savePresetRequested, this, [this] {
    bool ok = false;
    const QString name =
        QInputDialog::getText(this, "Save preset", "Name:", QLineEdit::Normal, "", &ok).trimmed();
    if (!ok || name.isEmpty()) return;
    if (name == "default" || name == "thesis" || name.contains('/')) {
      ShowError("A preset cannot be called \"" + name + "\"");
      return;
    }
    QDir().mkpath(PresetDir());
    std::string error;
    if (!SaveConfigFile((PresetDir() + "/" + name + ".json").toStdString(), config_, &error)) {
      ShowError(QString::fromStdString(error));
      return;
    }
    RefreshPresets();
    statusBar()->showMessage("Saved preset " + name, 4000);
  });

  auto* metrics_dock = new QDockWidget("Metrics", this);
  metrics_dock->setObjectName("dock-metrics");
  metrics_ = new MetricsPanel(metrics_dock);
  metrics_dock->setWidget(Scrolled(metrics_));
  addDockWidget(Qt::RightDockWidgetArea, metrics_dock);
  connect(metrics_, &MetricsPanel::jumpTo, this, [this](const QString& spec, int index) {
    if (spec == source_) {
      GoToFrame(index);
    } else {
      restore_frame_ = index;
      OpenSource(spec);
    }
  });
  connect(metrics_, &MetricsPanel::tuneRequested, this, [this] { OpenTuneDialog(); });
  connect(metrics_, &MetricsPanel::baselineRequested, this, [this](const QString& name) {
    if (name.isEmpty()) {
      metrics_->Unpin();
      metrics_->SetBaseline(config_.detector);
      return;
    }
    if (auto p = PresetParams(name)) metrics_->PinBaseline(*p, name);
  });
  connect(metrics_, &MetricsPanel::attachImagesRequested, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, "Labelled images (YOLO)");
    if (dir.isEmpty()) return;
    QString labels = QString::fromStdString(GuessLabelsDir(dir.toStdString()));
    if (labels == dir && QDir(dir).entryList({"*.txt"}, QDir::Files).isEmpty()) {
      labels = QFileDialog::getExistingDirectory(this, "YOLO label files for " + dir, dir);
      if (labels.isEmpty()) return;
    }
    AttachMetrics(dir, labels);
  });
  connect(metrics_, &MetricsPanel::attachVideoRequested, this, [this] {
    const QString labels = QFileDialog::getOpenFileName(this, "Video labels for " + source_, QFileInfo(source_).path(),
                                                        "Video labels (*.jsonl);;All files (*)");
    if (!labels.isEmpty()) AttachMetrics(source_, labels);
  });
  connect(metrics_, &MetricsPanel::attachSimRequested, this, [this] {
    QStringList names;
    for (const std::string& scene : sim::BuiltinSceneNames()) names << QString::fromStdString(scene);
    bool ok = false;
    const QString name = QInputDialog::getItem(this, "Attach synthetic scene", "Scene:", names, 0, false, &ok);
    if (ok) AttachMetrics("sim:" + name);
  });

  undo_group_.addStack(&undo_);
  undo_group_.addStack(&label_undo_);
  undo_group_.setActiveStack(&undo_);
  auto* labels_dock = new QDockWidget("Labels", this);
  labels_dock->setObjectName("dock-labels");
  label_mode_ = new LabelMode({panes_[0], panes_[3]}, &label_undo_, this);
  labels_dock->setWidget(label_mode_->MakePanel(labels_dock));
  addDockWidget(Qt::RightDockWidgetArea, labels_dock);
  connect(label_mode_, &LabelMode::changed, this, [this] {
    panes_[0]->update();
    panes_[3]->update();
  });
  connect(label_mode_, &LabelMode::jumpTo, this, &MainWindow::GoToFrame);
  connect(label_mode_, &LabelMode::message, this, [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  connect(label_mode_, &LabelMode::saved, this, [this](const QString& path) {
    // The metrics follow the labels at once: the set is re-read from what was just saved.
    AttachMetrics(source_, path);
    statusBar()->showMessage("Labels saved to " + path + "; the metrics panel scores them", 8000);
  });

  auto* cal = new QDockWidget("Calibration", this);
  cal->setObjectName("dock-calibration");
  calibration_page_ = new CalibrationPage(cal);
  cal->setWidget(Scrolled(calibration_page_));
  addDockWidget(Qt::RightDockWidgetArea, cal);
  tabifyDockWidget(params, cal);
  tabifyDockWidget(params, metrics_dock);
  tabifyDockWidget(params, labels_dock);
  params->raise();
  connect(calibration_page_, &CalibrationPage::saveRequested, this,
          [this](const LaserCalibration& c) {
            config_.calibration = c;
            config_dirty_ = true;
            UpdateTitle();
            statusBar()->showMessage(
                "Calibration saved into the config (File > Save config writes it to disk)", 8000);
            Request();
          });
  auto* range = new QDockWidget("Range", this);
  range->setObjectName("dock-range");
  range_ = new RangePlot(range);
  range->setWidget(range_);
  addDockWidget(Qt::BottomDockWidgetArea, range);

  auto* timing = new QDockWidget("Timing", this);
  timing->setObjectName("dock-timing");
  timing_ = new QTableWidget(timing);
  timing_->setColumnCount(2);
  timing_->setHorizontalHeaderLabels({"stage", "ms"});
  timing_->verticalHeader()->hide();
  timing_->horizontalHeader()->setStretchLastSection(true);
  // Whole stage names on one line each: the name column fits its longest.
  timing_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  timing_->setWordWrap(false);
  timing_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  timing->setWidget(timing_);
  addDockWidget(Qt::LeftDockWidgetArea, timing);

  auto* marks = new QDockWidget("Bookmarks", this);
  marks->setObjectName("dock-bookmarks");
  auto* box = new QWidget(marks);
  auto* v = new QVBoxLayout(box);
  v->setContentsMargins(2, 2, 2, 2);
  bookmark_list_ = new QListWidget(box);
  bookmark_list_->setObjectName("bookmarks");
  v->addWidget(bookmark_list_, 1);
  // Two rows of buttons: the column stays narrow enough for a 1024 px wide screen.
  auto* row = new QGridLayout();
  auto* add = new QPushButton("Add...", box);
  auto* remove = new QPushButton("Remove", box);
  auto* exp = new QPushButton("Export...", box);
  row->addWidget(add, 0, 0);
  row->addWidget(remove, 0, 1);
  row->addWidget(exp, 1, 0, 1, 2);
  v->addLayout(row);
  marks->setWidget(box);
  addDockWidget(Qt::LeftDockWidgetArea, marks);
  tabifyDockWidget(timing, marks);  // one column for both, the panes get the room
  timing->raise();
  resizeDocks({timing, params}, {260, 380}, Qt::Horizontal);
  connect(bookmark_list_, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
    GoToFrame(bookmarks_[size_t(bookmark_list_->row(item))].frame);
  });
  connect(add, &QPushButton::clicked, this, &MainWindow::AddBookmarkDialog);
  connect(remove, &QPushButton::clicked, this, [this] {
    const int i = bookmark_list_->currentRow();
    if (i < 0) return;
    bookmarks_.erase(bookmarks_.begin() + i);
    delete bookmark_list_->takeItem(i);
  });
  connect(exp, &QPushButton::clicked, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, "Export bookmarks", "bookmarks.json", "JSON (*.json)");
    if (path.isEmpty()) return;
    QString error;
    if (!ExportBookmarks(path, &error))
      ShowError(error);
    else
      statusBar()->showMessage("Check them with: lintel --no-gui check --bookmarks " + path, 10000);
  });
}

void MainWindow::BuildMenus() {
  QMenu* file = menuBar()->addMenu("&File");
  file->addAction("Open &video...", QKeySequence::Open, this, [this] {
    const QString p = QFileDialog::getOpenFileName(
        this, "Open video", {}, "Video (*.mp4 *.avi *.mkv *.mov *.webm);;All files (*)");
    if (!p.isEmpty()) OpenSource(p);
  });
  file->addAction("Open &image...", this, [this] {
    const QString p = QFileDialog::getOpenFileName(
        this, "Open image", {}, "Images (*.png *.jpg *.jpeg *.bmp *.tif *.tiff)");
    if (!p.isEmpty()) OpenSource(p);
  });
  file->addAction("Open &folder of images...", this, [this] {
    const QString p = QFileDialog::getExistingDirectory(this, "Open folder of images");
    if (!p.isEmpty()) OpenSource(p);
  });
  QMenu* scenes = file->addMenu("Open &synthetic scene");
  for (const std::string& name : sim::BuiltinSceneNames()) {
    const QString spec = "sim:" + QString::fromStdString(name);
    scenes->addAction(QString::fromStdString(name), this, [this, spec] { OpenSource(spec); });
  }
  scenes->addSeparator();
  scenes->addAction("Scene file...", this, [this] {
    const QString p = QFileDialog::getOpenFileName(this, "Open scene", {}, "Scene (*.json)");
    if (!p.isEmpty()) OpenSource("sim:" + p);
  });
  recent_menu_ = file->addMenu("&Recent sources");
  RebuildRecentMenu();
  file->addSeparator();
  file->addAction("Open &config...", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O), this, [this] {
    if (!MaybeSave()) return;
    const QString p = QFileDialog::getOpenFileName(this, "Open config", {}, "Config (*.json)");
    QString error;
    if (!p.isEmpty() && !LoadConfig(p, &error)) ShowError(error);
  });
  file->addAction("&Save config", QKeySequence::Save, this, [this] {
    QString path = config_path_;
    if (path.isEmpty())
      path = QFileDialog::getSaveFileName(this, "Save config", "lintel.json", "Config (*.json)");
    QString error;
    if (!path.isEmpty() && !SaveConfig(path, &error)) ShowError(error);
  });
  file->addAction("Save config &as...", QKeySequence::SaveAs, this, [this] {
    const QString path =
        QFileDialog::getSaveFileName(this, "Save config", "lintel.json", "Config (*.json)");
    QString error;
    if (!path.isEmpty() && !SaveConfig(path, &error)) ShowError(error);
  });
  file->addAction("&Export for headless...", QKeySequence(Qt::CTRL | Qt::Key_E), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, "Export config for lintel --no-gui",
                                                      "lintel.json", "Config (*.json)");
    if (path.isEmpty()) return;
    QString command, error;
    if (!ExportForHeadless(path, &command, &error)) {
      ShowError(error);
      return;
    }
    QString warning;
    const devices::ControllerState& c = devices_window_->hub()->controller().state();
    if ((c.pan && *c.pan != 180) || (c.tilt && *c.tilt != 90))
      // The runner starts with the pan/tilt unit where its config puts it, not where the bench left it.
      warning = QString("Not reproducible as it stands: the camera is panned to %1 and tilted to %2 "
                        "(protocol degrees); the headless run starts with the unit ahead (180, 90).")
                    .arg(c.pan.value_or(180))
                    .arg(c.tilt.value_or(90));
    ExportDialog dialog(command, QFileInfo(path).absolutePath(), warning, this);
    dialog.exec();
  });
  file->addAction("Snapshot of all panes...", QKeySequence(Qt::Key_F12), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, "Snapshot", QString("lintel_frame_%1.png").arg(frame_), "PNG (*.png)");
    QString error;
    if (!path.isEmpty() && !SaveSnapshot(path, &error)) ShowError(error);
  });
  file->addSeparator();
  file->addAction("&Record what is shown", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R), record_button_, &QToolButton::click);
  file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = undo_group_.createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_group_.createRedoAction(this, "&Redo");
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence::Redo});
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addAction("Add &bookmark...", QKeySequence(Qt::CTRL | Qt::Key_B), this,
                  &MainWindow::AddBookmarkDialog);
  edit->addSeparator();
  label_action_ = edit->addAction("&Label mode", QKeySequence(Qt::Key_L), this, [this](bool on) { SetLabelMode(on); });
  label_action_->setCheckable(true);
  label_action_->setObjectName("action-label-mode");
  // Keys of the labelling mode, live only while it is on.
  QMenu* labels = edit->addMenu("La&bels");
  auto add = [&](QKeySequence seq, const QString& text, auto fn) {
    QAction* a = labels->addAction(text);
    a->setShortcut(seq);
    a->setShortcutContext(Qt::WindowShortcut);
    a->setEnabled(false);
    connect(a, &QAction::triggered, this, fn);
    connect(label_action_, &QAction::toggled, a, &QAction::setEnabled);
  };
  add(QKeySequence(Qt::Key_Delete), "Delete the selected box", [this] { label_mode_->DeleteSelected(); });
  add(QKeySequence(Qt::Key_V), "Toggle fully visible", [this] { label_mode_->ToggleSelectedVisible(); });
  add(QKeySequence(Qt::Key_N), "Toggle near", [this] { label_mode_->ToggleSelectedNear(); });
  add(QKeySequence(Qt::Key_C), "Copy the previous labelled frame", [this] { label_mode_->CopyPrevious(); });
  add(QKeySequence(Qt::Key_E), "No door here (label the frame empty)", [this] { label_mode_->MarkEmpty(); });
  add(QKeySequence(Qt::Key_BracketLeft), "Previous labelled frame", [this] {
    if (auto f = label_mode_->PreviousLabelled()) GoToFrame(*f);
  });
  add(QKeySequence(Qt::Key_BracketRight), "Next labelled frame", [this] {
    if (auto f = label_mode_->NextLabelled()) GoToFrame(*f);
  });
  add(QKeySequence(Qt::Key_Period), "Next sampled frame", [this] { GoToFrame(label_mode_->NextSampled()); });
  add(QKeySequence(Qt::CTRL | Qt::Key_L), "Save labels", [this] {
    QString error;
    if (!label_mode_->Save(&error)) ShowError(error);
  });

  QMenu* view = menuBar()->addMenu("&View");
  QMenu* layouts = view->addMenu("&Layout");
  for (const auto& [name, label] : {std::pair{"tune", "&Tune (parameters, timing)"}, std::pair{"metrics", "&Metrics"},
                                    std::pair{"devices", "&Devices"}, std::pair{"run", "&Run"}})
    layouts->addAction(label, this, [this, n = QString(name)] { ApplyLayout(n); });
  view->addAction("&Fit", QKeySequence(Qt::Key_F), this, [this] { sync_->Fit(panes_[0]->size()); });
  view->addAction("&1:1", QKeySequence(Qt::Key_1), this, [this] { sync_->OneToOne(); });
  view->addAction("Zoom &in", QKeySequence::ZoomIn, this,
                  [this] { sync_->ZoomAt(1.25, sync_->centre()); });
  view->addAction("Zoom &out", QKeySequence::ZoomOut, this,
                  [this] { sync_->ZoomAt(0.8, sync_->centre()); });
  view->addSeparator();
  auto toggle = [&](const QString& text, bool on) {
    QAction* a = view->addAction(text);
    a->setCheckable(true);
    a->setChecked(on);
    connect(a, &QAction::toggled, this, [this] { UpdatePanes(); });
    return a;
  };
  show_raw_ = toggle("Raw segments", true);
  show_merged_ = toggle("Merged segments", true);
  show_region_ = toggle("Lintel search region", true);
  show_doors_ = toggle("Candidates", true);
  show_truth_ = toggle("Ground truth (sim)", true);
  use_laser_ = toggle("Laser verification (sim)", true);
  connect(use_laser_, &QAction::toggled, this, [this] { Request(); });
  QMenu* edges = view->addMenu("Edges pane");
  edges_mode_ = new QComboBox(this);  // the state; the menu drives it
  edges_mode_->addItems({"Vertical and horizontal", "Vertical", "Horizontal"});
  edges_mode_->hide();
  for (int i = 0; i < 3; ++i) {
    edges->addAction(edges_mode_->itemText(i), this, [this, i] {
      edges_mode_->setCurrentIndex(i);
      UpdatePanes();
    });
  }
  view->addSeparator();
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
  view->addSeparator();
  QMenu* theme = view->addMenu("&Theme");
  auto* themes = new QActionGroup(this);
  const QString current = QSettings().value("theme", "system").toString();
  for (const QString& t : {QString("system"), QString("light"), QString("dark")}) {
    QAction* a = theme->addAction(t == "system"  ? "Follow the system"
                                  : t == "light" ? "Light"
                                                 : "Dark");
    a->setCheckable(true);
    a->setChecked(t == current);
    themes->addAction(a);
    connect(a, &QAction::triggered, this, [t] {
      QSettings().setValue("theme", t);
      ApplyTheme(t);
    });
  }

  QMenu* devices = menuBar()->addMenu("&Devices");
  devices->addAction("Device &panels...", QKeySequence(Qt::CTRL | Qt::Key_D), this, [this] {
    devices_window_->show();
    devices_window_->raise();
    devices_window_->activateWindow();
  });
  devices->addAction("Start &simulated devices", this, [this] {
    QString error;
    if (!devices_window_->StartSimulatedDevices("corridor", &error)) ShowError(error);
  });
  devices->addAction(pairs_action_);
  QAction* estop = devices->addAction("&Emergency stop", QKeySequence(Qt::Key_Escape), devices_window_->hub(),
                                      &DeviceHub::EmergencyStop);
  estop->setObjectName("action-emergency-stop");
  estop->setShortcutContext(Qt::WindowShortcut);
  devices->addSeparator();
  devices->addAction("&Run mode (the closed loop)...", QKeySequence(Qt::CTRL | Qt::Key_R), this, [this] {
    run_window()->show();
    run_window()->raise();
    // On a synthetic scene the run starts at once, on that scene; elsewhere the window says how.
    if (source_.startsWith("sim:") && !run_window()->live()) {
      QString error;
      if (!run_window()->StartLive(source_.mid(4), 0, &error)) ShowError("Run mode: " + error);
    }
  });

  QMenu* metrics = menuBar()->addMenu("&Metrics");
  metrics->addAction("Attach labelled &images...", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M),
                     metrics_, &MetricsPanel::attachImagesRequested);
  metrics->addAction("Attach &synthetic scene...", metrics_, &MetricsPanel::attachSimRequested);
  metrics->addAction("&Tune parameters...", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_T), this,
                     [this] { OpenTuneDialog(); });

  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("&Keyboard shortcuts", QKeySequence::HelpContents, this,
                  &MainWindow::ShowShortcuts);

  // Transport keys work wherever the focus is, except in text fields.
  auto key = [&](QKeySequence seq, const QString& text, auto fn) {
    auto* a = new QAction(text, this);
    a->setShortcut(seq);
    a->setShortcutContext(Qt::WindowShortcut);
    connect(a, &QAction::triggered, this, fn);
    addAction(a);
  };
  key(Qt::Key_Space, "play / pause", [this] { SetPlaying(!playing_); });
  key(Qt::Key_Right, "next frame", [this] { Step(1); });
  key(Qt::Key_Left, "previous frame", [this] { Step(-1); });
  key(QKeySequence(Qt::SHIFT | Qt::Key_Right), "forward 10 frames", [this] { Step(10); });
  key(QKeySequence(Qt::SHIFT | Qt::Key_Left), "back 10 frames", [this] { Step(-10); });
  key(Qt::Key_PageDown, "forward 100 frames", [this] { Step(100); });
  key(Qt::Key_PageUp, "back 100 frames", [this] { Step(-100); });
  key(Qt::Key_Home, "first frame", [this] { GoToFrame(0); });
  key(Qt::Key_End, "last frame", [this] { GoToFrame(std::max(0, frame_count_ - 1)); });
}

void MainWindow::AddBookmarkDialog() {
  QDialog dialog(this);
  dialog.setWindowTitle("Bookmark frame " + QString::number(frame_));
  auto* form = new QVBoxLayout(&dialog);
  auto* note = new QLineEdit(&dialog);
  note->setPlaceholderText("missed door, false positive on the cabinet, ...");
  auto* kind = new QComboBox(&dialog);
  kind->addItems({"detections are correct", "a door is missed", "a detection is false"});
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addWidget(new QLabel("Note:", &dialog));
  form->addWidget(note);
  form->addWidget(kind);
  form->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;
  const BookmarkKind kinds[] = {BookmarkKind::kCorrect, BookmarkKind::kMissedDoor,
                                BookmarkKind::kFalsePositive};
  AddBookmark(note->text(), kinds[kind->currentIndex()]);
}

void MainWindow::ShowShortcuts() {
  // Every shortcut the window has, read from its actions, so the list cannot drift from the keys.
  QDialog dialog(this);
  dialog.setWindowTitle("Keyboard shortcuts");
  auto* v = new QVBoxLayout(&dialog);
  auto* table = new QTableWidget(0, 2, &dialog);
  table->setObjectName("shortcuts");
  table->setHorizontalHeaderLabels({"Keys", "Does"});
  table->verticalHeader()->hide();
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  std::vector<std::pair<QString, QString>> rows;
  for (QAction* a : findChildren<QAction*>()) {
    if (a->shortcuts().isEmpty() || a->text().isEmpty()) continue;
    QStringList keys;
    for (const QKeySequence& k : a->shortcuts()) keys << k.toString(QKeySequence::NativeText);
    QString text = a->text();
    text.remove('&');
    rows.emplace_back(keys.join(", "), text);
  }
  rows.emplace_back("Wheel / drag / double-click", "zoom / pan / fit the panes");
  std::sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  for (const auto& [keys, text] : rows) {
    const int r = table->rowCount();
    table->insertRow(r);
    table->setItem(r, 0, new QTableWidgetItem(keys));
    table->setItem(r, 1, new QTableWidgetItem(text));
  }
  table->resizeColumnsToContents();
  table->horizontalHeader()->setStretchLastSection(true);
  table->setMinimumSize(560, 480);
  v->addWidget(table);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  v->addWidget(buttons);
  dialog.exec();
}

// --- sources and transport ----------------------------------------------------------------

void MainWindow::OpenSource(const QString& spec) {
  SetPlaying(false);
  if (laser_pairs()) SetLaserPairs(false);
  last_pair_.reset();
  camera_released_ = false;
  pending_source_ = spec;
  statusBar()->showMessage("Opening " + spec + "...");
  worker_->Open(spec.toStdString(), options_.sim);
}

void MainWindow::OnOpened(const OpenResult& r) {
  const QString spec = QString::fromStdString(r.spec);
  if (!r.ok) {
    // The old source (if any) stays open and usable.
    // The error usually names the path itself ("PATH: not a video"): then it is not said twice.
    const QString why = QString::fromStdString(r.error);
    ShowError(why.contains(spec) ? "Cannot open: " + why : "Cannot open " + spec + ": " + why);
    statusBar()->clearMessage();
    emit sourceOpened(false);
    Request();  // the worker kept the previous source; show its frame again
    return;
  }
  if (spec != source_) {
    frame_ = std::exchange(restore_frame_, 0);  // the saved frame, once
    label_mode_->SetSource(spec, QFileInfo(spec).isDir(), video_labels_.first == spec ? video_labels_.second : "");
    label_undo_.clear();
  }
  source_ = spec;
  frame_count_ = r.frame_count;
  fps_ = 15;
  if (spec.startsWith("sim:")) {
    if (auto scene = sim::ResolveScene(spec.mid(4).toStdString()).scene) fps_ = scene->camera.fps;
  }
  ClearError();
  RememberRecent(spec);
  statusBar()->showMessage("Opened " + QString::fromStdString(r.description), 4000);
  UpdateTitle();
  UpdateTransport();
  emit sourceOpened(true);
  Request();
}

void MainWindow::GoToFrame(int frame) {
  if (frame_count_ > 0) frame = std::clamp(frame, 0, frame_count_ - 1);
  frame = std::max(0, frame);
  if (last_pair_ && !laser_pairs()) last_pair_.reset();  // a step leaves the held pair
  if (frame == frame_ && shown_ && shown_->frame == frame && shown_->pair_serial == 0) return;
  frame_ = frame;
  UpdateTransport();
  Request();
}

void MainWindow::SetPlaying(bool playing) {
  playing_ = playing;
  play_button_->setText(playing ? "Pause" : "Play");
  if (!playing) {
    play_timer_->stop();
    return;
  }
  const QString s = speed_->currentText();
  const double speed = s == "max" ? 0 : s.chopped(1).toDouble();
  play_timer_->start(speed > 0 ? int(1000.0 / (fps_ * speed)) : 0);
}

void MainWindow::PlayTick() {
  if (!idle()) return;  // pace to the pipeline: never skip a frame while playing
  if (frame_count_ > 0 && frame_ >= frame_count_ - 1) {
    if (loop_->isChecked()) {
      GoToFrame(0);
    } else {
      SetPlaying(false);
    }
    return;
  }
  GoToFrame(frame_ + 1);
}

void MainWindow::UpdateTransport() {
  const int last = std::max(0, frame_count_ - 1);
  {
    const QSignalBlocker a(timeline_), b(goto_);
    timeline_->setRange(0, last);
    timeline_->setValue(frame_);
    goto_->setRange(0, frame_count_ > 0 ? last : 1 << 30);
    goto_->setValue(frame_);
  }
  // Frames count from 0: "of 432" for frames 0-431 (not "/ 431", read as 431 frames).
  frame_label_->setText(frame_count_ > 0 ? QString("of %1").arg(frame_count_) : "of ?");
  frame_label_->setToolTip(frame_count_ > 0 ? QString("frames 0 to %1").arg(last) : QString("length not known yet"));
}

void MainWindow::Request() {
  // The metrics panel recomputes only when a parameter changed, not on a frame step.
  const std::vector<double> values = ParamValues(config_.detector);
  if (values != metrics_params_) {
    metrics_params_ = values;
    metrics_->SetParams(config_.detector);
  }
  if (source_.isEmpty()) return;
  WorkRequest r;
  r.serial = next_serial_++;
  r.frame = frame_;
  r.params = config_.detector;
  r.fit = options_.frame_fit;
  if (use_laser_->isChecked() && source_.startsWith("sim:"))
    r.laser = config_.calibration ? config_.calibration->model : SimTrueModel();
  if (last_pair_) {  // the rig's laser pair: analysed with the config's calibration
    r.pair = last_pair_;
    r.laser = config_.calibration ? config_.calibration->model : SimTrueModel();
  }
  r.requested = std::chrono::steady_clock::now();
  requested_serial_ = r.serial;
  requested_at_ = r.requested;
  worker_->Submit(r);
}

bool MainWindow::idle() const {
  return !worker_->busy() && shown_ && shown_->serial == requested_serial_;
}

void MainWindow::OnResult(std::shared_ptr<WorkResult> r) {
  if (r->serial < (shown_ ? shown_->serial : 0)) return;  // an older answer overtaken
  if (r->read.status != FrameRead::Status::kFrame) {
    if (r->read.status == FrameRead::Status::kEnd && r->frame_count >= 0) {
      frame_count_ = r->frame_count;  // the video was shorter than its header said
      if (frame_ >= frame_count_) {
        frame_ = std::max(0, frame_count_ - 1);
        UpdateTransport();
        Request();
        return;
      }
    }
    ShowError(
        QString("Frame %1: %2")
            .arg(r->frame)
            .arg(r->read.error.empty() ? "no such frame" : QString::fromStdString(r->read.error)));
    SetPlaying(false);
    shown_ = r;
    emit resultShown(r->serial);
    return;
  }
  if (frame_count_ != r->frame_count && r->frame_count >= 0) {
    frame_count_ = r->frame_count;
    UpdateTransport();
  }
  const auto now = std::chrono::steady_clock::now();
  if (last_shown_ != SteadyTime{}) {
    intervals_.push_back(Ms(last_shown_, now));
    if (intervals_.size() > 30) intervals_.erase(intervals_.begin());
  }
  last_shown_ = now;
  shown_ = r;
  if (QString::fromStdString(r->read.name) != shown_name_) {
    shown_name_ = QString::fromStdString(r->read.name);
    UpdateTitle();
  }
  if (!banner_->isHidden() && banner_->text().startsWith("Frame ")) ClearError();
  UpdatePanes();
  UpdateTiming();
  RecordShown();
  emit resultShown(r->serial);
}

void MainWindow::OnPainted(quint64 serial) {
  if (!shown_ || serial != shown_->serial || reported_serial_ == serial) return;
  for (ImageView* p : panes_)
    if (p->paint_serial() != serial) return;
  // Every pane shows this result: the latency from the request to here is what a user sees.
  reported_serial_ = serial;
  last_latency_ms_ = Ms(shown_->requested, std::chrono::steady_clock::now());
  latencies_.push_back(last_latency_ms_);
  if (latencies_.size() > 50) latencies_.erase(latencies_.begin());
  UpdateTiming();
  emit repainted(serial, last_latency_ms_);
}

void MainWindow::UpdateTiming() {
  if (!shown_) return;
  const auto& t = shown_->result.timings;
  timing_->setRowCount(int(t.size()) + 4);
  int row = 0;
  auto put = [&](const QString& name, double ms, int decimals = 2) {
    timing_->setItem(row, 0, new QTableWidgetItem(name));
    timing_->setItem(row, 1, new QTableWidgetItem(QString::number(ms, 'f', decimals)));
    ++row;
  };
  for (const StageTime& s : t) put(QString::fromStdString(s.stage), s.ms);
  put("pipeline total", shown_->result.total_ms);
  put("request to result", Ms(shown_->requested, shown_->done));
  put("slider to repaint (median)", Median(latencies_));
  const double interval = Median(intervals_);
  put("frames per second", interval > 0 ? 1000.0 / interval : 0, 1);
  // Paused, the rate of the last playback would count down as nothing new arrives: say so.
  if (!playing_) timing_->item(row - 1, 1)->setText("paused");
}

// --- parameters and configuration ---------------------------------------------------------

void MainWindow::ApplyParams(const DetectorParams& params) {
  // An undo, redo, preset or reset is one step: the metrics compare with the state before it.
  if (ParamValues(params) != ParamValues(config_.detector)) metrics_->SetBaseline(config_.detector);
  config_.detector = params;
  panel_->SetParams(params);
  Request();
}

void MainWindow::SetParam(const QString& key, double value) {
  const ParamSpec* spec = FindParam(key.toStdString());
  if (!spec) return;
  const double old = spec->get(config_.detector);
  if (old == value) return;
  DetectorParams p = config_.detector;
  spec->set(p, value);
  ApplyParams(p);
  undo_.push(new ParamCommand(key, old, value, [this](const QString& k, double v) {
    DetectorParams q = config_.detector;
    FindParam(k.toStdString())->set(q, v);
    ApplyParams(q);
  }));
}

bool MainWindow::LoadConfig(const QString& path, QString* error) {
  Config base;
  base.detector = MakePreset(Preset::kDefault);
  const ConfigLoad load = LoadConfigFile(path.toStdString(), base);
  if (!load.config) {
    QStringList all;
    for (const std::string& e : load.errors) all << QString::fromStdString(e);
    *error = all.join("\n");
    return false;
  }
  undo_.push(new ParamsCommand<DetectorParams>(
      "open " + QFileInfo(path).fileName(), config_.detector, load.config->detector,
      [this](const DetectorParams& p) { ApplyParams(p); }));
  if (load.config->calibration) config_.calibration = load.config->calibration;
  config_.devices = load.config->devices;
  config_.glove_patterns = load.config->glove_patterns;
  devices_window_->SetConfig(config_, true);
  config_path_ = path;
  undo_.setClean();
  UpdateTitle();
  return true;
}

bool MainWindow::SaveConfig(const QString& path, QString* error) {
  std::string e;
  if (!SaveConfigFile(path.toStdString(), config_, &e)) {
    *error = QString::fromStdString(e);
    return false;
  }
  config_path_ = path;
  undo_.setClean();
  config_dirty_ = false;
  UpdateTitle();
  statusBar()->showMessage("Saved " + path, 4000);
  return true;
}

bool MainWindow::ExportForHeadless(const QString& config_path, QString* command, QString* error) {
  if (!SaveConfig(config_path, error)) return false;
  auto quote = [](const QString& s) {
    static const QRegularExpression plain("^[A-Za-z0-9_./:=+-]+$");
    return plain.match(s).hasMatch() ? s : "'" + QString(s).replace("'", "'\\''") + "'";
  };
  const QString binary = options_.binary.isEmpty() ? QCoreApplication::applicationFilePath() : options_.binary;
  QString c = quote(binary) + " --no-gui --config " + quote(QFileInfo(config_path).absoluteFilePath());
  if (!source_.isEmpty()) {
    const QString src =
        source_.startsWith("sim:") ? source_ : QFileInfo(source_).absoluteFilePath();
    c += " --source " + quote(src);
  }
  c += QString(" --frame-fit ") + ToString(options_.frame_fit);
  if (options_.sim.sim_seed) c += " --sim-seed " + QString::number(options_.sim.sim_seed);
  if (options_.sim.sim_speed > 0) c += " --sim-speed " + QString::number(options_.sim.sim_speed);
  c += " --out results.jsonl";
  *command = c;
  return true;
}

void MainWindow::UpdateTitle() {
  const QString name =
      config_path_.isEmpty() ? "untitled config" : QFileInfo(config_path_).fileName();
  setWindowModified(!undo_.isClean() || config_dirty_);
  // A folder's current image by name, so a missed door in the metrics list can be found again.
  const QString shown = source_.isEmpty() ? "no source" : shown_name_.isEmpty() ? source_ : source_ + " : " + shown_name_;
  setWindowTitle(QString("%1[*] - %2 - lintel").arg(name, shown));
}

bool MainWindow::MaybeSave() {
  if (undo_.isClean() && !config_dirty_) return true;
  const auto answer =
      QMessageBox::question(this, "Unsaved parameters",
                            "The parameters have changed since the config was saved. Save them?",
                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Discard) return true;
  QString path = config_path_;
  if (path.isEmpty())
    path = QFileDialog::getSaveFileName(this, "Save config", "lintel.json", "Config (*.json)");
  if (path.isEmpty()) return false;
  QString error;
  if (!SaveConfig(path, &error)) {
    ShowError(error);
    return false;
  }
  return true;
}

std::optional<DetectorParams> MainWindow::PresetParams(const QString& name) {
  if (auto builtin = PresetFromString(name.toStdString())) return MakePreset(*builtin);
  const ConfigLoad load = LoadConfigFile((PresetDir() + "/" + name + ".json").toStdString(), config_);
  if (!load.config) {
    ShowError(QString::fromStdString(load.errors.empty() ? "cannot load preset" : load.errors.front()));
    return std::nullopt;
  }
  return load.config->detector;
}

void MainWindow::LoadPreset(const QString& name) {
  const std::optional<DetectorParams> preset = PresetParams(name);
  if (!preset) return;
  const DetectorParams p = *preset;
  undo_.push(new ParamsCommand<DetectorParams>("preset " + name, config_.detector, p,
                                               [this](const DetectorParams& q) { ApplyParams(q); }));
}

bool MainWindow::StartRecording(const QString& path, QString* error) {
  if (recorder_) {
    *error = "Already recording to " + record_path_;
    return false;
  }
  std::string why;
  recorder_ = loop::RecordingWriter::Open(path.toStdString(), &why);
  if (!recorder_) {
    *error = "Cannot record to " + path + ": " + QString::fromStdString(why);
    record_button_->setChecked(false);
    return false;
  }
  recorder_->Header({ConfigToJson(config_), devices_window_->hub()->now_s(), source_.toStdString()});
  record_path_ = path;
  recorded_frames_ = 0;
  last_recorded_frame_ = -1;
  record_button_->setChecked(true);
  record_button_->setText("Stop (0)");
  RecordShown();  // the frame on screen now is the first
  return true;
}

bool MainWindow::StopRecording(QString* error) {
  if (!recorder_) return true;
  std::string why;
  const bool ok = recorder_->Close(&why);
  recorder_.reset();
  record_button_->setChecked(false);
  record_button_->setText("Record");
  if (!ok) {
    *error = "Recording " + record_path_ + " failed: " + QString::fromStdString(why) +
             " (what was written is in " + record_path_ + ".partial)";
    return false;
  }
  statusBar()->showMessage(QString("Recorded %1 frames to %2 (File > Open opens it as a source)")
                               .arg(recorded_frames_)
                               .arg(record_path_),
                           10000);
  return true;
}

void MainWindow::RecordShown() {
  if (!recorder_ || !shown_ || shown_->read.status != FrameRead::Status::kFrame) return;
  if (shown_->pair_serial > 0) return;  // laser pairs are recorded whole (RecordPair)
  if (shown_->frame == last_recorded_frame_) return;  // a parameter change, not a new frame
  last_recorded_frame_ = shown_->frame;
  DeviceHub* hub = devices_window_->hub();
  const devices::ControllerState& c = hub->controller().state();
  loop::StepInput in;
  in.now_s = hub->now_s();
  in.frame = loop::CameraFrame{in.now_s, recorded_frames_, shown_->camera.image.clone()};
  in.devices.controller_ok = hub->controller_link().status == LinkStatus::kConnected;
  in.devices.glove_ok = hub->glove_link().status == LinkStatus::kConnected;
  in.devices.laser_on = c.laser;
  in.devices.pan = c.pan.value_or(180);
  in.devices.last_report_s = in.now_s;
  recorder_->Step(in);
  ++recorded_frames_;
  record_button_->setText(QString("Stop (%1)").arg(recorded_frames_));
}

bool MainWindow::stop_banner_shown() const { return !stop_banner_->isHidden(); }

void MainWindow::SetLabelMode(bool on) {
  if (label_action_->isChecked() != on) label_action_->setChecked(on);
  label_mode_->SetActive(on);
  undo_group_.setActiveStack(on ? &label_undo_ : &undo_);
  if (on) {
    SetPlaying(false);  // labels are drawn on a still frame
    if (auto* dock = findChild<QDockWidget*>("dock-labels")) {
      dock->show();
      dock->raise();
    }
  }
  statusBar()->showMessage(on ? "Label mode: drag a box on the Original or Doors pane (Edit > Labels for the keys)"
                              : "Label mode off",
                           6000);
}

void MainWindow::AttachMetrics(const QString& spec, const QString& labels_dir, int max_frames, int first,
                               int last) {
  if (spec.startsWith("sim:")) {
    metrics_->AttachSim(spec, max_frames);
  } else if (QFileInfo(labels_dir).isFile()) {  // a video labels file: the spec is the video
    metrics_->AttachVideo(spec, labels_dir, options_.frame_fit, first, last);
    // The labels drawn on the panes are the ones scored (unless some are being edited).
    video_labels_ = {spec, labels_dir};
    if (spec == source_ && !label_mode_->dirty() && label_mode_->path() != labels_dir) {
      QString error;
      if (!label_mode_->Open(labels_dir, &error)) ShowError(error);
    }
  } else {
    const QString labels =
        labels_dir.isEmpty() ? QString::fromStdString(GuessLabelsDir(spec.toStdString())) : labels_dir;
    metrics_->AttachImages(spec, labels, options_.frame_fit);
  }
  metrics_params_.clear();
  metrics_->SetParams(config_.detector);
  if (auto* dock = findChild<QDockWidget*>("dock-metrics")) {
    dock->show();
    dock->raise();
  }
}

TuneDialog* MainWindow::OpenTuneDialog() {
  auto set = metrics_->set();
  if (!set) {
    ShowError("Attach a labelled set to the metrics panel first (Metrics > Attach)");
    return nullptr;
  }
  if (tune_dialog_ && tune_dialog_->running()) {
    tune_dialog_->raise();
    return tune_dialog_;
  }
  delete tune_dialog_;
  tune_dialog_ = new TuneDialog(set, config_.detector, PresetDir(), this);
  connect(tune_dialog_, &TuneDialog::presetReady, this, [this](const QString& name) {
    RefreshPresets();
    LoadPreset(name);
    statusBar()->showMessage("Loaded the tuned parameters as preset " + name, 6000);
  });
  tune_dialog_->show();
  return tune_dialog_;
}

QString MainWindow::PresetDir() const {
  return QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation) + "/presets";
}

void MainWindow::RefreshPresets() {
  QStringList names;
  for (const QFileInfo& f : QDir(PresetDir()).entryInfoList({"*.json"}, QDir::Files, QDir::Name))
    names << f.completeBaseName();
  panel_->SetUserPresets(names);
  metrics_->SetBaselineChoices(QStringList{"default", "thesis"} + names);
}

// --- errors, recent, settings, drag and drop ------------------------------------------

void MainWindow::ShowError(const QString& message) {
  banner_->setText(message);
  banner_->show();
}

void MainWindow::ClearError() {
  banner_->clear();
  banner_->hide();
}

QString MainWindow::error_text() const { return banner_->isHidden() ? QString() : banner_->text(); }

void MainWindow::RememberRecent(const QString& spec) {
  QSettings s;
  QStringList recent = s.value("recent").toStringList();
  recent.removeAll(spec);
  recent.prepend(spec);
  while (recent.size() > 10) recent.removeLast();
  s.setValue("recent", recent);
  RebuildRecentMenu();
}

void MainWindow::RebuildRecentMenu() {
  recent_menu_->clear();
  for (const QString& spec : QSettings().value("recent").toStringList())
    recent_menu_->addAction(spec, this, [this, spec] { OpenSource(spec); });
  recent_menu_->setEnabled(!recent_menu_->isEmpty());
}

void MainWindow::SaveSettings() {
  QSettings s;
  s.setValue("geometry", saveGeometry());
  s.setValue("state", saveState());
  s.setValue("source", source_);
  s.setValue("frame", frame_);
  s.setValue("config", QString::fromStdString(ConfigToJson(config_)));
  s.setValue("config_path", config_path_);
}

void MainWindow::RestoreSettings() {
  QSettings s;
  restoreGeometry(s.value("geometry").toByteArray());
  restoreState(s.value("state").toByteArray());
  const QString json = s.value("config").toString();
  if (!json.isEmpty()) {
    const ConfigLoad load = ParseConfig(json.toStdString(), "saved settings", config_);
    if (load.config) {
      config_ = *load.config;
      panel_->SetParams(config_.detector);
      devices_window_->SetConfig(config_, true);
    }
  }
  config_path_ = s.value("config_path").toString();
  const QString source = s.value("source").toString();
  if (!source.isEmpty()) {
    restore_frame_ = std::max(0, s.value("frame").toInt());
    OpenSource(source);
  }
}

RunWindow* MainWindow::run_window() {
  if (!run_window_) run_window_ = new RunWindow(this);
  return run_window_;
}

void MainWindow::BuildDevices() {
  devices_window_ = new DevicesWindow(this);
  DeviceHub* hub = devices_window_->hub();
  connect(hub, &DeviceHub::stoppedChanged, stop_banner_, &QWidget::setVisible);
  connect(stop_banner_->findChild<QPushButton*>("stop-reset"), &QPushButton::clicked, hub, &DeviceHub::ResetStop);
  connect(devices_window_, &DevicesWindow::devicesChanged, this, [this](const devices::DevicesConfig& d) {
    config_.devices = d;
    config_dirty_ = true;
    UpdateTitle();
  });
  connect(devices_window_, &DevicesWindow::glovePatternsChanged, this, [this](const devices::GlovePatterns& p) {
    config_.glove_patterns = p;
    config_dirty_ = true;
    UpdateTitle();
  });
  connect(devices_window_, &DevicesWindow::useAsSource, this, &MainWindow::OpenSource);
  connect(devices_window_, &DevicesWindow::simulatedDevicesStarted, this, [this](const QString& dir) {
    // The synthetic camera now follows the simulated pan/tilt and laser.
    options_.sim.sim_link = dir.toStdString();
    if (source_.startsWith("sim:")) OpenSource(source_);
  });
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  // Enter in a number field commits it and hands the keyboard back to the panes, so Left and
  // Right step frames again (the field keeps them while it has focus).
  if (event->type() == QEvent::KeyPress) {
    const int key = static_cast<QKeyEvent*>(event)->key();
    QWidget* focus = QApplication::focusWidget();
    if ((key == Qt::Key_Return || key == Qt::Key_Enter) && focus && focus->window() == this &&
        (qobject_cast<QAbstractSpinBox*>(focus) || qobject_cast<QAbstractSpinBox*>(focus->parentWidget()))) {
      QTimer::singleShot(0, this, [this] { panes_[0]->setFocus(Qt::OtherFocusReason); });
    }
  }
  return QMainWindow::eventFilter(watched, event);
}

void MainWindow::closeEvent(QCloseEvent* e) {
  if (!MaybeSave()) {
    e->ignore();
    return;
  }
  QString error;
  if (!StopRecording(&error)) QMessageBox::warning(this, "Recording", error);
  devices_window_->close();
  if (options_.restore_settings) SaveSettings();
  e->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  const QList<QUrl> urls = e->mimeData()->urls();
  if (urls.isEmpty() || !urls.front().isLocalFile()) return;
  const QString path = urls.front().toLocalFile();
  if (path.endsWith(".json", Qt::CaseInsensitive)) {
    QString error;
    if (!LoadConfig(path, &error)) ShowError(error);
  } else {
    OpenSource(path);
  }
}

}  // namespace lintel
