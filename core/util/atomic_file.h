// Output files that never destroy: a reader sees the old file or the complete new one, never
// a torn one; a device, FIFO or "-" (standard output) is written straight through instead of
// being replaced; a symlink keeps pointing where it did; every write and close is checked.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace lintel {

// What an output path names.
struct OutputTarget {
  enum class Kind {
    kReplace,  // a regular file (or none yet): written beside it and renamed over it
    kThrough,  // a character device or FIFO (or a link to one): written as it is
    kStdout,   // "-"
  } kind = Kind::kReplace;
  std::string path;  // for kReplace, the file itself (symlinks followed)
};

// nullopt with *error for a directory, block device, socket or a link loop.
std::optional<OutputTarget> ResolveOutputTarget(const std::string& path, std::string* error);

// Whether `path` can be written as an output later (its folder exists and takes a new file; a
// device or "-" is fine): for outputs written only at the end of a long run, checked first so
// that the run is not wasted. False with *error naming the path and why.
bool CanWriteOutput(const std::string& path, std::string* error);

// Writes `contents` to a temporary file beside `path`, fsyncs it, renames it over `path` and
// fsyncs the directory (a device or "-" is written through). Returns false with *error set
// (and `path` untouched) on failure.
bool WriteFileAtomically(const std::string& path, std::string_view contents, std::string* error);

// A file written as a stream (JSON lines, recordings): to PATH.XXXXXX.partial (a unique name,
// created exclusively beside PATH), renamed over PATH only by Commit(). An interrupted or
// failed run keeps its lines in that file (writing_path()) and PATH as it was.
class OutputFile {
 public:
  OutputFile() = default;
  ~OutputFile();  // not committed: closed, .partial kept
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  bool Open(const std::string& path, std::string* error);
  bool is_open() const { return fd_ >= 0; }
  // Buffered; the first failure is kept (ok() turns false) and later writes do nothing.
  void Write(std::string_view bytes);
  bool Flush();
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }  // "PATH.partial: write failed: ..."
  // Flushes, fsyncs, closes and renames into place; false with *error, target untouched.
  bool Commit(std::string* error);
  // Closes without renaming: the target stays as it was. Returns where the lines are.
  std::string Abandon();
  const std::string& path() const { return path_; }
  // Where the lines are written: PATH.XXXXXX.partial for a file, else the path itself.
  const std::string& writing_path() const { return writing_; }

 private:
  bool WriteOut(const char* data, size_t n);
  void Close();
  OutputTarget::Kind kind_ = OutputTarget::Kind::kReplace;
  std::string path_, target_, writing_, buffer_, error_;
  int fd_ = -1;
};

}  // namespace lintel
