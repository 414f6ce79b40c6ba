// First-start window geometry: the size a window is laid out for, shrunk to the available
// geometry of the screen it opens on (a 1024x700 laptop screen as well as a 1600x1000 one), and
// placed inside it. Saved geometry, restored later, replaces it.
#pragma once

#include <QSize>

class QWidget;

namespace lintel {

// Room left for a window manager's frame and title bar (px): the window, framed, still fits.
inline constexpr QSize kFrameAllowance{16, 40};

// Resizes `window` to `preferred` bounded by its screen's available geometry less
// kFrameAllowance, and centres it there. Returns the size given.
QSize FitToScreen(QWidget* window, QSize preferred);

}  // namespace lintel
