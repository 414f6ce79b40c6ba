#include "core/loop/recording.h"

#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

namespace lintel::loop {

using nlohmann::json;

namespace {
constexpr char kMagic[] = "LINTELREC 1\n";
constexpr uint32_t kMaxRecord = 64u << 20;  // 64 MiB: anything larger is damage

bool WriteAll(std::FILE* f, const void* p, size_t n) { return std::fwrite(p, 1, n, f) == n; }
bool WriteU32(std::FILE* f, uint32_t v) {
  const uint8_t b[4] = {uint8_t(v), uint8_t(v >> 8), uint8_t(v >> 16), uint8_t(v >> 24)};
  return WriteAll(f, b, 4);
}
bool ReadU32(std::FILE* f, uint32_t* v) {
  uint8_t b[4];
  if (std::fread(b, 1, 4, f) != 4) return false;
  *v = uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
  return true;
}

json DevicesToJson(const DeviceView& d) {
  json j = {{"controller_ok", d.controller_ok}, {"glove_ok", d.glove_ok}, {"last_report_s", d.last_report_s}, {"pan", d.pan}};
  j["laser_on"] = d.laser_on ? json(*d.laser_on) : json(nullptr);
  return j;
}
DeviceView DevicesFromJson(const json& j) {
  DeviceView d;
  d.controller_ok = j.at("controller_ok").get<bool>();
  d.glove_ok = j.at("glove_ok").get<bool>();
  d.last_report_s = j.at("last_report_s").get<double>();
  d.pan = j.at("pan").get<int>();
  if (!j.at("laser_on").is_null()) d.laser_on = j.at("laser_on").get<bool>();
  return d;
}
}  // namespace

std::unique_ptr<RecordingWriter> RecordingWriter::Open(const std::string& path, std::string* error) {
  std::unique_ptr<RecordingWriter> w(new RecordingWriter);
  w->path_ = path;
  w->file_ = std::fopen((path + ".partial").c_str(), "wb");
  if (!w->file_) {
    *error = path + ".partial: cannot open for writing";
    return nullptr;
  }
  WriteAll(w->file_, kMagic, sizeof(kMagic) - 1);
  w->thread_ = std::thread([p = w.get()] { p->Run(); });
  return w;
}

RecordingWriter::~RecordingWriter() { Close(); }

void RecordingWriter::Header(const RecordingHeader& h) {
  std::lock_guard<std::mutex> lock(mu_);
  queue_.push_back({'H', json{{"config", h.config_json}, {"t0", h.t0}, {"source", h.source}}.dump(), {}});
  cv_.notify_one();
}

void RecordingWriter::Step(const StepInput& in) {
  json j = {{"now", in.now_s}, {"devices", DevicesToJson(in.devices)}};
  cv::Mat image;
  if (in.frame) {
    j["frame"] = {{"index", in.frame->index}, {"time", in.frame->time_s}};
    image = in.frame->image;  // shared, never written to after capture
  }
  std::lock_guard<std::mutex> lock(mu_);
  queue_.push_back({'S', j.dump(), image});
  cv_.notify_one();
}

void RecordingWriter::Packet(double time_s, const std::string& link, bool sent, const protocol::Packet& p,
                             const std::string& text, bool problem) {
  json j = {{"t", time_s}, {"link", link}, {"sent", sent}, {"type", p.type}, {"payload", p.payload},
            {"text", text}, {"problem", problem}};
  std::lock_guard<std::mutex> lock(mu_);
  queue_.push_back({'P', j.dump(), {}});
  cv_.notify_one();
}

void RecordingWriter::Run() {
  for (;;) {
    Item item;
    {
      std::unique_lock<std::mutex> lock(mu_);
      cv_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;
      item = std::move(queue_.front());
      queue_.pop_front();
    }
    std::vector<uchar> png;
    if (!item.image.empty()) cv::imencode(".png", item.image, png, {cv::IMWRITE_PNG_COMPRESSION, 1});
    bool ok = WriteAll(file_, &item.type, 1) && WriteU32(file_, uint32_t(item.json.size())) &&
              WriteAll(file_, item.json.data(), item.json.size());
    if (item.type == 'S') ok = ok && WriteU32(file_, uint32_t(png.size())) && WriteAll(file_, png.data(), png.size());
    if (!ok) {
      std::lock_guard<std::mutex> lock(mu_);
      failed_ = true;
    }
  }
}

bool RecordingWriter::Close(std::string* error) {
  if (!file_) return !failed_;
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
  const bool ok = !failed_ && std::fflush(file_) == 0 && ::fsync(fileno(file_)) == 0;
  std::fclose(file_);
  file_ = nullptr;
  if (!ok) {
    if (error) *error = path_ + ".partial: write failed (disk full?); the recording so far is kept there";
    return false;
  }
  std::error_code ec;
  std::filesystem::rename(path_ + ".partial", path_, ec);
  if (ec && error) *error = path_ + ": " + ec.message();
  return !ec;
}

std::unique_ptr<RecordingReader> RecordingReader::Open(const std::string& path, std::string* error) {
  std::unique_ptr<RecordingReader> r(new RecordingReader);
  r->path_ = path;
  r->file_ = std::fopen(path.c_str(), "rb");
  if (!r->file_) {
    *error = path + ": cannot open for reading";
    return nullptr;
  }
  char magic[sizeof(kMagic) - 1];
  if (std::fread(magic, 1, sizeof magic, r->file_) != sizeof magic || std::string(magic, sizeof magic) != kMagic) {
    *error = path + ": not a lintel recording";
    return nullptr;
  }
  std::string e;
  r->follow_ = true;  // the header is what matters here; the record after it may be unfinished
  r->Next(&e);
  r->follow_ = false;
  if (!e.empty() || !r->header_.t0) {
    *error = path + ": the recording has no header" + (e.empty() ? "" : " (" + e + ")");
    return nullptr;
  }
  std::fseek(r->file_, long(sizeof magic), SEEK_SET);
  r->record_ = 0;
  return r;
}

RecordingReader::~RecordingReader() {
  if (file_) std::fclose(file_);
}

std::optional<std::variant<StepInput, RecordedPacket>> RecordingReader::Next(std::string* error) {
  for (;;) {
    const long start = std::ftell(file_);
    char type;
    if (std::fread(&type, 1, 1, file_) != 1) {  // the end
      std::clearerr(file_);
      return std::nullopt;
    }
    ++record_;
    auto damaged = [&](const std::string& what) -> std::optional<std::variant<StepInput, RecordedPacket>> {
      if (follow_ && what.find("truncated") != std::string::npos) {
        std::clearerr(file_);
        std::fseek(file_, start, SEEK_SET);  // not written yet: read it again later
        --record_;
        return std::nullopt;
      }
      *error = path_ + ": record " + std::to_string(record_) + ": " + what;
      return std::nullopt;
    };
    uint32_t n = 0;
    if (!ReadU32(file_, &n) || n > kMaxRecord) return damaged("truncated or damaged length");
    std::string text(n, '\0');
    if (std::fread(text.data(), 1, n, file_) != n) return damaged("truncated");
    json j;
    try {
      j = json::parse(text);
    } catch (const std::exception&) {
      return damaged("not JSON");
    }
    try {
      if (type == 'H') {
        header_.config_json = j.at("config").get<std::string>();
        header_.t0 = j.at("t0").get<double>();
        header_.source = j.at("source").get<std::string>();
        continue;
      }
      if (type == 'P') {
        RecordedPacket p;
        p.time_s = j.at("t").get<double>();
        p.link = j.at("link").get<std::string>();
        p.sent = j.at("sent").get<bool>();
        p.packet = {j.at("type").get<uint8_t>(), j.at("payload").get<uint16_t>()};
        p.text = j.at("text").get<std::string>();
        p.problem = j.at("problem").get<bool>();
        return p;
      }
      if (type != 'S') return damaged(std::string("unknown record type '") + type + "'");
      StepInput in;
      in.now_s = j.at("now").get<double>();
      in.devices = DevicesFromJson(j.at("devices"));
      uint32_t png_n = 0;
      if (!ReadU32(file_, &png_n) || png_n > kMaxRecord) return damaged("truncated frame length");
      std::vector<uchar> png(png_n);
      if (std::fread(png.data(), 1, png_n, file_) != png_n) return damaged("truncated frame");
      if (j.contains("frame")) {
        CameraFrame f;
        f.index = j["frame"].at("index").get<int>();
        f.time_s = j["frame"].at("time").get<double>();
        f.image = cv::imdecode(png, cv::IMREAD_COLOR);
        if (f.image.empty()) return damaged("frame " + std::to_string(f.index) + " does not decode");
        in.frame = std::move(f);
      }
      return in;
    } catch (const std::exception& e) {
      return damaged(std::string("bad fields: ") + e.what());
    }
  }
}

}  // namespace lintel::loop
