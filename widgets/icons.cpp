#include "widgets/icons.h"

namespace lintel {

QIcon ThemeIcon(const QString& name) {
  QIcon icon = QIcon::fromTheme(name, QIcon(":/icons/" + name + ".svg"));
  // A QIcon of an SVG file is not null even when Qt cannot render SVG; a drawn pixmap tells.
  if (icon.pixmap(16, 16).isNull()) return {};
  return icon;
}

}  // namespace lintel
