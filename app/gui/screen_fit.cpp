#include "app/gui/screen_fit.h"

#include <QGuiApplication>
#include <QScreen>
#include <QWidget>
#include <algorithm>

namespace lintel {

QSize FitToScreen(QWidget* window, QSize preferred) {
  QScreen* screen = window->screen() ? window->screen() : QGuiApplication::primaryScreen();
  if (!screen) {
    window->resize(preferred);
    return preferred;
  }
  const QRect avail = screen->availableGeometry();
  const QSize size = preferred.boundedTo(avail.size() - kFrameAllowance);
  window->resize(size);
  const QPoint centre = avail.center() - QPoint(size.width() / 2, size.height() / 2);
  window->move(std::max(avail.left(), centre.x()), std::max(avail.top(), centre.y()));
  return size;
}

}  // namespace lintel
