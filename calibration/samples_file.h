// The samples file that calibration captures write and every fit reads (`calibrate
// --samples`, the Calibration page): per sample, the tape-measured distance and the stripe's
// row, and, for a captured one, how it was measured (target columns, each laser pair's row and
// frames, the front sonar's range) so a calibration can be refitted or audited later:
//
//   {"samples": [{"distance_m": 1.2, "row": 312.4, "columns": 180,
//                 "span": [230, 410], "sonar_m": 1.21, "source": "v4l2:/dev/video0",
//                 "pairs": [{"row": 312.41, "off": "samples.frames/s03-p1-off.png",
//                            "on": "samples.frames/s03-p1-on.png"}, ...]}, ...]}
//
// Frames live in FILE.frames/ beside it (paths relative to FILE's folder). Writes are atomic:
// the frames first, then the JSON, so the file never names a frame that is not there.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/laser/laser_model.h"

namespace lintel::calibration {

struct StoredPair {
  double row = 0;       // this pair's median row (px)
  std::string off, on;  // frame files, relative to the samples file's folder ("" none)
};

struct StoredSample {
  LaserCalibration::Sample sample;
  std::optional<int> span_first, span_last;  // the target's columns (px)
  std::optional<double> sonar_m;             // the front sonar when it was captured
  std::string source;                        // the camera it came from
  std::vector<StoredPair> pairs;
};

struct SamplesFile {
  std::vector<StoredSample> samples;
  std::vector<LaserCalibration::Sample> Plain() const;
};

// A file that is not there is an empty set only when `missing_ok` (for --append).
std::optional<SamplesFile> LoadSamplesFile(const std::string& path, bool missing_ok,
                                           std::string* error);
bool SaveSamplesFile(const std::string& path, const SamplesFile& file, std::string* error);

// Writes the pairs' frames as PNG into PATH.frames/ (atomically, one file each) and records
// their names in *sample, which becomes sample number `index` (from 1) of the file.
struct PairImages {
  cv::Mat off, on;
};
bool SavePairFrames(const std::string& path, int index, const std::vector<PairImages>& frames,
                    StoredSample* sample, std::string* error);

// Reads a stored frame back (path relative to the samples file); empty when missing.
cv::Mat LoadStoredFrame(const std::string& samples_path, const std::string& name);

}  // namespace lintel::calibration
