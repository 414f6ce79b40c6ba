// What the bench's main window holds besides its widgets and actions, each kind in a class
// named for it (the frame requests and their timings are in frame_requests.h).
#pragma once

#include <QString>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "core/config/config.h"
#include "core/record/recording.h"
#include "core/rig/pair_taker.h"

namespace lintel {

// The configuration being edited: where it was loaded from or saved to, and whether what is
// not undoable (calibration, devices, glove patterns) changed since.
struct EditedConfig {
  Config config;
  QString path;
  bool dirty = false;
};

// Where the transport is in the source.
struct TransportState {
  int frame = 0, frame_count = -1;  // -1: not known (a camera)
  int restore_frame = 0;            // the last session's frame, for the source it reopens
  double fps = 15;
  bool playing = false;
};

// The source open in the bench and what is shown of it.
struct OpenedSource {
  QString source, pending;                    // pending: asked for, not yet opened by the worker
  QString shown_name;                         // the image file shown (folders), for the title
  std::pair<QString, QString> video_labels;   // the video the metrics score, and its labels file
  std::optional<bool> range_shown_for_laser;  // the last source kind the Range dock followed
};

// File > Record (Ctrl+Shift+R): the loop recording the bench writes of what it shows.
struct BenchRecording {
  std::unique_ptr<loop::RecordingWriter> writer;
  QString path;
  int frames = 0, last_frame = -1;
};

// The rig session: the last laser pair taken, and whether the worker lent its camera.
struct RigSession {
  std::shared_ptr<const loop::LaserPair> last_pair;
  bool camera_released = false;
};

// A parameter edit in progress: live slider changes since the last committed step, and the
// values the metrics panel last computed with.
struct ParamEdit {
  bool dragging = false;
  std::vector<double> metrics_params;
};

}  // namespace lintel
