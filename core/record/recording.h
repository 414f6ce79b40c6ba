// A session on disk: the effective config, every input the loop stepped on (time, device
// state, camera frame as lossless PNG) and every packet, with timestamps. Replaying the
// steps through a DoorwayLoop made from the same config gives the same decisions. Frames
// are encoded on a writer thread so recording does not delay the loop.
#pragma once

#include <condition_variable>
#include <cstdio>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>

#include "core/protocol/controller_protocol.h"
#include "core/record/step.h"
#include "core/util/atomic_file.h"

namespace lintel::loop {

struct RecordedPacket {
  double time_s = 0;
  std::string link;  // controller, glove
  bool sent = false;
  protocol::Packet packet;
  std::string text;
  bool problem = false;
};

// A phrase the chair spoke (or cut, or dropped), as the runner's speech reported it: a replay
// shows what was said and when.
struct RecordedSpeech {
  double time_s = 0;
  std::string what;  // begun, finished, cut, dropped
  std::string text;
  int doorway = -1;  // -1: a safety message
  std::string why;   // cut, dropped
};

struct RecordingHeader {
  std::string config_json;  // the config the loop ran with (calibration included)
  double t0 = 0;            // the session's start, MonotonicS
  std::string source;
};

class RecordingWriter {
 public:
  static std::unique_ptr<RecordingWriter> Open(const std::string& path, std::string* error);
  ~RecordingWriter();
  void Header(const RecordingHeader& h);
  void Step(const StepInput& in);
  void Packet(double time_s, const std::string& link, bool sent, const protocol::Packet& p,
              const std::string& text, bool problem);
  void Speech(const RecordedSpeech& s);
  // Flushes, closes, and renames its temporary (FILE.XXXXXX.partial) to FILE. False with
  // *error on a write error.
  bool Close(std::string* error = nullptr);
  const std::string& writing_path() const { return file_.writing_path(); }

 private:
  RecordingWriter() = default;
  void Run();
  struct Item {
    char type;
    std::string json;
    cv::Mat image;
  };
  std::string path_;
  OutputFile file_;
  long records_ = 0;  // written by the writer thread only
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<Item> queue_;
  bool stop_ = false, failed_ = false;
  std::string failure_;  // what stopped the writer thread ("" none)
  std::thread thread_;
};

class RecordingReader {
 public:
  // nullptr with *error; *damaged (if given) tells a damaged recording from one that is not
  // there or not a recording at all.
  static std::unique_ptr<RecordingReader> Open(const std::string& path, std::string* error,
                                               bool* damaged = nullptr);
  ~RecordingReader();
  const RecordingHeader& header() const { return header_; }
  // The next record; nullopt at the end, or with *error when the file is damaged (the
  // records before the damage are still good).
  using Record = std::variant<StepInput, RecordedPacket, RecordedSpeech>;
  std::optional<Record> Next(std::string* error);
  // Following a recording still being written: a record cut off at the end is not damage
  // but not there yet; Next() returns nullopt without an error and reads it once complete.
  void SetFollow(bool follow) { follow_ = follow; }
  // Where the next record starts (file offset and record number), and back to one such place:
  // a frame index for random access. Errors after a seek still name the right record.
  struct Position {
    long offset = 0, record = 0;
  };
  Position Tell() const;
  bool SeekTo(const Position& at);

 private:
  RecordingReader() = default;
  std::FILE* file_ = nullptr;
  std::string path_;
  RecordingHeader header_;
  long record_ = 0;
  bool follow_ = false;
  bool ended_ = false;  // the end marker was read
};

}  // namespace lintel::loop
