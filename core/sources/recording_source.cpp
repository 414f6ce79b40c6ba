// Recordings indexed once (where each frame's record starts), then read by seeking.
#include "core/sources/recording_source.h"

#include <vector>

#include "core/record/recording.h"

namespace lintel {
namespace {

class RecordingSource : public FrameSource {
 public:
  RecordingSource(std::string path, std::unique_ptr<loop::RecordingReader> reader,
                  std::vector<loop::RecordingReader::Position> offsets, std::string damage)
      : path_(std::move(path)),
        reader_(std::move(reader)),
        offsets_(std::move(offsets)),
        damage_(std::move(damage)) {}
  std::string Description() const override { return path_; }
  int FrameCount() const override { return static_cast<int>(offsets_.size()); }
  bool CanSeek() const override { return true; }
  bool Seek(int index) override {
    if (index < 0 || index >= FrameCount()) return false;
    next_ = index;
    return true;
  }
  FrameRead Read() override {
    FrameRead r;
    r.index = next_;
    if (next_ >= FrameCount()) {
      if (!damage_.empty() && !damage_said_) {  // the frames before the damage were given
        damage_said_ = true;
        r.status = FrameRead::Status::kError;
        r.error = damage_;
      }
      return r;
    }
    std::string error;
    reader_->SeekTo(offsets_[size_t(next_)]);
    const auto record = reader_->Next(&error);
    ++next_;
    if (!record || !std::holds_alternative<loop::StepInput>(*record) ||
        !std::get<loop::StepInput>(*record).frame) {
      r.status = FrameRead::Status::kError;
      r.error =
          error.empty() ? path_ + ": frame " + std::to_string(r.index) + ": not readable" : error;
      return r;
    }
    const loop::StepInput& in = std::get<loop::StepInput>(*record);
    r.status = FrameRead::Status::kFrame;
    r.image = in.frame->image;
    r.timestamp_ms = 1000 * in.frame->time_s;
    if (in.devices.laser_on == std::optional<bool>(true)) r.name = "laser on";
    return r;
  }
  bool CanContinueAfterError() const override { return true; }

 private:
  std::string path_;
  std::unique_ptr<loop::RecordingReader> reader_;
  std::vector<loop::RecordingReader::Position> offsets_;
  std::string damage_;
  bool damage_said_ = false;
  int next_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> OpenRecordingSource(const std::string& path, std::string* error) {
  auto reader = loop::RecordingReader::Open(path, error);
  if (!reader) return nullptr;
  std::vector<loop::RecordingReader::Position> offsets;
  std::string damage;
  for (;;) {
    const loop::RecordingReader::Position at = reader->Tell();
    const auto record = reader->Next(&damage);
    if (!record) break;
    if (std::holds_alternative<loop::StepInput>(*record) &&
        std::get<loop::StepInput>(*record).frame)
      offsets.push_back(at);
  }
  if (offsets.empty()) {
    *error = damage.empty() ? path + ": the recording holds no camera frame" : damage;
    return nullptr;
  }
  return std::make_unique<RecordingSource>(path, std::move(reader), std::move(offsets), damage);
}

}  // namespace lintel
