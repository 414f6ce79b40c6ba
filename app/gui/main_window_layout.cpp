// View > Layout: the docks and windows each kind of work wants.
#include <QDockWidget>
#include <QLayout>

#include "app/gui/devices_window.h"
#include "app/gui/main_window.h"
#include "app/gui/run_window.h"

namespace lintel {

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
  const QString source = pending_source_.isEmpty() ? source_ : pending_source_;
  const bool laser = (shown_ && shown_->laser.has_value()) || source.startsWith("sim:");
  // Below 1280 px there is no room for a left column beside the panes and the parameters:
  // timing and bookmarks become tabs of the right column.
  if (width() < 1280) {
    QDockWidget* params = dock("dock-parameters");
    for (const char* object : {"dock-timing", "dock-bookmarks"})
      if (QDockWidget* d = dock(object);
          d && params && dockWidgetArea(d) != Qt::RightDockWidgetArea) {
        addDockWidget(Qt::RightDockWidgetArea, d);
        tabifyDockWidget(params, d);
      }
  }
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
  // The minimum size follows the docks now, so a resize to a small screen is not clamped to
  // the old one.
  layout()->activate();
}

}  // namespace lintel
