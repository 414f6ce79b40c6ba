// The main window's menus, one function per menu, the bookmark dialog and the shortcuts list
// (read from the actions themselves).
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

void MainWindow::BuildMenus() {
  BuildFileMenu();
  BuildEditMenu();
  BuildViewMenu();
  BuildDevicesMenu();
  BuildMetricsMenu();
  BuildHelpMenu();
  AddTransportKeys();
}

// File > Export for headless: the config written, and the command the chair runs shown.
void MainWindow::ExportForHeadlessDialog() {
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
    // The runner starts with the pan/tilt unit where its config puts it, not where the bench left
    // it.
    warning = QString(
                  "Not reproducible as it stands: the camera is panned to %1 and tilted to %2 "
                  "(protocol degrees); the headless run starts with the unit ahead (180, 90).")
                  .arg(c.pan.value_or(180))
                  .arg(c.tilt.value_or(90));
  ExportDialog dialog(command, QFileInfo(path).absolutePath(), warning, this);
  dialog.exec();
}

void MainWindow::BuildFileMenu() {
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
    QString path = doc_.path;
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
  file->addAction("&Export for headless...", QKeySequence(Qt::CTRL | Qt::Key_E), this,
                  &MainWindow::ExportForHeadlessDialog);
  file->addAction("Snapshot of all panes...", QKeySequence(Qt::Key_F12), this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, "Snapshot", QString("lintel_frame_%1.png").arg(transport_.frame), "PNG (*.png)");
    QString error;
    if (!path.isEmpty() && !SaveSnapshot(path, &error)) ShowError(error);
  });
  file->addSeparator();
  file->addAction("&Record what is shown", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R),
                  record_button_, &QToolButton::click);
  file->addAction("&Quit", QKeySequence::Quit, this, &QWidget::close);
}

void MainWindow::BuildEditMenu() {
  QMenu* edit = menuBar()->addMenu("&Edit");
  QAction* undo = undo_group_.createUndoAction(this, "&Undo");
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undo_group_.createRedoAction(this, "&Redo");
  // The platform's Redo keys plus the two every user tries; each once, or Qt calls the
  // shortcut ambiguous and does nothing.
  QList<QKeySequence> redo_keys = QKeySequence::keyBindings(QKeySequence::Redo);
  for (const QKeySequence& k :
       {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)})
    if (!redo_keys.contains(k)) redo_keys << k;
  redo->setShortcuts(redo_keys);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addAction("Add &bookmark...", QKeySequence(Qt::CTRL | Qt::Key_B), this,
                  &MainWindow::AddBookmarkDialog);
  edit->addSeparator();
  label_action_ = edit->addAction("&Label mode", QKeySequence(Qt::Key_L), this,
                                  [this](bool on) { SetLabelMode(on); });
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
  add(QKeySequence(Qt::Key_Delete), "Delete the selected box",
      [this] { label_mode_->DeleteSelected(); });
  add(QKeySequence(Qt::Key_V), "Toggle fully visible",
      [this] { label_mode_->ToggleSelectedVisible(); });
  add(QKeySequence(Qt::Key_N), "Toggle near", [this] { label_mode_->ToggleSelectedNear(); });
  add(QKeySequence(Qt::Key_C), "Copy the previous labelled frame",
      [this] { label_mode_->CopyPrevious(); });
  add(QKeySequence(Qt::Key_E), "No door here (label the frame empty)",
      [this] { label_mode_->MarkEmpty(); });
  add(QKeySequence(Qt::Key_BracketLeft), "Previous labelled frame", [this] {
    if (auto f = label_mode_->PreviousLabelled()) GoToFrame(*f);
  });
  add(QKeySequence(Qt::Key_BracketRight), "Next labelled frame", [this] {
    if (auto f = label_mode_->NextLabelled()) GoToFrame(*f);
  });
  add(QKeySequence(Qt::Key_Period), "Next sampled frame",
      [this] { GoToFrame(label_mode_->NextSampled()); });
  add(QKeySequence(Qt::CTRL | Qt::Key_L), "Save labels", [this] {
    QString error;
    if (!label_mode_->Save(&error)) ShowError(error);
  });
}

void MainWindow::BuildViewMenu() {
  QMenu* view = menuBar()->addMenu("&View");
  QMenu* layouts = view->addMenu("&Layout");
  for (const auto& [name, label] :
       {std::pair{"tune", "&Tune (parameters, timing)"}, std::pair{"metrics", "&Metrics"},
        std::pair{"calibrate", "&Calibrate (the page with room for its report)"},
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
}

void MainWindow::BuildDevicesMenu() {
  QMenu* devices = menuBar()->addMenu("&Devices");
  devices->addAction("Device &panels...", QKeySequence(Qt::CTRL | Qt::Key_D), this, [this] {
    devices_window_->show();
    devices_window_->raise();
    devices_window_->activateWindow();
  });
  QAction* sim = devices->addAction("Start &simulated devices", this, [this] {
    if (devices_window_->simulated_devices_running()) {
      devices_window_->StopSimulatedDevices();
      return;
    }
    QString error;
    if (!devices_window_->StartSimulatedDevices("corridor", &error)) ShowError(error);
  });
  sim->setObjectName("action-simulated-devices");
  // The entry says what it will do: start them, or stop the ones running.
  connect(devices, &QMenu::aboutToShow, this, [this, sim] {
    sim->setText(devices_window_->simulated_devices_running() ? "Stop &simulated devices"
                                                              : "Start &simulated devices");
  });
  devices->addAction(pairs_action_);
  QAction* estop =
      devices->addAction("&Emergency stop", QKeySequence(Qt::Key_Escape), devices_window_->hub(),
                         [hub = devices_window_->hub()] { EscapeStop(hub); });
  estop->setObjectName("action-emergency-stop");
  estop->setShortcutContext(Qt::WindowShortcut);
  devices->addSeparator();
  devices->addAction("&Run mode (the closed loop)...", QKeySequence(Qt::CTRL | Qt::Key_R), this,
                     [this] {
                       run_window()->show();
                       run_window()->raise();
                       // On a synthetic scene the run starts at once, on that scene; elsewhere the
                       // window says how.
                       if (opened_.source.startsWith("sim:") && !run_window()->live()) {
                         QString error;
                         if (!run_window()->StartLive(opened_.source.mid(4), 0, &error))
                           ShowError("Run mode: " + error);
                       }
                     });
}

void MainWindow::BuildMetricsMenu() {
  QMenu* metrics = menuBar()->addMenu("&Metrics");
  metrics->addAction("Attach labelled &images...", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M),
                     metrics_, &MetricsPanel::attachImagesRequested);
  metrics->addAction("Attach &synthetic scene...", metrics_, &MetricsPanel::attachSimRequested);
  metrics->addAction("&Tune parameters...", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_T), this,
                     [this] { OpenTuneDialog(); });
}

void MainWindow::BuildHelpMenu() {
  QMenu* help = menuBar()->addMenu("&Help");
  help->addAction("&Keyboard shortcuts", QKeySequence::HelpContents, this,
                  &MainWindow::ShowShortcuts);
}

void MainWindow::AddBookmarkDialog() {
  QDialog dialog(this);
  dialog.setWindowTitle("Bookmark frame " + QString::number(transport_.frame));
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
  std::sort(rows.begin(), rows.end(),
            [](const auto& x, const auto& y) { return x.second < y.second; });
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

}  // namespace lintel
