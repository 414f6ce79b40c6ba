// The bench's scripted starts (--run, --devices, --metrics, --calibration-demo, --screenshot):
// each opens what the option names and, with --screenshot, grabs it when it is ready and exits.
// Used for the README's pictures and the smoke tests; kept apart from the bench's own start.
#include "app/gui/gui_scripts.h"

#include <QApplication>
#include <QDockWidget>
#include <QSpinBox>
#include <QTimer>
#include <iostream>

#include "app/cli/commands.h"
#include "app/gui/calibration_page.h"
#include "app/gui/devices_window.h"
#include "app/gui/main_window.h"
#include "app/gui/metrics_panel.h"
#include "app/gui/run_window.h"
#include "app/gui/tune_dialog.h"
#include "core/simlab/sim_capture.h"

namespace lintel {

bool StartRunMode(MainWindow& window, const GuiArgs& o) {
  RunWindow* run = window.run_window();
  if (o.window_width > 0) run->resize(o.window_width, o.window_height);
  run->show();
  QString error;
  if (!run->StartLive(QString::fromStdString(o.run_scene), o.screenshot.empty() ? 0 : 12, &error)) {
    std::cerr << "lintel: " << error.toStdString() << "\n";
    return false;
  }
  if (!o.screenshot.empty()) {
    const QString path = QString::fromStdString(o.screenshot);
    QObject::connect(run, &RunWindow::liveFinished, run, [run, path] {
      QTimer::singleShot(500, run, [run, path] {
        // The last verification that said yes (its range profile and box), with the glove's
        // latest announcement beside it.
        for (int i = int(run->steps().size()) - 1; i >= 0; --i)
          if (run->steps()[size_t(i)].verification &&
              run->steps()[size_t(i)].verification->verified) {
            run->ShowStep(i);
            break;
          }
        if (!run->grab().save(path))
          std::cerr << "lintel: " << path.toStdString() << ": cannot write\n";
        QApplication::exit(0);
      });
    });
  }
  return true;
}

void ShowDevicesTab(MainWindow& window, const GuiArgs& o) {
  DevicesWindow* devices = window.devices_window();
  devices->ShowTab(QString::fromStdString(o.devices_tab));
  if (o.window_width > 0) devices->resize(o.window_width, o.window_height);
  devices->show();
  if (!o.screenshot.empty()) {
    // Reports arrive at 20 Hz; a second and a half fills the sonars and the packet log.
    const QString path = QString::fromStdString(o.screenshot);
    QTimer::singleShot(1500, devices, [devices, path] {
      if (!devices->grab().save(path))
        std::cerr << "lintel: " << path.toStdString() << ": cannot write\n";
      QApplication::exit(0);
    });
  }
}

void AttachMetricsScript(MainWindow& window, const GuiArgs& o) {
  window.AttachMetrics(QString::fromStdString(o.metrics_spec), QString::fromStdString(o.labels_dir),
                       o.max_frames, o.frames_first, o.frames_last);
  MetricsPanel* panel = window.metrics_panel();
  const QString path = QString::fromStdString(o.screenshot);
  auto grab_and_exit = [&window, panel, path](QWidget* extra, const QString& suffix) {
    QTimer::singleShot(300, &window, [&window, panel, path, extra, suffix] {
      window.grab().save(path);
      QString base = path;
      base.chop(4);  // ".png"
      panel->grab().save(base + "-panel.png");
      if (extra) extra->grab().save(base + suffix);
      QApplication::exit(0);
    });
  };
  if (o.tune_demo > 0) {
    QObject::connect(
        panel->engine(), &MetricsEngine::loaded, &window,
        [&window, n = o.tune_demo, path, grab_and_exit] {
          TuneDialog* tune = window.OpenTuneDialog();
          if (!tune) return;
          tune->folds()->setValue(3);
          tune->budget()->setValue(n);
          tune->Start();
          if (path.isEmpty()) return;
          QObject::connect(tune, &TuneDialog::done, &window,
                           [tune, grab_and_exit] { grab_and_exit(tune, "-tune.png"); });
        },
        Qt::SingleShotConnection);
  } else if (!path.isEmpty()) {
    // Twice: the first result has no previous one to compare with; nudge a slider so the
    // screenshot shows the change column too.
    QObject::connect(
        panel->engine(), &MetricsEngine::finished, &window, [&window, panel, grab_and_exit] {
          if (!panel->previous()) {
            window.SetParam("vertical.edge_threshold", window.params().vertical.edge_threshold + 4);
            return;
          }
          grab_and_exit(nullptr, {});
        });
  }
}

void RunCalibrationDemo(MainWindow& window, const GuiArgs& o) {
  CalibrationPage* page = window.calibration_page();
  window.ApplyLayout("calibrate");  // room for the page, as View > Layout > Calibrate gives
  // With --sim-devices each sample is captured from laser pairs through the controller, one
  // after the other once the controller reports; without, from the synthetic target at once.
  auto next = std::make_shared<size_t>(0);
  auto capture_next = [page, next] {
    if (*next < std::size(kSimCalibrationDistances)) {
      if (!page->Capture(kSimCalibrationDistances[(*next)++])) {
        std::cerr << "lintel: calibration demo: " << page->message().toStdString() << "\n";
        QApplication::exit(1);
      }
    } else if (*next == std::size(kSimCalibrationDistances)) {
      ++*next;
      page->Fit();
    }
  };
  QObject::connect(page, &CalibrationPage::captureDone, &window,
                   [capture_next] { QTimer::singleShot(0, capture_next); });
  auto start = std::make_shared<QTimer>();
  start->setInterval(50);
  QObject::connect(start.get(), &QTimer::timeout, &window,
                   [&window, page, start, capture_next, devices_wanted = o.sim_devices] {
                     // The source and the devices are still opening.
                     if (devices_wanted && (!page->rig_connected() || !window.shown())) return;
                     start->stop();
                     capture_next();
                   });
  start->start();
  if (!o.screenshot.empty()) {
    const QString path = QString::fromStdString(o.screenshot);
    QObject::connect(page, &CalibrationPage::fitted, &window, [&window, path] {
      QTimer::singleShot(300, &window, [&window, path] {
        window.grab().save(path);
        QApplication::exit(0);
      });
    });
  }
}

void ScreenshotWhenPainted(MainWindow& window, const GuiArgs& o) {
  const QString path = QString::fromStdString(o.screenshot);
  QObject::connect(&window, &MainWindow::repainted, &window, [&window, path, f = o.start_frame] {
    if (!window.idle() || (f > 0 && window.shown()->frame != f)) return;  // the frame asked for
    QTimer::singleShot(100, &window, [&window, path] {
      if (!window.grab().save(path))
        std::cerr << "lintel: " << path.toStdString() << ": cannot write\n";
      QApplication::exit(0);
    });
  });
  QObject::connect(&window, &MainWindow::sourceOpened, &window, [&window, path](bool ok) {
    if (!ok) {
      window.grab().save(path);
      QApplication::exit(2);
    }
  });
}

}  // namespace lintel
