// Progress with rate and ETA on standard error, for long inputs.
#pragma once

#include <chrono>
#include <string>

namespace lintel {

class Progress {
 public:
  Progress(int total, bool enabled, const char* unit = "frames");
  void Update(int done);
  void SetNote(std::string note) { note_ = std::move(note); }  // shown after the rate
  void Finish(int done);

 private:
  void Print(int done, bool final_line);
  using Clock = std::chrono::steady_clock;
  int total_;
  bool enabled_;
  bool tty_;
  Clock::time_point start_;
  Clock::time_point last_;
  bool printed_ = false;
  const char* unit_;
  std::string note_;
};

}  // namespace lintel
