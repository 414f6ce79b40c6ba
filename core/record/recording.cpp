#include "core/record/recording.h"

#include <unistd.h>

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/util/guarded.h"
#include "core/util/json_read.h"
#include "core/util/utf8.h"

namespace lintel::loop {

using nlohmann::json;

namespace {
// Format 2: every record ends with the CRC-32 of its bytes, and the file with an 'E' record,
// so a flipped byte and a file cut at a record boundary are both named as damage.
constexpr char kMagic[] = "LINTELREC 2\n";
constexpr char kMagicV1[] = "LINTELREC 1\n";
constexpr uint32_t kMaxRecord = 64u << 20;  // 64 MiB: anything larger is damage

// CRC-32 (IEEE 802.3, as zlib and PNG): detects every burst of up to 32 flipped bits.
uint32_t Crc32(uint32_t crc, const void* data, size_t n) {
  static const auto table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  crc = ~crc;
  const auto* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

void PutU32(std::string* out, uint32_t v) {
  const char b[4] = {char(v), char(v >> 8), char(v >> 16), char(v >> 24)};
  out->append(b, 4);
}
bool ReadU32(std::FILE* f, uint32_t* v, uint32_t* crc) {
  uint8_t b[4];
  if (std::fread(b, 1, 4, f) != 4) return false;
  *v = uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
  if (crc) *crc = Crc32(*crc, b, 4);
  return true;
}

json DevicesToJson(const DeviceView& d) {
  json j = {{"controller_ok", d.controller_ok},
            {"glove_ok", d.glove_ok},
            {"last_report_s", d.last_report_s},
            {"pan", d.pan}};
  j["laser_on"] = d.laser_on ? json(*d.laser_on) : json(nullptr);
  if (d.uncommanded_laser) j["uncommanded_laser"] = d.uncommanded_laser;
  return j;
}
DeviceView DevicesFromJson(const json& j) {
  DeviceView d;
  d.controller_ok = j.at("controller_ok").get<bool>();
  d.glove_ok = j.at("glove_ok").get<bool>();
  d.last_report_s = j.at("last_report_s").get<double>();
  d.pan = j.at("pan").get<int>();
  if (!j.at("laser_on").is_null()) d.laser_on = j.at("laser_on").get<bool>();
  if (j.contains("uncommanded_laser"))
    d.uncommanded_laser = j.at("uncommanded_laser").get<size_t>();
  return d;
}
}  // namespace

std::unique_ptr<RecordingWriter> RecordingWriter::Open(const std::string& path,
                                                       std::string* error) {
  std::unique_ptr<RecordingWriter> w(new RecordingWriter);
  w->path_ = path;
  if (!w->file_.Open(path, error)) return nullptr;
  w->file_.Write({kMagic, sizeof(kMagic) - 1});
  w->thread_ = GuardedThread(
      "recording writer", [p = w.get()] { p->Run(); },
      [p = w.get()](const std::string& message) {
        std::lock_guard<std::mutex> lock(p->mu_);
        p->failed_ = true;
        p->failure_ = message;
      });
  return w;
}

RecordingWriter::~RecordingWriter() {
  // Not closed: the session did not end properly, so the file stays .partial, without its end
  // marker, and nothing older is replaced.
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
  file_.Abandon();
}

void RecordingWriter::Header(const RecordingHeader& h) {
  std::lock_guard<std::mutex> lock(mu_);
  queue_.push_back(
      {'H',
       JsonText(json{{"config", h.config_json}, {"t0", h.t0}, {"source", Utf8Safe(h.source)}}),
       {}});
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
  queue_.push_back({'S', JsonText(j), image});
  cv_.notify_one();
}

void RecordingWriter::Packet(double time_s, const std::string& link, bool sent,
                             const protocol::Packet& p, const std::string& text, bool problem) {
  json j = {{"t", time_s},          {"link", link}, {"sent", sent},      {"type", p.type},
            {"payload", p.payload}, {"text", text}, {"problem", problem}};
  std::lock_guard<std::mutex> lock(mu_);
  queue_.push_back({'P', JsonText(j), {}});
  cv_.notify_one();
}

void RecordingWriter::Speech(const RecordedSpeech& sp) {
  json j = {{"t", sp.time_s},
            {"what", sp.what},
            {"text", sp.text},
            {"doorway", sp.doorway},
            {"why", sp.why}};
  std::lock_guard<std::mutex> lock(mu_);
  queue_.push_back({'T', JsonText(j), {}});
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
    FaultPoint("recording writer");
    std::vector<uchar> png;
    if (!item.image.empty())
      cv::imencode(".png", item.image, png, {cv::IMWRITE_PNG_COMPRESSION, 1});
    std::string record(1, item.type);
    PutU32(&record, uint32_t(item.json.size()));
    record += item.json;
    if (item.type == 'S') {
      PutU32(&record, uint32_t(png.size()));
      if (!png.empty()) record.append(reinterpret_cast<const char*>(png.data()), png.size());
    }
    PutU32(&record, Crc32(0, record.data(), record.size()));
    file_.Write(record);
    ++records_;
    if (!file_.Flush()) {
      std::lock_guard<std::mutex> lock(mu_);
      failed_ = true;
    }
  }
}

bool RecordingWriter::Close(std::string* error) {
  if (!file_.is_open()) return !failed_;
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
  // The end marker: a reader that finds none knows the file was cut off.
  const std::string end_json = json{{"records", records_}}.dump();
  std::string record(1, 'E');
  PutU32(&record, uint32_t(end_json.size()));
  record += end_json;
  PutU32(&record, Crc32(0, record.data(), record.size()));
  file_.Write(record);
  std::string e;
  if (failed_ || !file_.Commit(&e)) {
    if (error) *error = !failure_.empty() ? failure_ : e.empty() ? file_.error() : e;
    if (error && error->empty()) *error = file_.writing_path() + ": write failed";
    file_.Abandon();
    return false;
  }
  return true;
}

std::unique_ptr<RecordingReader> RecordingReader::Open(const std::string& path, std::string* error,
                                                       bool* damaged) {
  if (damaged) *damaged = false;
  std::unique_ptr<RecordingReader> r(new RecordingReader);
  r->path_ = path;
  r->file_ = std::fopen(path.c_str(), "rb");
  if (!r->file_) {
    *error = path + ": cannot open for reading";
    return nullptr;
  }
  char magic[sizeof(kMagic) - 1];
  const bool read = std::fread(magic, 1, sizeof magic, r->file_) == sizeof magic;
  if (read && std::string(magic, sizeof magic) == kMagicV1) {
    *error = path + ": a format 1 recording (an older lintel, without checksums); record it again";
    return nullptr;
  }
  if (!read || std::string(magic, sizeof magic) != kMagic) {
    *error = path + ": not a lintel recording";
    return nullptr;
  }
  std::string e;
  r->follow_ = true;  // the header is what matters here; the record after it may be unfinished
  r->Next(&e);
  r->follow_ = false;
  if (!e.empty() || !r->header_.t0) {
    if (damaged) *damaged = true;
    // A damaged first record is the header itself: said so, not "no header ... record 2".
    const std::string what = e.rfind(path + ": ", 0) == 0 ? e.substr(path.size() + 2) : e;
    *error = path + (e.empty() ? ": the recording has no header"
                               : ": its first record, the header, cannot be read (" + what + ")");
    return nullptr;
  }
  std::fseek(r->file_, long(sizeof magic), SEEK_SET);
  r->record_ = 0;
  return r;
}

RecordingReader::Position RecordingReader::Tell() const { return {std::ftell(file_), record_}; }

bool RecordingReader::SeekTo(const Position& at) {
  std::clearerr(file_);
  ended_ = false;
  record_ = at.record;
  return std::fseek(file_, at.offset, SEEK_SET) == 0;
}

RecordingReader::~RecordingReader() {
  if (file_) std::fclose(file_);
}

std::optional<RecordingReader::Record> RecordingReader::Next(std::string* error) {
  for (;;) {
    if (ended_) return std::nullopt;
    const long start = std::ftell(file_);
    char type;
    if (std::fread(&type, 1, 1, file_) != 1) {
      std::clearerr(file_);
      // Being written: the rest is still to come. Finished: the end marker is missing.
      if (!follow_)
        *error = path_ + ": truncated: no end marker after record " + std::to_string(record_) +
                 " (the recording was cut off)";
      return std::nullopt;
    }
    ++record_;
    auto damaged = [&](const std::string& what) -> std::optional<Record> {
      if (follow_ && what.find("truncated") != std::string::npos) {
        std::clearerr(file_);
        std::fseek(file_, start, SEEK_SET);  // not written yet: read it again later
        --record_;
        return std::nullopt;
      }
      *error = path_ + ": record " + std::to_string(record_) + ": " + what;
      return std::nullopt;
    };
    uint32_t crc = Crc32(0, &type, 1);
    uint32_t n = 0;
    if (!ReadU32(file_, &n, &crc) || n > kMaxRecord) return damaged("truncated or damaged length");
    std::string text(n, '\0');
    if (std::fread(text.data(), 1, n, file_) != n) return damaged("truncated");
    crc = Crc32(crc, text.data(), n);
    std::vector<uchar> png;
    if (type == 'S') {
      uint32_t png_n = 0;
      if (!ReadU32(file_, &png_n, &crc) || png_n > kMaxRecord)
        return damaged("truncated frame length");
      png.resize(png_n);
      if (png_n && std::fread(png.data(), 1, png_n, file_) != png_n)
        return damaged("truncated frame");
      crc = Crc32(crc, png.data(), png_n);
    }
    uint32_t stored = 0;
    if (!ReadU32(file_, &stored, nullptr)) return damaged("truncated checksum");
    if (stored != crc) return damaged("checksum mismatch (the file is damaged)");
    std::string parse_error;
    const std::optional<json> parsed = ParseJsonStrict(text, &parse_error);
    if (!parsed) return damaged(parse_error);
    const json& j = *parsed;
    try {
      if (type == 'H') {
        header_.config_json = j.at("config").get<std::string>();
        header_.t0 = j.at("t0").get<double>();
        header_.source = j.at("source").get<std::string>();
        continue;
      }
      if (type == 'E') {
        const long records = j.at("records").get<long>();
        if (records != record_ - 1)
          return damaged("the end marker counts " + std::to_string(records) +
                         " records, the file has " + std::to_string(record_ - 1));
        ended_ = true;
        return std::nullopt;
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
      if (type == 'T') {
        RecordedSpeech sp;
        sp.time_s = j.at("t").get<double>();
        sp.what = j.at("what").get<std::string>();
        sp.text = j.at("text").get<std::string>();
        sp.doorway = j.at("doorway").get<int>();
        sp.why = j.at("why").get<std::string>();
        return sp;
      }
      if (type != 'S') return damaged(std::string("unknown record type '") + type + "'");
      StepInput in;
      in.now_s = j.at("now").get<double>();
      in.devices = DevicesFromJson(j.at("devices"));
      if (j.contains("frame")) {
        CameraFrame f;
        f.index = j["frame"].at("index").get<int>();
        f.time_s = j["frame"].at("time").get<double>();
        f.image = cv::imdecode(png, cv::IMREAD_COLOR);
        if (f.image.empty())
          return damaged("frame " + std::to_string(f.index) + " does not decode");
        in.frame = std::move(f);
      }
      return in;
    } catch (const std::exception& e) {
      return damaged(std::string("bad fields: ") + ReadingError(e));
    }
  }
}

}  // namespace lintel::loop
