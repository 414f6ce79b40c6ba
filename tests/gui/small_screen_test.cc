// The bench on a 1024x700 laptop screen (the offscreen platform given that one screen by
// small_screen.json): on first start every window fits the screen's available geometry, no
// transport button or dock tab is cut, and the Timing table's ms column is in view.
#include <QDir>
#include <QDockWidget>
#include <QGuiApplication>
#include <QHeaderView>
#include <QImage>
#include <QScreen>
#include <QTabBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>

#include "app/gui/devices_window.h"
#include "app/gui/main_window.h"
#include "app/gui/run_window.h"
#include "tests/support/qt/qt_sandbox.h"

using namespace lintel;
using lintel::test::WaitFor;

namespace {

// The window, with whatever frame a window manager adds, inside the screen's free area.
bool Fits(const QWidget& w, QString* why) {
  const QRect avail = w.screen()->availableGeometry();
  if (avail.contains(w.frameGeometry())) return true;
  *why = QString("%1 at %2,%3 %4x%5 is outside %6x%7")
             .arg(w.metaObject()->className())
             .arg(w.frameGeometry().x())
             .arg(w.frameGeometry().y())
             .arg(w.frameGeometry().width())
             .arg(w.frameGeometry().height())
             .arg(avail.width())
             .arg(avail.height());
  return false;
}

}  // namespace

class SmallScreenTest : public QObject {
  Q_OBJECT
 private:
  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    test::EnterQtSandbox(dir_);
    // The platform must be the 1024x700 screen, or nothing below says anything.
    const QSize screen = QGuiApplication::primaryScreen()->availableGeometry().size();
    QCOMPARE(screen, QSize(1024, 700));
  }

  void theBenchFitsOnFirstStart() {
    MainWindowOptions o;
    o.restore_settings = false;
    MainWindow w(o);
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    // A folder of photos: a source with no laser.
    const QString photos = dir_.filePath("photos");
    QVERIFY(QDir().mkpath(photos));
    QImage photo(640, 480, QImage::Format_RGB888);
    photo.fill(QColor(120, 120, 120));
    QVERIFY(photo.save(photos + "/a.png"));
    for (const QString& source : {QString("sim:corridor"), photos}) {
      w.OpenSource(source);
      QVERIFY(WaitFor([&] { return w.source() == source; }));
      QString why;
      QVERIFY2(Fits(w, &why), qPrintable(why));
      // Every transport button at least as wide as it asks to be: none shows "> ...".
      for (QToolButton* b : w.centralWidget()->findChildren<QToolButton*>()) {
        if (!b->isVisible()) continue;
        QVERIFY2(b->width() >= b->sizeHint().width(), qPrintable(QString("%1: %2 px of %3")
                                                                     .arg(b->toolTip())
                                                                     .arg(b->width())
                                                                     .arg(b->sizeHint().width())));
      }
      // Every dock tab's name whole.
      for (QTabBar* bar : w.findChildren<QTabBar*>()) {
        if (!bar->isVisible()) continue;
        for (int i = 0; i < bar->count(); ++i)
          QVERIFY2(
              bar->tabRect(i).width() >= bar->fontMetrics().horizontalAdvance(bar->tabText(i)) + 8,
              qPrintable(bar->tabText(i) + " is cut"));
      }
      // The Timing table's ms column starts inside its view.
      auto* timing = w.findChild<QDockWidget*>("dock-timing");
      QVERIFY(timing);
      auto* table = qobject_cast<QTableWidget*>(timing->widget());
      QVERIFY(table);
      QVERIFY(table->horizontalHeader()->sectionViewportPosition(1) + 30 <=
              table->viewport()->width());
    }
    // On a source with no laser the Range dock makes way for the panes; on sim: it is there.
    QVERIFY(w.findChild<QDockWidget*>("dock-range")->isHidden());
    w.OpenSource("sim:corridor");
    QVERIFY(WaitFor([&] { return w.source() == "sim:corridor"; }));
    QVERIFY(!w.findChild<QDockWidget*>("dock-range")->isHidden());
  }

  void runModeAndTheDevicesWindowFit() {
    RunWindow run;
    run.show();
    QVERIFY(QTest::qWaitForWindowExposed(&run));
    QString why;
    QVERIFY2(Fits(run, &why), qPrintable(why));
    MainWindowOptions o;
    o.restore_settings = false;
    MainWindow w(o);
    DevicesWindow* devices = w.devices_window();
    QString error;
    // Started, the simulated devices name their ptys and links at the top: a long line.
    QVERIFY2(devices->StartSimulatedDevices("corridor", &error), qPrintable(error));
    devices->show();
    QVERIFY(QTest::qWaitForWindowExposed(devices));
    QVERIFY2(Fits(*devices, &why), qPrintable(why));
  }
};

QTEST_MAIN(SmallScreenTest)
#include "small_screen_test.moc"
