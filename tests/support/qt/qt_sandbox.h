// Keeps a QtTest's settings, recent files and standard paths out of the user's own: QSettings
// under `dir`/config (XDG_CONFIG_HOME), Qt's test mode, an application name of the tests' own,
// settings cleared. Call in initTestCase, before any QSettings is made.
#pragma once

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>

namespace lintel::test {

void EnterQtSandbox(const QTemporaryDir& dir);

// Runs the event loop (never sleeps) until `done()` holds; false after `timeout_ms`. The
// timeout only bounds a hang: a loaded machine makes the wait longer, never the test fail.
template <typename Pred>
bool WaitFor(Pred done, int timeout_ms = 60000) {
  QElapsedTimer t;
  t.start();
  while (t.elapsed() < timeout_ms) {
    if (done()) return true;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return done();
}

}  // namespace lintel::test
