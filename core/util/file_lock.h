// An exclusive lock on a file's companion PATH.lock (flock), held for a read-modify-write of
// PATH that other processes may be doing at the same time (two captures appending to one
// samples file). The lock file stays; it holds nothing.
#pragma once

#include <string>

namespace lintel {

class FileLock {
 public:
  // Blocks until the lock is held; !held() with *error when PATH.lock cannot be opened.
  FileLock(const std::string& path, std::string* error);
  ~FileLock();
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

}  // namespace lintel
