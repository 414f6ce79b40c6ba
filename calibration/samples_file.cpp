#include "calibration/samples_file.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/util/atomic_file.h"
#include "core/util/json_read.h"
#include "core/util/utf8.h"

namespace lintel::calibration {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<LaserCalibration::Sample> SamplesFile::Plain() const {
  std::vector<LaserCalibration::Sample> out;
  for (const StoredSample& s : samples) out.push_back(s.sample);
  return out;
}

std::optional<SamplesFile> LoadSamplesFile(const std::string& path, bool missing_ok,
                                           std::string* error) {
  std::error_code ec;
  if (missing_ok && !fs::exists(path, ec)) return SamplesFile{};
  std::string text;
  if (!ReadFileBounded(path, kMaxJsonFileBytes, &text, error, "samples file")) return std::nullopt;
  std::string parse_error;
  const std::optional<json> parsed = ParseJsonStrict(text, &parse_error);
  if (!parsed) {
    *error = path + ": " + parse_error;
    return std::nullopt;
  }
  SamplesFile out;
  size_t i = 0;
  try {
    const json& root = *parsed;
    const json& list = root.is_array() ? root : root.at("samples");
    if (!list.is_array()) throw std::runtime_error("\"samples\" is not a list");
    for (i = 0; i < list.size(); ++i) {
      const json& j = list[i];
      StoredSample s;
      s.sample.distance_m = j.at("distance_m").get<double>();
      s.sample.row = j.at("row").is_number() ? j["row"].get<double>() : std::nan("");
      s.sample.columns = j.value("columns", 1);
      if (j.contains("span")) {
        s.span_first = j["span"].at(0).get<int>();
        s.span_last = j["span"].at(1).get<int>();
      }
      if (j.contains("sonar_m") && j["sonar_m"].is_number()) s.sonar_m = j["sonar_m"].get<double>();
      s.source = j.value("source", "");
      for (const json& p : j.value("pairs", json::array()))
        s.pairs.push_back({p.at("row").is_null() ? std::nan("") : p["row"].get<double>(),
                           p.value("off", ""), p.value("on", "")});
      out.samples.push_back(std::move(s));
    }
  } catch (const std::exception& e) {
    *error = path + ": sample " + std::to_string(i + 1) + ": " + ReadingError(e) +
             " (expected {\"samples\": [{\"distance_m\": 1.0, \"row\": 312.4}, ...]})";
    return std::nullopt;
  }
  return out;
}

bool SaveSamplesFile(const std::string& path, const SamplesFile& file, std::string* error) {
  json list = json::array();
  for (const StoredSample& s : file.samples) {
    json j = {{"distance_m", s.sample.distance_m}, {"columns", s.sample.columns}};
    j["row"] = std::isfinite(s.sample.row) ? json(s.sample.row) : json(nullptr);
    if (s.span_first && s.span_last) j["span"] = {*s.span_first, *s.span_last};
    if (s.sonar_m) j["sonar_m"] = *s.sonar_m;
    if (!s.source.empty()) j["source"] = s.source;
    if (!s.pairs.empty()) {
      j["pairs"] = json::array();
      for (const StoredPair& p : s.pairs)  // a pair that found no row: null
        j["pairs"].push_back({{"row", std::isfinite(p.row) ? json(p.row) : json(nullptr)},
                              {"off", p.off},
                              {"on", p.on}});
    }
    list.push_back(j);
  }
  return WriteFileAtomically(path, JsonText(json{{"samples", list}}, 2) + "\n", error);
}

bool SavePairFrames(const std::string& path, int index, const std::vector<PairImages>& frames,
                    StoredSample* sample, std::string* error) {
  const fs::path file(path);
  const std::string dir_name = file.filename().string() + ".frames";
  const fs::path dir = file.parent_path() / dir_name;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    *error = dir.string() + ": cannot create the frames folder: " + ec.message();
    return false;
  }
  sample->pairs.resize(std::max(sample->pairs.size(), frames.size()));
  char stem[48];
  // A number no frame has yet (a sample removed by hand leaves its frames behind).
  for (;; ++index) {
    std::snprintf(stem, sizeof stem, "s%02d-p1-off.png", index);
    if (!fs::exists(dir / stem, ec)) break;
  }
  for (size_t k = 0; k < frames.size(); ++k) {
    for (const bool on : {false, true}) {
      std::snprintf(stem, sizeof stem, "s%02d-p%zu-%s.png", index, k + 1, on ? "on" : "off");
      std::vector<uchar> png;
      const cv::Mat& image = on ? frames[k].on : frames[k].off;
      if (image.empty() || !cv::imencode(".png", image, png)) {
        *error = "cannot encode " + std::string(stem);
        return false;
      }
      if (!WriteFileAtomically((dir / stem).string(),
                               {reinterpret_cast<const char*>(png.data()), png.size()}, error))
        return false;
      (on ? sample->pairs[k].on : sample->pairs[k].off) = dir_name + "/" + stem;
    }
  }
  return true;
}

cv::Mat LoadStoredFrame(const std::string& samples_path, const std::string& name) {
  if (name.empty()) return {};
  return cv::imread((fs::path(samples_path).parent_path() / name).string(), cv::IMREAD_COLOR);
}

}  // namespace lintel::calibration
