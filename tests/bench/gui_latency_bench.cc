// Slider move to repainted panes in the real main window (offscreen platform): the time from
// the parameter change to the moment all four panes have painted its result, at 640x480.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QSlider>
#include <QTimer>
#include <cstdio>

#include "app/gui/main_window.h"
#include "widgets/param_panel.h"

namespace {

void BM_SliderToRepaint(benchmark::State& state, const char* source) {
  lintel::MainWindowOptions options;
  options.restore_settings = false;
  lintel::MainWindow w(options);
  w.resize(1400, 900);
  w.show();
  w.OpenSource(source);
  auto wait = [&] {
    QElapsedTimer t;
    t.start();
    while (!(w.idle() && w.shown()) && t.elapsed() < 10000)
      QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  };
  wait();
  auto* slider = w.param_panel()->findChild<QSlider*>("slider:vertical.edge_threshold");
  int v = slider->value();
  std::vector<double> ms;
  for (auto _ : state) {
    // Waits in an event loop that sleeps between events, as the application's does: a loop
    // polling processEvents() would keep one of the machine's cores busy and take it from the
    // worker thread and from Qt's image threads, which is not what a user's bench sees.
    double latency = 0;
    QEventLoop loop;
    QTimer::singleShot(0, &loop, [&] {
      slider->setValue(v = (v % 2) ? v - 1 : v + 1);  // what one step of a drag does
    });
    auto c = QObject::connect(&w, &lintel::MainWindow::repainted, &loop, [&](quint64, double l) {
      latency = l;
      loop.quit();
    });
    QTimer::singleShot(10000, &loop, &QEventLoop::quit);
    loop.exec();
    QObject::disconnect(c);
    state.SetIterationTime(latency / 1000.0);
    ms.push_back(latency);
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p95_ms"] = ms[ms.size() * 95 / 100];
}

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM",
          qgetenv("QT_QPA_PLATFORM").isEmpty() ? "offscreen" : qgetenv("QT_QPA_PLATFORM"));
  QApplication app(argc, argv);
  benchmark::RegisterBenchmark("BM_SliderToRepaint/sim:corridor", BM_SliderToRepaint,
                               "sim:corridor")
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond)
      ->Iterations(200);
  // A real photo too, when the shared data set is there (fitted to 640x480 like the runner).
  static const std::string photo = std::string(LINTEL_SHARED_DATA_DIR) + "/doors/images";
  if (QDir(QString::fromStdString(photo)).exists()) {
    static const std::string first = QDir(QString::fromStdString(photo))
                                         .entryInfoList({"*.jpg", "*.png"}, QDir::Files, QDir::Name)
                                         .value(0)
                                         .absoluteFilePath()
                                         .toStdString();
    if (!first.empty())
      benchmark::RegisterBenchmark("BM_SliderToRepaint/doors-photo", BM_SliderToRepaint,
                                   first.c_str())
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond)
          ->Iterations(200);
  } else {
    std::fprintf(stderr, "lintel_gui_bench: %s not found; SKIPPING the photo benchmark\n",
                 photo.c_str());
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
