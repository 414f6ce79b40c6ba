#include "app/gui/gui_main.h"

#include <QApplication>
#include <QDockWidget>
#include <QIcon>
#include <QSpinBox>
#include <QTimer>
#include <iostream>

#include "app/gui/devices_window.h"
#include "app/gui/gui_scripts.h"
#include "app/gui/main_window.h"
#include "app/gui/metrics_panel.h"
#include "app/gui/run_window.h"
#include "app/gui/tune_dialog.h"
#include "core/laser/laser_frame.h"
#include "core/params/param_table.h"
#include "core/simlab/sim_capture.h"
#include "resources/resources.h"

namespace lintel {

int RunGui(int argc, char** argv, const GuiArgs& o, const Config* config) {
  // Without a display Qt would abort with a terse message; say what to do instead.
  if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
      qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
    std::cerr << "lintel: no display for the tuning bench (DISPLAY and WAYLAND_DISPLAY are unset); "
                 "run headless with --no-gui, or set QT_QPA_PLATFORM=offscreen\n";
    return kExitUsage;
  }
  QApplication app(argc, argv);
  QApplication::setOrganizationName("lintel");
  QApplication::setApplicationName("lintel");
  QApplication::setApplicationVersion(LINTEL_VERSION);
  InitResources();
  QApplication::setWindowIcon(QIcon(":/icons/lintel.svg"));
  QApplication::setDesktopFileName("lintel");  // resources/lintel.desktop
  MainWindowOptions options;
  options.restore_settings = !o.gui_fresh && o.screenshot.empty();
  options.frame_fit = o.frame_fit;
  options.sim = o.sim;
  MainWindow window(options);
  if (!o.theme.empty()) ApplyTheme(QString::fromStdString(o.theme));
  if (config && (!o.config_file.empty() || !o.overrides.empty() || o.preset != "default")) {
    // The file as File > Open config loads it (its calibration, devices, trained scorer, and
    // its name in the title), then what --preset and --set change on top of it.
    QString error;
    if (!o.config_file.empty() && !window.LoadConfig(QString::fromStdString(o.config_file), &error))
      std::cerr << "lintel: " << error.toStdString() << "\n";
    for (const ParamSpec& spec : ParamTable()) {
      const double v = spec.get(config->detector);
      if (v != spec.get(window.params()))
        window.SetParam(QString::fromUtf8(spec.key.data(), qsizetype(spec.key.size())), v);
    }
    window.undo_stack()->setClean();
  }
  if (o.source_given || window.source().isEmpty())
    window.OpenSource(QString::fromStdString(o.source));
  if (o.start_frame > 0) {
    QObject::connect(
        &window, &MainWindow::sourceOpened, &window,
        [&window, f = o.start_frame](bool ok) {
          if (ok) window.GoToFrame(f);
        },
        Qt::SingleShotConnection);
  }
  if (o.window_width > 0) window.resize(o.window_width, o.window_height);
  if (!o.layout.empty()) window.ApplyLayout(QString::fromStdString(o.layout));
  if (o.window_width > 0)
    window.resize(o.window_width, o.window_height);  // the layout may allow it now
  window.show();
  DevicesWindow* devices = window.devices_window();
  if (o.sim_devices) {
    QString error;
    if (!devices->StartSimulatedDevices("corridor", &error))
      std::cerr << "lintel: " << error.toStdString() << "\n";
  }
  if (!o.run_scene.empty()) {
    if (!StartRunMode(window, o)) return kExitCannotOpen;
    return app.exec();
  }
  if (!o.devices_tab.empty()) {
    ShowDevicesTab(window, o);
    return app.exec();
  }
  if (o.label_mode) window.SetLabelMode(true);
  if (!o.metrics_spec.empty()) {
    AttachMetricsScript(window, o);
    return app.exec();
  }
  if (o.calibration_demo)
    RunCalibrationDemo(window, o);
  else if (!o.screenshot.empty())
    ScreenshotWhenPainted(window, o);
  return app.exec();
}

}  // namespace lintel
