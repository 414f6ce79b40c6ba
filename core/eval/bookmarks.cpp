#include "core/eval/bookmarks.h"

#include "core/detect/coverage_match.h"
#include "core/util/json_read.h"
#include "core/util/utf8.h"

namespace lintel {

using nlohmann::json;

const char* ToString(BookmarkKind k) {
  switch (k) {
    case BookmarkKind::kCorrect:
      return "correct";
    case BookmarkKind::kMissedDoor:
      return "missed_door";
    case BookmarkKind::kFalsePositive:
      return "false_positive";
  }
  return "?";
}

std::optional<BookmarkKind> BookmarkKindFromString(const std::string& s) {
  for (BookmarkKind k :
       {BookmarkKind::kCorrect, BookmarkKind::kMissedDoor, BookmarkKind::kFalsePositive})
    if (s == ToString(k)) return k;
  return std::nullopt;
}

std::string BookmarksToJson(const BookmarkFile& f) {
  json list = json::array();
  for (const Bookmark& b : f.bookmarks) {
    json boxes = json::array();
    for (const cv::Rect2f& r : b.detections) boxes.push_back({r.x, r.y, r.width, r.height});
    list.push_back(
        {{"frame", b.frame}, {"note", b.note}, {"kind", ToString(b.kind)}, {"detections", boxes}});
  }
  const char* laser = f.sim.sim_laser == SimLaser::kOn          ? "on"
                      : f.sim.sim_laser == SimLaser::kAlternate ? "alternate"
                                                                : "off";
  json root = {{"lintel_bookmarks_version", kBookmarksVersion},
               {"source", f.source},
               {"frame_fit", ToString(f.frame_fit)},
               {"sim", {{"seed", f.sim.sim_seed}, {"speed", f.sim.sim_speed}, {"laser", laser}}},
               {"bookmarks", list}};
  return JsonText(root, 2) + "\n";
}

std::optional<BookmarkFile> ParseBookmarks(const std::string& text, const std::string& origin,
                                           std::string* error) {
  std::string parse_error;
  const std::optional<json> parsed = ParseJsonStrict(text, &parse_error);
  if (!parsed) {
    *error = origin + ": " + parse_error;
    return std::nullopt;
  }
  const json& root = *parsed;
  try {
    if (root.value("lintel_bookmarks_version", 0) != kBookmarksVersion) {
      *error = origin + ": lintel_bookmarks_version: expected " + std::to_string(kBookmarksVersion);
      return std::nullopt;
    }
    BookmarkFile f;
    f.source = root.at("source").get<std::string>();
    const auto fit = FrameFitFromString(root.value("frame_fit", "fit"));
    if (!fit) {
      *error = origin + ": frame_fit: expected fit, stretch or native";
      return std::nullopt;
    }
    f.frame_fit = *fit;
    if (root.contains("sim")) {
      const json& s = root["sim"];
      f.sim.sim_seed = s.value("seed", 0u);
      f.sim.sim_speed = s.value("speed", 0.0);
      const std::string laser = s.value("laser", "off");
      f.sim.sim_laser = laser == "on"          ? SimLaser::kOn
                        : laser == "alternate" ? SimLaser::kAlternate
                                               : SimLaser::kOff;
    }
    const json& list = root.at("bookmarks");
    for (size_t i = 0; i < list.size(); ++i) {
      const json& j = list[i];
      const std::string where = origin + ": bookmarks[" + std::to_string(i) + "]";
      Bookmark b;
      const auto frame = JsonInt(j.at("frame"), 0, 100000000);
      b.note = j.value("note", "");
      const auto kind = BookmarkKindFromString(j.value("kind", "correct"));
      if (!kind || !frame) {
        *error = where + ": " +
                 (kind ? "frame must be a whole number from 0 to 100000000"
                       : "kind must be correct, missed_door or false_positive");
        return std::nullopt;
      }
      b.frame = int(*frame);
      b.kind = *kind;
      for (const json& r : j.at("detections"))
        b.detections.emplace_back(r.at(0).get<float>(), r.at(1).get<float>(), r.at(2).get<float>(),
                                  r.at(3).get<float>());
      f.bookmarks.push_back(b);
    }
    return f;
  } catch (const json::exception& e) {
    *error = origin + ": " + ReadingError(e);
    return std::nullopt;
  }
}

BookmarkCheck CheckBookmark(const Bookmark& b, const std::vector<cv::Rect2f>& now, double iou) {
  auto matched = [&](const cv::Rect2f& r, const std::vector<cv::Rect2f>& set) {
    for (const cv::Rect2f& s : set)
      if (IoU(r, s) >= iou) return true;
    return false;
  };
  int lost = 0, added = 0;
  for (const cv::Rect2f& r : b.detections) lost += !matched(r, now);
  for (const cv::Rect2f& r : now) added += !matched(r, b.detections);
  const std::string delta = std::to_string(added) + " new, " + std::to_string(lost) + " gone";
  BookmarkCheck c;
  switch (b.kind) {
    case BookmarkKind::kCorrect:
      if (lost || added)
        c = {CheckStatus::kRegressed, "regressed: detections changed (" + delta + ")"};
      else
        c = {CheckStatus::kAsNoted, "as noted: the same detections"};
      break;
    case BookmarkKind::kMissedDoor:
      if (added)
        c = {CheckStatus::kFixed, "fixed: a new detection (" + delta + ")"};
      else
        c = {CheckStatus::kAsNoted, "as noted: still missed"};
      break;
    case BookmarkKind::kFalsePositive:
      if (lost && !added)
        c = {CheckStatus::kFixed, "fixed: the false detection is gone (" + delta + ")"};
      else if (lost || added)
        c = {CheckStatus::kAsNoted, "changed, still suspect (" + delta + ")"};
      else
        c = {CheckStatus::kAsNoted, "as noted: still detected"};
      break;
  }
  return c;
}

}  // namespace lintel
