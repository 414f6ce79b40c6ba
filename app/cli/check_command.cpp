// `lintel --no-gui check --bookmarks FILE`: re-runs each bookmarked frame under the current
// configuration and says whether its detections still match what the bookmark's note records.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "app/cli/commands.h"
#include "core/detect/pipeline.h"
#include "core/detect/result_json.h"
#include "core/eval/bookmarks.h"
#include "core/sources/frame_cache.h"
#include "core/util/json_read.h"

namespace lintel {

int RunCheck(const CheckArgs& o, const Config& config) {
  std::string text, error;
  if (!ReadFileBounded(o.bookmarks_file, kMaxJsonFileBytes, &text, &error)) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  const auto file = ParseBookmarks(text, o.bookmarks_file, &error);
  if (!file) {
    std::cerr << "lintel: " << error << "\n";
    return kExitUsage;
  }
  auto frames = FrameCache::Open(file->source, file->sim, &error);
  if (!frames) {
    std::cerr << "lintel: " << error << "\n";
    return kExitCannotOpen;
  }
  int as_noted = 0, fixed = 0, regressed = 0, unreadable = 0;
  for (const Bookmark& b : file->bookmarks) {
    const FrameRead read = frames->Get(b.frame);
    if (read.status != FrameRead::Status::kFrame) {
      std::printf("frame %5d  \"%s\" (%s): cannot read the frame%s%s\n", b.frame, b.note.c_str(),
                  ToString(b.kind), read.error.empty() ? "" : ": ", read.error.c_str());
      ++unreadable;
      continue;
    }
    const CameraFrame camera = ToCameraFrame(read.image, file->frame_fit);
    const FrameResult result = DetectDoorways(camera.image, config.detector);
    const BookmarkCheck c = CheckBookmark(b, DoorBoxesInSource(result, {}));
    std::printf("frame %5d  \"%s\" (%s): %s\n", b.frame, b.note.c_str(), ToString(b.kind),
                c.text.c_str());
    (c.status == CheckStatus::kFixed       ? fixed
     : c.status == CheckStatus::kRegressed ? regressed
                                           : as_noted)++;
  }
  std::printf("%zu bookmarks: %d as noted, %d fixed, %d regressed%s\n", file->bookmarks.size(),
              as_noted, fixed, regressed,
              unreadable ? (", " + std::to_string(unreadable) + " unreadable").c_str() : "");
  if (unreadable) return kExitPartial;
  return regressed ? kExitCheckFailed : kExitOk;
}

}  // namespace lintel
