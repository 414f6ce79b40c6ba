// The main window's presets: the user's saved parameter sets (QStandardPaths), loaded as one
// undo step, listed in the parameter panel and the metrics panel's "Compare with".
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

std::optional<DetectorParams> MainWindow::PresetParams(const QString& name) {
  if (auto builtin = PresetFromString(name.toStdString())) return MakePreset(*builtin);
  const ConfigLoad load =
      LoadConfigFile((PresetDir() + "/" + name + ".json").toStdString(), doc_.config);
  if (!load.config) {
    ShowError(
        QString::fromStdString(load.errors.empty() ? "cannot load preset" : load.errors.front()));
    return std::nullopt;
  }
  return load.config->detector;
}

void MainWindow::LoadPreset(const QString& name) {
  const std::optional<DetectorParams> preset = PresetParams(name);
  if (!preset) return;
  const DetectorParams p = *preset;
  undo_.push(
      new ParamsCommand<DetectorParams>("preset " + name, doc_.config.detector, p,
                                        [this](const DetectorParams& q) { ApplyParams(q); }));
  panel_->SelectPreset(name);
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

}  // namespace lintel
