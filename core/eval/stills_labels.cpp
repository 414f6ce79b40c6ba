// The stills labels reader and writer.
#include "core/eval/stills_labels.h"

#include <opencv2/imgproc.hpp>
#include <set>

#include "core/util/json_read.h"
#include "core/util/utf8.h"

namespace lintel {

using nlohmann::json;

namespace {

std::optional<StillLabels> ReadStill(const json& j, int index, std::string* why) {
  if (!j.is_object()) {
    *why = "each line must be a JSON object";
    return std::nullopt;
  }
  static const std::set<std::string> kKeys = {"image", "repository", "commit", "path",
                                              "md5",   "rotate",     "width",  "height",
                                              "doors", "distractors"};
  for (const auto& item : j.items())
    if (!kKeys.count(item.key())) {
      *why = "unknown key \"" + item.key() + "\"";
      return std::nullopt;
    }
  StillLabels s;
  if (!j.contains("image") || !j["image"].is_string() || j["image"].get<std::string>().empty()) {
    *why = "\"image\" must name the file";
    return std::nullopt;
  }
  s.image = j["image"].get<std::string>();
  for (auto [key, field] : {std::pair{"repository", &s.repository}, std::pair{"commit", &s.commit},
                            std::pair{"path", &s.path}, std::pair{"md5", &s.md5}}) {
    if (!j.contains(key)) continue;
    if (!j[key].is_string()) {
      *why = std::string("\"") + key + "\" must be text";
      return std::nullopt;
    }
    *field = j[key].get<std::string>();
  }
  const auto rotate =
      j.contains("rotate") ? JsonInt(j["rotate"], 0, 270) : std::optional<long long>(0);
  if (!rotate || *rotate % 90 != 0) {
    *why = "\"rotate\" is 0, 90, 180 or 270 (clockwise degrees)";
    return std::nullopt;
  }
  s.rotate = int(*rotate);
  const auto w = j.contains("width") ? JsonInt(j["width"], 16, 20000) : std::nullopt;
  const auto h = j.contains("height") ? JsonInt(j["height"], 16, 20000) : std::nullopt;
  if (!w || !h) {
    *why = "\"width\" and \"height\" (16-20000 px) give the upright image the boxes are drawn on";
    return std::nullopt;
  }
  s.width = int(*w);
  s.height = int(*h);
  s.labels.frame = index;
  if (!ReadDoorLabels(j, kNearMinHeightShare * float(s.height), &s.labels, why))
    return std::nullopt;
  for (const auto& d : s.labels.doors)
    if (d.box.x + d.box.width > float(s.width) + 1 ||
        d.box.y + d.box.height > float(s.height) + 1) {
      *why = "a door's bbox leaves the " + std::to_string(s.width) + "x" +
             std::to_string(s.height) + " image";
      return std::nullopt;
    }
  return s;
}

}  // namespace

std::optional<std::vector<StillLabels>> ParseStillsLabels(std::string_view text,
                                                          const std::string& origin,
                                                          std::string* error) {
  std::vector<StillLabels> out;
  std::set<std::string> seen;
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
    std::optional<StillLabels> s = ReadStill(*j, int(out.size()), &why);
    if (!s) return fail(why);
    if (!seen.insert(s->image).second) return fail("\"" + s->image + "\" is labelled twice");
    out.push_back(std::move(*s));
  }
  return out;
}

std::optional<std::vector<StillLabels>> LoadStillsLabels(const std::string& path,
                                                         std::string* error) {
  std::string text;
  if (!ReadFileBounded(path, kMaxJsonFileBytes, &text, error, "stills labels file"))
    return std::nullopt;
  return ParseStillsLabels(text, path, error);
}

std::string StillsLabelsToJsonl(const std::vector<StillLabels>& stills) {
  std::string out;
  for (const StillLabels& s : stills) {
    json j = {{"image", Utf8Safe(s.image)}};
    if (!s.repository.empty()) j["repository"] = s.repository;
    if (!s.commit.empty()) j["commit"] = s.commit;
    if (!s.path.empty()) j["path"] = Utf8Safe(s.path);
    if (!s.md5.empty()) j["md5"] = s.md5;
    if (s.rotate) j["rotate"] = s.rotate;
    j["width"] = s.width;
    j["height"] = s.height;
    const json boxes = DoorLabelsJson(s.labels);
    j["doors"] = boxes["doors"];
    j["distractors"] = boxes["distractors"];
    out += JsonText(j) + "\n";
  }
  return out;
}

cv::Mat UprightStill(const cv::Mat& stored, const StillLabels& still) {
  cv::Mat up;
  switch (still.rotate) {
    case 90:
      cv::rotate(stored, up, cv::ROTATE_90_CLOCKWISE);
      break;
    case 180:
      cv::rotate(stored, up, cv::ROTATE_180);
      break;
    case 270:
      cv::rotate(stored, up, cv::ROTATE_90_COUNTERCLOCKWISE);
      break;
    default:
      up = stored;
  }
  if (up.cols != still.width || up.rows != still.height)
    cv::resize(up, up, {still.width, still.height}, 0, 0, cv::INTER_AREA);
  return up;
}

}  // namespace lintel
