#include "tests/support/qt/qt_sandbox.h"

#include <QCoreApplication>
#include <QSettings>
#include <QStandardPaths>

namespace lintel::test {

void EnterQtSandbox(const QTemporaryDir& dir) {
  qputenv("XDG_CONFIG_HOME", dir.filePath("config").toUtf8());
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName("lintel-tests");
  QCoreApplication::setApplicationName("lintel-tests");
  QSettings().clear();
}

}  // namespace lintel::test
