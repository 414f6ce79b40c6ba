// View > Layout: the docks and windows each kind of work wants.
#include <QDockWidget>
#include <QLayout>

#include "app/gui/devices_window.h"
#include "app/gui/main_window.h"
#include "app/gui/run_window.h"

namespace lintel {
namespace {

bool SourceHasLaser(const QString& spec) {
  // A simulated world and a loop recording carry laser frames; a live camera may have the
  // controller's laser beside it. Videos and photos never do.
  return spec.startsWith("sim:") || spec.endsWith(".rec") || spec.startsWith("v4l2:") ||
         spec.startsWith("/dev/video");
}

}  // namespace

void MainWindow::FitDocksToWidth() {
  auto dock = [this](const char* object) { return findChild<QDockWidget*>(object); };
  // Below 1280 px there is no room for a left column beside the panes and the parameters, and
  // six tabs in the right column would cut every name: timing and bookmarks become tabs of
  // the bottom row, beside the range plot (which a source without a laser hides).
  if (width() >= 1280) return;
  QDockWidget* range = dock("dock-range");
  if (!range) return;
  for (const char* object : {"dock-timing", "dock-bookmarks"})
    if (QDockWidget* d = dock(object); d && dockWidgetArea(d) != Qt::BottomDockWidgetArea) {
      addDockWidget(Qt::BottomDockWidgetArea, d);
      tabifyDockWidget(range, d);
    }
  if (!range->isHidden()) range->raise();
  layout()->activate();
}

void MainWindow::ShowRangeForSource(const QString& spec) {
  // The Range dock is for laser frames: on a source without any it would take a quarter of
  // the window to say "no laser on this frame". It follows the kind of source, and only when
  // that changes, so a user's own choice for one source stays.
  const bool laser = SourceHasLaser(spec);
  if (opened_.range_shown_for_laser && *opened_.range_shown_for_laser == laser) return;
  opened_.range_shown_for_laser = laser;
  if (QDockWidget* d = findChild<QDockWidget*>("dock-range")) d->setVisible(laser);
}

void MainWindow::ApplyLayout(const QString& name) {
  auto dock = [this](const char* object) { return findChild<QDockWidget*>(object); };
  auto show = [&](const char* object, bool on) {
    if (QDockWidget* d = dock(object)) d->setVisible(on);
  };
  auto raise = [&](const char* object) {
    if (QDockWidget* d = dock(object)) {
      d->show();
      d->raise();
    }
  };
  const QString source = opened_.pending.isEmpty() ? opened_.source : opened_.pending;
  const bool laser =
      (requests_.shown() && requests_.shown()->laser.has_value()) || SourceHasLaser(source);
  FitDocksToWidth();
  if (name == "tune") {
    raise("dock-parameters");
    show("dock-timing", true);
    show("dock-bookmarks", true);
    show("dock-range", laser);
  } else if (name == "metrics") {
    show("dock-parameters", true);
    raise("dock-metrics");
    show("dock-timing", false);
    show("dock-bookmarks", false);
    show("dock-range", false);
  } else if (name == "calibrate") {
    // The page's fit report is in columns and its charts need height: the calibration dock
    // takes most of the width and all of the height beside the panes.
    raise("dock-calibration");
    show("dock-timing", false);
    show("dock-bookmarks", false);
    show("dock-range", false);
    if (QDockWidget* d = dock("dock-calibration"))
      resizeDocks({d}, {width() * 55 / 100}, Qt::Horizontal);
  } else if (name == "devices") {
    show("dock-timing", false);
    show("dock-bookmarks", false);
    show("dock-range", true);
    devices_window_->show();
    devices_window_->raise();
  } else if (name == "run") {
    show("dock-timing", false);
    show("dock-bookmarks", false);
    run_window()->show();
    run_window()->raise();
  }
  // The layout chose the Range dock for this source: opening it does not choose again.
  opened_.range_shown_for_laser = SourceHasLaser(source);
  // The minimum size follows the docks now, so a resize to a small screen is not clamped to
  // the old one.
  layout()->activate();
}

}  // namespace lintel
