// The video labels reader, writer and per-frame scoring.
#include "core/eval/video_labels.h"

#include <nlohmann/json.hpp>

#include "core/detect/coverage_match.h"
#include "core/util/json_read.h"

namespace lintel {

using nlohmann::json;

namespace {

// [x0, y0, x1, y1], inclusive integers, x0 <= x1 and y0 <= y1, none negative.
bool ReadBox(const json& j, cv::Rect2f* out, std::string* why) {
  if (!j.is_array() || j.size() != 4) {
    *why = "bbox must be [x0, y0, x1, y1]";
    return false;
  }
  int v[4];
  for (size_t i = 0; i < 4; ++i) {
    if (!j[i].is_number_integer()) {
      *why = "bbox values must be whole pixels";
      return false;
    }
    const auto x = j[i].get<long long>();
    if (x < 0 || x > 100000) {
      *why = "bbox value " + std::to_string(x) + " is outside 0-100000";
      return false;
    }
    v[i] = int(x);
  }
  if (v[2] < v[0] || v[3] < v[1]) {
    *why = "bbox has x1 < x0 or y1 < y0";
    return false;
  }
  *out = cv::Rect2f(float(v[0]), float(v[1]), float(v[2] - v[0] + 1), float(v[3] - v[1] + 1));
  return true;
}

bool OnlyKeys(const json& j, std::initializer_list<const char*> keys, std::string* why) {
  for (const auto& item : j.items()) {
    bool known = false;
    for (const char* k : keys) known |= item.key() == k;
    if (!known) {
      *why = "unknown key \"" + item.key() + "\"";
      return false;
    }
  }
  return true;
}

std::optional<VideoFrameLabels> ReadLine(const json& j, std::string* why) {
  if (!j.is_object()) {
    *why = "each line must be a JSON object";
    return std::nullopt;
  }
  if (!OnlyKeys(j, {"frame", "doors", "distractors"}, why)) return std::nullopt;
  VideoFrameLabels f;
  if (!j.contains("frame") || !j["frame"].is_number_integer() || j["frame"].get<long long>() < 0 ||
      j["frame"].get<long long>() > 100000000) {
    *why = "\"frame\" must be a whole number from 0";
    return std::nullopt;
  }
  f.frame = j["frame"].get<int>();
  if (!ReadDoorLabels(j, kNearMinHeightPx, &f, why)) return std::nullopt;
  return f;
}

}  // namespace

bool ReadDoorLabels(const json& j, float near_min_height, VideoFrameLabels* out, std::string* why) {
  VideoFrameLabels& f = *out;
  for (const char* list : {"doors", "distractors"})
    if (j.contains(list) && !j[list].is_array()) {
      *why = std::string("\"") + list + "\" must be a list";
      return false;
    }
  if (j.contains("doors"))
    for (size_t i = 0; i < j["doors"].size(); ++i) {
      const json& d = j["doors"][i];
      const std::string at = "doors[" + std::to_string(i) + "]: ";
      VideoDoorLabel door;
      std::string w;
      if (!d.is_object() || !OnlyKeys(d, {"bbox", "visible", "near"}, &w) ||
          !ReadBox(d.value("bbox", json()), &door.box, &w)) {
        *why = at + (w.empty() ? "expected {\"bbox\", \"visible\", \"near\"}" : w);
        return false;
      }
      const std::string visible = d.value("visible", std::string("full"));
      const std::string near = d.value(
          "near", door.box.height >= near_min_height ? std::string("yes") : std::string("no"));
      if ((visible != "full" && visible != "partial") || (near != "yes" && near != "no")) {
        *why = at + "\"visible\" is full or partial, \"near\" is yes or no";
        return false;
      }
      door.full = visible == "full";
      door.near = near == "yes";
      f.doors.push_back(door);
    }
  if (j.contains("distractors"))
    for (size_t i = 0; i < j["distractors"].size(); ++i) {
      const json& d = j["distractors"][i];
      VideoDistractor x;
      std::string w;
      if (!d.is_object() || !OnlyKeys(d, {"bbox", "type"}, &w) ||
          !ReadBox(d.value("bbox", json()), &x.box, &w) || !d.contains("type") ||
          !d["type"].is_string() || d["type"].get<std::string>().empty()) {
        *why = "distractors[" + std::to_string(i) +
               "]: " + (w.empty() ? "expected {\"bbox\", \"type\": \"...\"}" : w);
        return false;
      }
      x.type = d["type"].get<std::string>();
      f.distractors.push_back(x);
    }
  return true;
}

static json BoxJson(const cv::Rect2f& r) {
  return json::array({int(std::lround(r.x)), int(std::lround(r.y)),
                      int(std::lround(r.x + r.width - 1)), int(std::lround(r.y + r.height - 1))});
}

json DoorLabelsJson(const VideoFrameLabels& f) {
  json doors = json::array(), distractors = json::array();
  for (const VideoDoorLabel& d : f.doors)
    doors.push_back({{"bbox", BoxJson(d.box)},
                     {"visible", d.full ? "full" : "partial"},
                     {"near", d.near ? "yes" : "no"}});
  for (const VideoDistractor& d : f.distractors)
    distractors.push_back({{"bbox", BoxJson(d.box)}, {"type", d.type}});
  return {{"doors", doors}, {"distractors", distractors}};
}

std::optional<std::vector<VideoFrameLabels>> ParseVideoLabels(std::string_view text,
                                                              const std::string& origin,
                                                              std::string* error) {
  std::vector<VideoFrameLabels> out;
  size_t start = 0;
  for (int line = 1; start < text.size(); ++line) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view l = text.substr(start, end - start);
    start = end + 1;
    if (l.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    auto fail = [&](const std::string& why) {
      *error = origin + ":" + std::to_string(line) + ": " + why;
      return std::nullopt;
    };
    std::string why;
    const std::optional<json> j = ParseJsonStrict(l, &why);
    if (!j) return fail(why);
    std::optional<VideoFrameLabels> f = ReadLine(*j, &why);
    if (!f) return fail(why);
    if (!out.empty() && f->frame <= out.back().frame)
      return fail("frame " + std::to_string(f->frame) + " after frame " +
                  std::to_string(out.back().frame) +
                  ": lines must be sorted by frame, each frame once");
    out.push_back(std::move(*f));
  }
  return out;
}

std::optional<std::vector<VideoFrameLabels>> LoadVideoLabels(const std::string& path,
                                                             std::string* error) {
  std::string text;
  if (!ReadFileBounded(path, kMaxJsonFileBytes, &text, error, "labels file")) return std::nullopt;
  return ParseVideoLabels(text, path, error);
}

std::string VideoLabelsToJsonl(const std::vector<VideoFrameLabels>& labels) {
  std::string out;
  for (const VideoFrameLabels& f : labels) {
    const json boxes = DoorLabelsJson(f);
    out +=
        json{{"frame", f.frame}, {"doors", boxes["doors"]}, {"distractors", boxes["distractors"]}}
            .dump() +
        "\n";
  }
  return out;
}

VideoFrameScore ScoreVideoFrame(const std::vector<cv::Rect2f>& detections,
                                const VideoFrameLabels& labels, double min_iou,
                                double distractor_iou) {
  VideoFrameScore s;
  for (const VideoDoorLabel& d : labels.doors) s.required += d.Required();
  std::vector<bool> taken(labels.doors.size(), false);
  s.detection_door.assign(detections.size(), -1);
  s.detection_distractor.assign(detections.size(), -1);
  for (size_t k = 0; k < detections.size(); ++k) {
    float best = float(min_iou);
    for (size_t i = 0; i < labels.doors.size(); ++i) {
      if (taken[i]) continue;
      const float iou = IoU(detections[k], labels.doors[i].box);
      if (iou >= best) {
        best = iou;
        s.detection_door[k] = int(i);
      }
    }
    if (s.detection_door[k] >= 0) {
      taken[size_t(s.detection_door[k])] = true;
      continue;
    }
    float best_d = float(distractor_iou);
    for (size_t i = 0; i < labels.distractors.size(); ++i) {
      const float iou = IoU(detections[k], labels.distractors[i].box);
      if (iou >= best_d) {
        best_d = iou;
        s.detection_distractor[k] = int(i);
      }
    }
  }
  for (size_t i = 0; i < labels.doors.size(); ++i)
    if (labels.doors[i].Required() && !taken[i]) s.missed.push_back(int(i));
  return s;
}

}  // namespace lintel
