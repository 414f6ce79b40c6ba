// The main window: construction, sources, parameters and configuration. Its menus, transport
// and presets are in main_window_{menus,transport,presets}.cpp, layouts in main_window_layout.cpp,
// the rig in main_window_rig.cpp, pane drawing in panes.cpp, bookmarks in bookmarks_snapshots.cpp.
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
#include "app/gui/metrics_panel.h"
#include "app/gui/param_command.h"
#include "app/gui/rig_pairs.h"
#include "app/gui/run_window.h"
#include "app/gui/screen_fit.h"
#include "app/gui/speech_panel.h"
#include "app/gui/stop_banner.h"
#include "app/gui/tune_dialog.h"
#include "app/gui/ui_post.h"
#include "core/detect/result_json.h"
#include "core/params/param_table.h"
#include "core/record/recording.h"
#include "core/sim/scene_json.h"
#include "core/simlab/sim_capture.h"
#include "resources/resources.h"
#include "widgets/colours.h"
#include "widgets/icons.h"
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
  area->setMinimumWidth(page->minimumSizeHint().width() +
                        area->verticalScrollBar()->sizeHint().width());
  return area;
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
  QApplication::setPalette(DarkPalette());
}

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
  InitResources();  // the icons, also for windows made without RunGui (the QtTests)
  doc_.config.detector = MakePreset(Preset::kDefault);
  setAcceptDrops(true);
  FitToScreen(this, {1400, 900});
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
      [this](std::shared_ptr<WorkResult> r) { PostToUi(this, [this, r] { OnResult(r); }); },
      [this](OpenResult r) { PostToUi(this, [this, r] { OnOpened(r); }); });
  qApp->installEventFilter(this);
  RefreshPresets();
  // First start (no saved layout yet): the default layout, fitted to the screen's width. The
  // range plot gets a fifth of the height, the panes the rest.
  FitDocksToWidth();
  FitToScreen(this, {1400, 900});  // again: the three columns grew it to their minimum width
  if (QDockWidget* range = findChild<QDockWidget*>("dock-range"))
    resizeDocks({range}, {std::clamp(height() / 5, 140, 240)}, Qt::Vertical);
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
  banner_->setStyleSheet("QLabel { background: " + ToneColour(Tone::kError).name() +
                         "; color: white; padding: 6px; border-radius: 3px; }");
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  banner_->hide();
  v->addWidget(banner_);
  // After an emergency stop, until Reset: the rig is latched (laser off, servos held).
  QPushButton* reset = nullptr;
  stop_banner_ = MakeStopBanner(
      "stop-banner", "stop-reset",
      "<b>STOPPED</b>: emergency stop. Laser off, servos held, glove stopped; device commands are "
      "refused until Reset.",
      &reset, central);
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

void MainWindow::BuildDocks() {
  QDockWidget* params = BuildParametersDock();
  QDockWidget* metrics_dock = BuildMetricsDock();
  undo_group_.addStack(&undo_);
  undo_group_.addStack(&label_undo_);
  undo_group_.setActiveStack(&undo_);
  QDockWidget* labels_dock = BuildLabelsDock();
  QDockWidget* cal = BuildCalibrationDock();
  tabifyDockWidget(params, cal);
  tabifyDockWidget(params, metrics_dock);
  tabifyDockWidget(params, labels_dock);
  params->raise();
  BuildRangeDock();
  QDockWidget* timing = BuildTimingDock();
  QDockWidget* marks = BuildBookmarksDock();
  tabifyDockWidget(timing, marks);  // one column for both, the panes get the room
  timing->raise();
  resizeDocks({timing, params}, {260, 380}, Qt::Horizontal);
}

QDockWidget* MainWindow::BuildParametersDock() {
  auto* params = new QDockWidget("Parameters", this);
  params->setObjectName("dock-parameters");
  panel_ = new ParamPanel(params);
  params->setWidget(panel_);
  addDockWidget(Qt::RightDockWidgetArea, params);
  connect(panel_, &ParamPanel::liveChange, this, [this](const QString& key, double v) {
    if (!edit_.dragging) {  // a drag starts: its metrics are measured against the values before it
      edit_.dragging = true;
      metrics_->SetBaseline(doc_.config.detector);
    }
    DetectorParams p = doc_.config.detector;
    FindParam(key.toStdString())->set(p, v);
    doc_.config.detector = p;
    Request();
  });
  connect(panel_, &ParamPanel::committed, this, [this](const QString& key, double old, double now) {
    if (!edit_.dragging) {  // a typed value: no live changes came first
      DetectorParams before = doc_.config.detector;
      FindParam(key.toStdString())->set(before, old);
      metrics_->SetBaseline(before);
    }
    edit_.dragging = false;
    undo_.push(new ParamCommand(key, old, now, [this](const QString& k, double v) {
      DetectorParams p = doc_.config.detector;
      FindParam(k.toStdString())->set(p, v);
      ApplyParams(p);
    }));
  });
  connect(panel_, &ParamPanel::resetAllRequested, this, [this] {
    undo_.push(new ParamsCommand<DetectorParams>(
        "reset all", doc_.config.detector, MakePreset(Preset::kDefault),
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
    if (!SaveConfigFile((PresetDir() + "/" + name + ".json").toStdString(), doc_.config, &error)) {
      ShowError(QString::fromStdString(error));
      return;
    }
    RefreshPresets();
    statusBar()->showMessage("Saved preset " + name, 4000);
  });

  return params;
}

QDockWidget* MainWindow::BuildMetricsDock() {
  auto* metrics_dock = new QDockWidget("Metrics", this);
  metrics_dock->setObjectName("dock-metrics");
  metrics_ = new MetricsPanel(metrics_dock);
  metrics_dock->setWidget(Scrolled(metrics_));
  addDockWidget(Qt::RightDockWidgetArea, metrics_dock);
  connect(metrics_, &MetricsPanel::jumpTo, this, [this](const QString& spec, int index) {
    if (spec == opened_.source) {
      GoToFrame(index);
    } else {
      transport_.restore_frame = index;
      OpenSource(spec);
    }
  });
  connect(metrics_, &MetricsPanel::tuneRequested, this, [this] { OpenTuneDialog(); });
  connect(metrics_, &MetricsPanel::baselineRequested, this, [this](const QString& name) {
    if (name.isEmpty()) {
      metrics_->Unpin();
      metrics_->SetBaseline(doc_.config.detector);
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
    const QString labels = QFileDialog::getOpenFileName(this, "Video labels for " + opened_.source,
                                                        QFileInfo(opened_.source).path(),
                                                        "Video labels (*.jsonl);;All files (*)");
    if (!labels.isEmpty()) AttachMetrics(opened_.source, labels);
  });
  connect(metrics_, &MetricsPanel::attachSimRequested, this, [this] {
    QStringList names;
    for (const std::string& scene : sim::BuiltinSceneNames())
      names << QString::fromStdString(scene);
    bool ok = false;
    const QString name =
        QInputDialog::getItem(this, "Attach synthetic scene", "Scene:", names, 0, false, &ok);
    if (ok) AttachMetrics("sim:" + name);
  });

  return metrics_dock;
}

QDockWidget* MainWindow::BuildLabelsDock() {
  auto* labels_dock = new QDockWidget("Labels", this);
  labels_dock->setObjectName("dock-labels");
  label_mode_ = new LabelMode({panes_[0], panes_[3]}, &label_undo_, this);
  labels_dock->setWidget(label_mode_->MakePanel(labels_dock));
  addDockWidget(Qt::RightDockWidgetArea, labels_dock);
  connect(label_mode_, &LabelMode::changed, this, [this] {
    panes_[0]->update();
    panes_[3]->update();
  });
  // Saving over the labels the metrics panel scores against asks first (they are the reference
  // every figure is counted on); the replaced version is kept as FILE.bak either way.
  label_mode_->confirm_overwrite = [this](const QString& path) {
    const auto set = metrics_->set();
    if (!set || QFileInfo(QString::fromStdString(set->labels_dir)) != QFileInfo(path)) return true;
    return QMessageBox::question(
               this, "Replace the reference labels?",
               path +
                   " holds the labels the metrics panel scores against. Replace them with "
                   "these edits? (The current file is kept as " +
                   QFileInfo(path).fileName() + ".bak.)",
               QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel) == QMessageBox::Yes;
  };
  connect(label_mode_, &LabelMode::jumpTo, this, &MainWindow::GoToFrame);
  connect(label_mode_, &LabelMode::message, this,
          [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  connect(label_mode_, &LabelMode::saved, this, [this](const QString& path) {
    // The metrics follow the labels at once: the set is re-read from what was just saved.
    AttachMetrics(opened_.source, path);
    statusBar()->showMessage("Labels saved to " + path + "; the metrics panel scores them", 8000);
  });
  connect(label_mode_, &LabelMode::opened, this, [this](const QString& path) {
    AttachMetrics(opened_.source, path);
    statusBar()->showMessage("Labels opened from " + path + "; the metrics panel scores them",
                             8000);
  });

  return labels_dock;
}

QDockWidget* MainWindow::BuildCalibrationDock() {
  auto* cal = new QDockWidget("Calibration", this);
  cal->setObjectName("dock-calibration");
  calibration_page_ = new CalibrationPage(cal);
  cal->setWidget(Scrolled(calibration_page_));
  addDockWidget(Qt::RightDockWidgetArea, cal);
  connect(calibration_page_, &CalibrationPage::saveRequested, this,
          [this](const LaserCalibration& c) {
            doc_.config.calibration = c;
            doc_.dirty = true;
            UpdateTitle();
            statusBar()->showMessage(
                "Calibration saved into the config (File > Save config writes it to disk)", 8000);
            Request();
          });
  return cal;
}

QDockWidget* MainWindow::BuildRangeDock() {
  auto* range = new QDockWidget("Range", this);
  range->setObjectName("dock-range");
  range_ = new RangePlot(range);
  range->setWidget(range_);
  addDockWidget(Qt::BottomDockWidgetArea, range);

  return range;
}

QDockWidget* MainWindow::BuildTimingDock() {
  auto* timing = new QDockWidget("Timing", this);
  timing->setObjectName("dock-timing");
  timing_ = new QTableWidget(timing);
  timing_->setColumnCount(2);
  timing_->setHorizontalHeaderLabels({"stage", "ms"});
  timing_->verticalHeader()->hide();
  timing_->horizontalHeader()->setStretchLastSection(true);
  // Whole stage names on one line each: the name column is fitted to its longest whenever a
  // name changes (UpdateTiming), not measured again on every new time (ResizeToContents
  // re-measured all rows each refresh).
  timing_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Interactive);
  timing_->setWordWrap(false);
  timing_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  timing->setWidget(timing_);
  addDockWidget(Qt::LeftDockWidgetArea, timing);

  return timing;
}

QDockWidget* MainWindow::BuildBookmarksDock() {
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
  return marks;
}

// --- sources and transport ----------------------------------------------------------------

void MainWindow::OpenSource(const QString& spec) {
  SetPlaying(false);
  if (laser_pairs()) SetLaserPairs(false);
  rig_.last_pair.reset();
  rig_.camera_released = false;
  opened_.pending = spec;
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
  if (spec != opened_.source) {
    transport_.frame = std::exchange(transport_.restore_frame, 0);  // the saved frame, once
    label_mode_->SetSource(spec, QFileInfo(spec).isDir(),
                           opened_.video_labels.first == spec ? opened_.video_labels.second : "");
    label_undo_.clear();
  }
  opened_.source = spec;
  ShowRangeForSource(spec);
  transport_.frame_count = r.frame_count;
  transport_.fps = 15;
  if (spec.startsWith("sim:")) {
    if (auto scene = sim::ResolveScene(spec.mid(4).toStdString()).scene)
      transport_.fps = scene->camera.fps;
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
  if (transport_.frame_count > 0) frame = std::clamp(frame, 0, transport_.frame_count - 1);
  frame = std::max(0, frame);
  if (rig_.last_pair && !laser_pairs()) rig_.last_pair.reset();  // a step leaves the held pair
  if (frame == transport_.frame && requests_.shown() && requests_.shown()->frame == frame &&
      requests_.shown()->pair_serial == 0)
    return;
  transport_.frame = frame;
  UpdateTransport();
  Request();
}

void MainWindow::Request() {
  // The metrics panel recomputes only when a parameter changed, not on a frame step.
  const std::vector<double> values = ParamValues(doc_.config.detector);
  if (values != edit_.metrics_params) {
    edit_.metrics_params = values;
    metrics_->SetParams(doc_.config.detector);
  }
  if (opened_.source.isEmpty()) return;
  WorkRequest r;
  r.serial = requests_.Issue();
  r.frame = transport_.frame;
  r.params = doc_.config.detector;
  r.fit = options_.frame_fit;
  if (use_laser_->isChecked() && opened_.source.startsWith("sim:"))
    r.laser = doc_.config.calibration ? doc_.config.calibration->model : SimTrueModel();
  if (rig_.last_pair) {  // the rig's laser pair: analysed with the config's calibration
    r.pair = rig_.last_pair;
    r.laser = doc_.config.calibration ? doc_.config.calibration->model : SimTrueModel();
  }
  r.requested = std::chrono::steady_clock::now();
  worker_->Submit(r);
}

bool MainWindow::idle() const { return !worker_->busy() && requests_.Settled(); }

void MainWindow::OnResult(std::shared_ptr<WorkResult> r) {
  if (requests_.Overtaken(*r)) return;  // an older answer overtaken
  if (r->read.status != FrameRead::Status::kFrame) {
    if (r->read.status == FrameRead::Status::kEnd && r->frame_count >= 0) {
      transport_.frame_count = r->frame_count;  // the video was shorter than its header said
      if (transport_.frame >= transport_.frame_count) {
        transport_.frame = std::max(0, transport_.frame_count - 1);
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
    requests_.Shown(r, std::chrono::steady_clock::now(), /*counted=*/false);
    emit resultShown(r->serial);
    return;
  }
  if (transport_.frame_count != r->frame_count && r->frame_count >= 0) {
    transport_.frame_count = r->frame_count;
    UpdateTransport();
  }
  requests_.Shown(r, std::chrono::steady_clock::now());
  if (QString::fromStdString(r->read.name) != opened_.shown_name) {
    opened_.shown_name = QString::fromStdString(r->read.name);
    UpdateTitle();
  }
  if (!banner_->isHidden() && banner_->text().startsWith("Frame ")) ClearError();
  UpdatePanes();
  // Painted now, not at the next update request: Qt paces update() with a timer of its own
  // (QT_QPA_UPDATE_IDLE_TIME, 5 ms), which would add up to 5 ms to every slider step. Each
  // pane repaints its own rectangle; a hidden one (another layout) is skipped by Qt.
  for (ImageView* p : panes_) p->repaint();
  ScheduleTiming();
  RecordShown();
  emit resultShown(r->serial);
}

void MainWindow::OnPainted(quint64 serial) {
  if (!requests_.shown() || serial != requests_.shown()->serial) return;
  for (ImageView* p : panes_)
    if (p->paint_serial() != serial) return;
  // Every pane shows this result: the latency from the request to here is what a user sees.
  const auto latency = requests_.Painted(serial, std::chrono::steady_clock::now());
  if (!latency) return;
  ScheduleTiming();
  emit repainted(serial, *latency);
}

void MainWindow::ScheduleTiming() {
  // The table is read by a person, a few times a second at most; refreshed with every result
  // it was a repaint of its own between a slider step and the panes showing it.
  // The first result after a quiet spell shows at once; a stream of them (a drag, playback)
  // at most every 200 ms, the last one always.
  if (!timing_timer_) {
    timing_timer_ = new QTimer(this);
    timing_timer_->setSingleShot(true);
    timing_timer_->setInterval(200);
    connect(timing_timer_, &QTimer::timeout, this, [this] {
      UpdateTiming();
      requests_.table_changed().start();
    });
  }
  if (timing_timer_->isActive()) return;
  if (!requests_.table_changed().isValid() || requests_.table_changed().elapsed() >= 200) {
    UpdateTiming();
    requests_.table_changed().start();
  } else {
    timing_timer_->start();
  }
}

void MainWindow::UpdateTiming() {
  if (!requests_.shown()) return;
  const auto& t = requests_.shown()->result.timings;
  timing_->setRowCount(int(t.size()) + 4);
  int row = 0;
  // Items are kept and their text changed: new items each time re-measure the name column.
  bool names_changed = false;
  auto set = [&](int column, const QString& text) {
    if (QTableWidgetItem* item = timing_->item(row, column)) {
      if (item->text() == text) return;
      item->setText(text);
    } else {
      timing_->setItem(row, column, new QTableWidgetItem(text));
    }
    names_changed |= column == 0;
  };
  auto put = [&](const QString& name, double ms, int decimals = 2) {
    set(0, name);
    set(1, QString::number(ms, 'f', decimals));
    ++row;
  };
  for (const StageTime& s : t) put(QString::fromStdString(s.stage), s.ms);
  put("pipeline total", requests_.shown()->result.total_ms);
  put("request to result", requests_.ShownWorkMs());
  put("slider to repaint (median)", requests_.MedianLatencyMs());
  const double interval = requests_.MedianIntervalMs();
  put("frames per second", interval > 0 ? 1000.0 / interval : 0, 1);
  // Paused, the rate of the last playback would count down as nothing new arrives: say so.
  if (!transport_.playing) timing_->item(row - 1, 1)->setText("paused");
  if (names_changed) timing_->resizeColumnToContents(0);
}

// --- parameters and configuration ---------------------------------------------------------

void MainWindow::ApplyParams(const DetectorParams& params) {
  // An undo, redo, preset or reset is one step: the metrics compare with the state before it.
  if (ParamValues(params) != ParamValues(doc_.config.detector))
    metrics_->SetBaseline(doc_.config.detector);
  doc_.config.detector = params;
  panel_->SetParams(params);
  if (devices_window_) devices_window_->speech_panel()->SetParams(params.notify);
  if (run_window_) run_window_->SetNotify(params.notify);
  Request();
}

void MainWindow::SetParam(const QString& key, double value) {
  const ParamSpec* spec = FindParam(key.toStdString());
  if (!spec) return;
  const double old = spec->get(doc_.config.detector);
  if (old == value) return;
  DetectorParams p = doc_.config.detector;
  spec->set(p, value);
  ApplyParams(p);
  undo_.push(new ParamCommand(key, old, value, [this](const QString& k, double v) {
    DetectorParams q = doc_.config.detector;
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
      "open " + QFileInfo(path).fileName(), doc_.config.detector, load.config->detector,
      [this](const DetectorParams& p) { ApplyParams(p); }));
  if (load.config->calibration) doc_.config.calibration = load.config->calibration;
  doc_.config.devices = load.config->devices;
  doc_.config.glove_patterns = load.config->glove_patterns;
  devices_window_->SetConfig(doc_.config, true);
  doc_.path = path;
  undo_.setClean();
  UpdateTitle();
  return true;
}

bool MainWindow::SaveConfig(const QString& path, QString* error) {
  std::string e;
  if (!SaveConfigFile(path.toStdString(), doc_.config, &e)) {
    *error = QString::fromStdString(e);
    return false;
  }
  doc_.path = path;
  undo_.setClean();
  doc_.dirty = false;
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
  const QString binary =
      options_.binary.isEmpty() ? QCoreApplication::applicationFilePath() : options_.binary;
  QString c =
      quote(binary) + " --no-gui --config " + quote(QFileInfo(config_path).absoluteFilePath());
  if (!opened_.source.isEmpty()) {
    const QString src = opened_.source.startsWith("sim:")
                            ? opened_.source
                            : QFileInfo(opened_.source).absoluteFilePath();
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
  const QString name = doc_.path.isEmpty() ? "untitled config" : QFileInfo(doc_.path).fileName();
  setWindowModified(!undo_.isClean() || doc_.dirty);
  // A folder's current image by name, so a missed door in the metrics list can be found again.
  const QString shown = opened_.source.isEmpty() ? "no source"
                        : opened_.shown_name.isEmpty()
                            ? opened_.source
                            : opened_.source + " : " + opened_.shown_name;
  setWindowTitle(QString("%1[*] - %2 - lintel").arg(name, shown));
}

bool MainWindow::MaybeSave() {
  if (undo_.isClean() && !doc_.dirty) return true;
  const auto answer =
      QMessageBox::question(this, "Unsaved parameters",
                            "The parameters have changed since the config was saved. Save them?",
                            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Discard) return true;
  QString path = doc_.path;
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

bool MainWindow::StartRecording(const QString& path, QString* error) {
  if (recording_.writer) {
    *error = "Already recording to " + recording_.path;
    return false;
  }
  std::string why;
  recording_.writer = loop::RecordingWriter::Open(path.toStdString(), &why);
  if (!recording_.writer) {
    *error = "Cannot record to " + path + ": " + QString::fromStdString(why);
    record_button_->setChecked(false);
    return false;
  }
  recording_.writer->Header(
      {ConfigToJson(doc_.config), devices_window_->hub()->now_s(), opened_.source.toStdString()});
  recording_.path = path;
  recording_.frames = 0;
  recording_.last_frame = -1;
  record_button_->setChecked(true);
  record_button_->setText("Stop (0)");
  RecordShown();  // the frame on screen now is the first
  return true;
}

bool MainWindow::StopRecording(QString* error) {
  if (!recording_.writer) return true;
  std::string why;
  const QString writing = QString::fromStdString(recording_.writer->writing_path());
  const bool ok = recording_.writer->Close(&why);
  recording_.writer.reset();
  record_button_->setChecked(false);
  record_button_->setText("Record");
  if (!ok) {
    *error = "Recording " + recording_.path + " failed: " + QString::fromStdString(why) +
             " (what was written is in " + writing + ")";
    return false;
  }
  statusBar()->showMessage(QString("Recorded %1 frames to %2 (File > Open opens it as a source)")
                               .arg(recording_.frames)
                               .arg(recording_.path),
                           10000);
  return true;
}

void MainWindow::RecordShown() {
  if (!recording_.writer || !requests_.shown() ||
      requests_.shown()->read.status != FrameRead::Status::kFrame)
    return;
  if (requests_.shown()->pair_serial > 0) return;  // laser pairs are recorded whole (RecordPair)
  if (requests_.shown()->frame == recording_.last_frame)
    return;  // a parameter change, not a new frame
  recording_.last_frame = requests_.shown()->frame;
  DeviceHub* hub = devices_window_->hub();
  const devices::ControllerState& c = hub->controller().state();
  loop::StepInput in;
  in.now_s = hub->now_s();
  in.frame =
      loop::CameraFrame{in.now_s, recording_.frames, requests_.shown()->camera.image.clone()};
  in.devices.controller_ok = hub->controller_link().status == LinkStatus::kConnected;
  in.devices.glove_ok = hub->glove_link().status == LinkStatus::kConnected;
  in.devices.laser_on = c.laser;
  in.devices.pan = c.pan.value_or(180);
  in.devices.last_report_s = in.now_s;
  recording_.writer->Step(in);
  ++recording_.frames;
  record_button_->setText(QString("Stop (%1)").arg(recording_.frames));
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
  statusBar()->showMessage(
      on ? "Label mode: drag a box on the Original or Doors pane (Edit > Labels for the keys)"
         : "Label mode off",
      6000);
}

void MainWindow::AttachMetrics(const QString& spec, const QString& labels_dir, int max_frames,
                               int first, int last) {
  if (spec.startsWith("sim:")) {
    metrics_->AttachSim(spec, max_frames);
  } else if (QFileInfo(labels_dir).isFile()) {  // a video labels file: the spec is the video
    metrics_->AttachVideo(spec, labels_dir, options_.frame_fit, first, last);
    // The labels drawn on the panes are the ones scored (unless some are being edited).
    opened_.video_labels = {spec, labels_dir};
    if (spec == opened_.source && !label_mode_->dirty() && label_mode_->path() != labels_dir) {
      QString error;
      if (!label_mode_->Open(labels_dir, &error)) ShowError(error);
    }
  } else {
    const QString labels = labels_dir.isEmpty()
                               ? QString::fromStdString(GuessLabelsDir(spec.toStdString()))
                               : labels_dir;
    metrics_->AttachImages(spec, labels, options_.frame_fit);
  }
  edit_.metrics_params.clear();
  metrics_->SetParams(doc_.config.detector);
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
  tune_dialog_ = new TuneDialog(set, doc_.config.detector, PresetDir(), this);
  connect(tune_dialog_, &TuneDialog::presetReady, this, [this](const QString& name) {
    RefreshPresets();
    LoadPreset(name);
    statusBar()->showMessage("Loaded the tuned parameters as preset " + name, 6000);
  });
  tune_dialog_->show();
  return tune_dialog_;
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
  s.setValue("source", opened_.source);
  s.setValue("frame", transport_.frame);
  s.setValue("config", QString::fromStdString(ConfigToJson(doc_.config)));
  s.setValue("config_path", doc_.path);
}

void MainWindow::RestoreSettings() {
  QSettings s;
  restoreGeometry(s.value("geometry").toByteArray());
  restoreState(s.value("state").toByteArray());
  const QString json = s.value("config").toString();
  if (!json.isEmpty()) {
    const ConfigLoad load = ParseConfig(json.toStdString(), "saved settings", doc_.config);
    if (load.config) {
      doc_.config = *load.config;
      panel_->SetParams(doc_.config.detector);
      devices_window_->SetConfig(doc_.config, true);
    }
  }
  doc_.path = s.value("config_path").toString();
  const QString source = s.value("source").toString();
  if (!source.isEmpty()) {
    transport_.restore_frame = std::max(0, s.value("frame").toInt());
    OpenSource(source);
  }
}

RunWindow* MainWindow::run_window() {
  if (!run_window_) {
    run_window_ = new RunWindow(this);
    run_window_->SetNotify(doc_.config.detector.notify);
  }
  return run_window_;
}

void MainWindow::BuildDevices() {
  devices_window_ = new DevicesWindow(this);
  DeviceHub* hub = devices_window_->hub();
  connect(hub, &DeviceHub::stoppedChanged, stop_banner_, &QWidget::setVisible);
  connect(stop_banner_->findChild<QPushButton*>("stop-reset"), &QPushButton::clicked, hub,
          &DeviceHub::ResetStop);
  connect(devices_window_, &DevicesWindow::devicesChanged, this,
          [this](const devices::DevicesConfig& d) {
            doc_.config.devices = d;
            doc_.dirty = true;
            UpdateTitle();
          });
  connect(devices_window_, &DevicesWindow::glovePatternsChanged, this,
          [this](const devices::GlovePatterns& p) {
            doc_.config.glove_patterns = p;
            doc_.dirty = true;
            UpdateTitle();
          });
  connect(devices_window_, &DevicesWindow::useAsSource, this, &MainWindow::OpenSource);
  // The Speech tab edits the notify.* parameters: one undo step each, as the sliders.
  connect(devices_window_->speech_panel(), &SpeechPanel::paramChanged, this, &MainWindow::SetParam);
  devices_window_->speech_panel()->SetParams(doc_.config.detector.notify);
  connect(devices_window_, &DevicesWindow::simulatedDevicesStarted, this,
          [this](const QString& dir) {
            // The synthetic camera now follows the simulated pan/tilt and laser.
            options_.sim.sim_link = dir.toStdString();
            if (opened_.source.startsWith("sim:")) OpenSource(opened_.source);
          });
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  // Enter in a number field commits it and hands the keyboard back to the panes, so Left and
  // Right step frames again (the field keeps them while it has focus).
  if (event->type() == QEvent::KeyPress) {
    const int key = static_cast<QKeyEvent*>(event)->key();
    QWidget* focus = QApplication::focusWidget();
    if ((key == Qt::Key_Return || key == Qt::Key_Enter) && focus && focus->window() == this &&
        (qobject_cast<QAbstractSpinBox*>(focus) ||
         qobject_cast<QAbstractSpinBox*>(focus->parentWidget()))) {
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
