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
  QApplication::setPalette(DarkPalette());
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
  InitResources();  // the icons, also for windows made without RunGui (the QtTests)
  config_.detector = MakePreset(Preset::kDefault);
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
    const QString labels =
        QFileDialog::getOpenFileName(this, "Video labels for " + source_, QFileInfo(source_).path(),
                                     "Video labels (*.jsonl);;All files (*)");
    if (!labels.isEmpty()) AttachMetrics(source_, labels);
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
    AttachMetrics(source_, path);
    statusBar()->showMessage("Labels saved to " + path + "; the metrics panel scores them", 8000);
  });
  connect(label_mode_, &LabelMode::opened, this, [this](const QString& path) {
    AttachMetrics(source_, path);
    statusBar()->showMessage("Labels opened from " + path + "; the metrics panel scores them",
                             8000);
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
  // Whole stage names on one line each: the name column is fitted to its longest whenever a
  // name changes (UpdateTiming), not measured again on every new time (ResizeToContents
  // re-measured all rows each refresh).
  timing_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Interactive);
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
    label_mode_->SetSource(spec, QFileInfo(spec).isDir(),
                           video_labels_.first == spec ? video_labels_.second : "");
    label_undo_.clear();
  }
  source_ = spec;
  ShowRangeForSource(spec);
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
  // Painted now, not at the next update request: Qt paces update() with a timer of its own
  // (QT_QPA_UPDATE_IDLE_TIME, 5 ms), which would add up to 5 ms to every slider step. Each
  // pane repaints its own rectangle; a hidden one (another layout) is skipped by Qt.
  for (ImageView* p : panes_) p->repaint();
  ScheduleTiming();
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
  ScheduleTiming();
  emit repainted(serial, last_latency_ms_);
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
      timing_shown_.start();
    });
  }
  if (timing_timer_->isActive()) return;
  if (!timing_shown_.isValid() || timing_shown_.elapsed() >= 200) {
    UpdateTiming();
    timing_shown_.start();
  } else {
    timing_timer_->start();
  }
}

void MainWindow::UpdateTiming() {
  if (!shown_) return;
  const auto& t = shown_->result.timings;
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
  put("pipeline total", shown_->result.total_ms);
  put("request to result", Ms(shown_->requested, shown_->done));
  put("slider to repaint (median)", Median(latencies_));
  const double interval = Median(intervals_);
  put("frames per second", interval > 0 ? 1000.0 / interval : 0, 1);
  // Paused, the rate of the last playback would count down as nothing new arrives: say so.
  if (!playing_) timing_->item(row - 1, 1)->setText("paused");
  if (names_changed) timing_->resizeColumnToContents(0);
}

// --- parameters and configuration ---------------------------------------------------------

void MainWindow::ApplyParams(const DetectorParams& params) {
  // An undo, redo, preset or reset is one step: the metrics compare with the state before it.
  if (ParamValues(params) != ParamValues(config_.detector)) metrics_->SetBaseline(config_.detector);
  config_.detector = params;
  panel_->SetParams(params);
  if (devices_window_) devices_window_->speech_panel()->SetParams(params.notify);
  if (run_window_) run_window_->SetNotify(params.notify);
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
  const QString binary =
      options_.binary.isEmpty() ? QCoreApplication::applicationFilePath() : options_.binary;
  QString c =
      quote(binary) + " --no-gui --config " + quote(QFileInfo(config_path).absoluteFilePath());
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
  const QString shown = source_.isEmpty()       ? "no source"
                        : shown_name_.isEmpty() ? source_
                                                : source_ + " : " + shown_name_;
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
  recorder_->Header(
      {ConfigToJson(config_), devices_window_->hub()->now_s(), source_.toStdString()});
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
  const QString writing = QString::fromStdString(recorder_->writing_path());
  const bool ok = recorder_->Close(&why);
  recorder_.reset();
  record_button_->setChecked(false);
  record_button_->setText("Record");
  if (!ok) {
    *error = "Recording " + record_path_ + " failed: " + QString::fromStdString(why) +
             " (what was written is in " + writing + ")";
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
  if (shown_->pair_serial > 0) return;                // laser pairs are recorded whole (RecordPair)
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
    video_labels_ = {spec, labels_dir};
    if (spec == source_ && !label_mode_->dirty() && label_mode_->path() != labels_dir) {
      QString error;
      if (!label_mode_->Open(labels_dir, &error)) ShowError(error);
    }
  } else {
    const QString labels = labels_dir.isEmpty()
                               ? QString::fromStdString(GuessLabelsDir(spec.toStdString()))
                               : labels_dir;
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
  if (!run_window_) {
    run_window_ = new RunWindow(this);
    run_window_->SetNotify(config_.detector.notify);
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
            config_.devices = d;
            config_dirty_ = true;
            UpdateTitle();
          });
  connect(devices_window_, &DevicesWindow::glovePatternsChanged, this,
          [this](const devices::GlovePatterns& p) {
            config_.glove_patterns = p;
            config_dirty_ = true;
            UpdateTitle();
          });
  connect(devices_window_, &DevicesWindow::useAsSource, this, &MainWindow::OpenSource);
  // The Speech tab edits the notify.* parameters: one undo step each, as the sliders.
  connect(devices_window_->speech_panel(), &SpeechPanel::paramChanged, this, &MainWindow::SetParam);
  devices_window_->speech_panel()->SetParams(config_.detector.notify);
  connect(devices_window_, &DevicesWindow::simulatedDevicesStarted, this,
          [this](const QString& dir) {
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
