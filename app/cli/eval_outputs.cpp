#include "app/cli/eval_outputs.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "core/util/utf8.h"

namespace lintel {

namespace fs = std::filesystem;

bool WriteImageFile(const std::string& path, const cv::Mat& image, std::string* error) {
  std::string ext = fs::path(path).extension().string();
  if (path == "-" || ext.empty()) ext = ".png";
  std::vector<uchar> bytes;
  try {
    if (!cv::imencode(ext, image, bytes)) {
      *error = path + ": cannot encode the image as " + ext;
      return false;
    }
  } catch (const cv::Exception&) {
    *error = path + ": no image format for the extension '" + ext + "' (use .png or .jpg)";
    return false;
  }
  return WriteFileAtomically(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()},
                             error);
}

bool EvalOutputs::Open(const std::string& out, const std::string& save_dir, int save_every) {
  std::string error;
  if (!out.empty() && !out_.Open(out, &error)) {
    std::cerr << "lintel: " << error << "\n";
    return false;
  }
  save_dir_ = save_dir;
  save_every_ = save_every;
  if (save_dir_.empty()) return true;
  std::error_code ec;
  fs::create_directories(save_dir_, ec);
  if (ec || !fs::is_directory(save_dir_, ec)) {
    std::cerr << "lintel: --save-dir " << save_dir_
              << ": cannot create the folder: " << (ec ? ec.message() : "not a folder") << "\n";
    return false;
  }
  if (::access(save_dir_.c_str(), W_OK) != 0) {
    std::cerr << "lintel: --save-dir " << save_dir_
              << ": cannot write in it: " << std::strerror(errno) << "\n";
    return false;
  }
  return true;
}

void EvalOutputs::Line(const nlohmann::json& line) {
  if (out_.is_open()) out_.Write(JsonText(line) + "\n");
}

bool EvalOutputs::WantsPicture(int item) const {
  return !save_dir_.empty() && (save_every_ <= 1 || item % save_every_ == 0);
}

void EvalOutputs::Picture(const std::string& name, const cv::Mat& image) {
  if (failed_) return;  // said once
  std::string error;
  if (!WriteImageFile((fs::path(save_dir_) / name).string(), image, &error)) {
    std::cerr << "\nlintel: " << error << " (no more pictures are saved)\n";
    failed_ = true;
  }
}

bool EvalOutputs::Finish() {
  std::string error;
  if (out_.is_open() && !out_.Commit(&error)) {
    std::cerr << "lintel: " << error << "\n";
    return false;
  }
  return !failed_;
}

void EvalOutputs::Abandon() {
  if (!out_.is_open()) return;
  const std::string where = out_.Abandon();
  std::cerr << "lintel: interrupted: " << out_.path() << " left as it was; the lines so far are in "
            << where << "\n";
}

}  // namespace lintel
