// Redraws one line on a terminal twice a second; writes a line every 5 s to a log.
#include "app/cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace lintel {

Progress::Progress(int total, bool enabled, const char* unit)
    : total_(total),
      enabled_(enabled),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(Clock::now()),
      last_(start_),
      unit_(unit) {}

void Progress::Update(int done) {
  if (!enabled_) return;
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.5 : 5.0)) return;
  last_ = now;
  Print(done, false);
}

void Progress::Finish(int done) {
  if (enabled_ && printed_) Print(done, true);
}

void Progress::Print(int done, bool final_line) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0;
  char line[200];
  if (total_ > 0) {
    const double eta = rate > 0 ? (total_ - done) / rate : 0;
    std::snprintf(line, sizeof(line), "lintel: %d/%d %s (%.0f%%), %.1f/s, ETA %.0f s%s%s", done,
                  total_, unit_, 100.0 * done / total_, rate, eta, note_.empty() ? "" : ", ",
                  note_.c_str());
  } else {
    std::snprintf(line, sizeof(line), "lintel: %d %s, %.1f/s%s%s", done, unit_, rate,
                  note_.empty() ? "" : ", ", note_.c_str());
  }
  std::fprintf(stderr, tty_ ? "\r%-78s%s" : "%s%s\n", line, tty_ && final_line ? "\n" : "");
  printed_ = true;
}

}  // namespace lintel
