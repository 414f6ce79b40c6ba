// A loop recording (`lintel --no-gui loop --record`, run mode) as a frame source: the bench
// steps through its camera frames exactly, and `eval` scores them against video labels.
#pragma once

#include <memory>
#include <string>

#include "core/sources/frame_source.h"

namespace lintel {

// nullptr with *error when the file is not a recording or is damaged before its first frame.
// Frames are counted from 0 in recording order; frames taken while the controller reported the
// laser on are named "laser on". A recording damaged part way gives the frames before the damage.
std::unique_ptr<FrameSource> OpenRecordingSource(const std::string& path, std::string* error);

}  // namespace lintel
