// What every kind of `eval` writes besides its report, one way for all of them: per-item JSON
// lines to --out (through the atomic writer: the old file stays until the run is complete),
// composite pictures to --save-dir (every --save-every items), and every failure said with
// the file it concerns. Opened before the first item, so an output that cannot be written is
// refused before any work.
#pragma once

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>

#include "core/util/atomic_file.h"

namespace lintel {

class EvalOutputs {
 public:
  // False with the reason said on stderr: --out cannot be opened, --save-dir cannot be made
  // or written in.
  bool Open(const std::string& out, const std::string& save_dir, int save_every);
  void Line(const nlohmann::json& line);
  bool WantsPicture(int item) const;  // item: the count of items so far, from 0
  void Picture(const std::string& name, const cv::Mat& image);  // into --save-dir
  // Commits --out; false when anything failed to write (said on stderr).
  bool Finish();
  // The run was interrupted: --out left as it was, its lines where they were written.
  void Abandon();

 private:
  OutputFile out_;
  std::string save_dir_;
  int save_every_ = 0;
  bool failed_ = false;
};

// An image written atomically, encoded by the file's extension (.png, .jpg, ...); a device or
// "-" is written through. False with *error for an unknown extension or a failed write.
bool WriteImageFile(const std::string& path, const cv::Mat& image, std::string* error);

}  // namespace lintel
