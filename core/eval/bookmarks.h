// Bookmarks as a regression file: frames a user marked on the bench ("missed door", "false
// positive"), with the detections seen then, which `lintel --no-gui check` re-runs under a
// (new) configuration to say, per bookmark, whether the detections still match what the
// note records.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/sources/camera_frame.h"
#include "core/sources/frame_source.h"

namespace lintel {

inline constexpr int kBookmarksVersion = 1;

// What the note says about the frame's detections when it was marked.
enum class BookmarkKind {
  kCorrect,        // the detections are right: any change is a regression
  kMissedDoor,     // a door is not detected: a new detection would fix it
  kFalsePositive,  // a detection is wrong: it disappearing fixes it
};
const char* ToString(BookmarkKind k);
std::optional<BookmarkKind> BookmarkKindFromString(const std::string& s);

struct Bookmark {
  int frame = 0;
  std::string note;
  BookmarkKind kind = BookmarkKind::kCorrect;
  std::vector<cv::Rect2f> detections;  // frame pixels (640x480 camera frame), best first
};

struct BookmarkFile {
  std::string source;  // as the GUI opened it
  FrameFit frame_fit = FrameFit::kFit;
  SourceOptions sim;
  std::vector<Bookmark> bookmarks;
};

std::string BookmarksToJson(const BookmarkFile& file);
// nullopt with *error naming the file and the entry.
std::optional<BookmarkFile> ParseBookmarks(const std::string& text, const std::string& origin,
                                           std::string* error);

enum class CheckStatus { kAsNoted, kFixed, kRegressed };
struct BookmarkCheck {
  CheckStatus status = CheckStatus::kAsNoted;
  std::string text;  // "still missed", "fixed: 1 new detection", "regressed: 1 detection lost"
};
// Detections match when IoU >= `iou`.
BookmarkCheck CheckBookmark(const Bookmark& b, const std::vector<cv::Rect2f>& now,
                            double iou = 0.5);

}  // namespace lintel
