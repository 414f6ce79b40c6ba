// Icons by their freedesktop names: the desktop theme's where it has one, else the bundled SVG
// (resources/icons/NAME.svg). Null when neither can be drawn (no SVG plugin): then a button
// keeps its text.
#pragma once

#include <QIcon>
#include <QString>

namespace lintel {

QIcon ThemeIcon(const QString& name);

}  // namespace lintel
