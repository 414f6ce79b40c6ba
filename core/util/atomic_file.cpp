// Output files through write, fsync, rename; devices and standard output written through.
#include "core/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace lintel {
namespace fs = std::filesystem;
namespace {

std::string Errno() { return std::strerror(errno); }

// Writes all of [data, data + n) to fd; false (errno set) on error.
bool WriteAllFd(int fd, const char* data, size_t n) {
  size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd, data + done, n - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    if (w == 0) {
      errno = EIO;
      return false;
    }
    done += size_t(w);
  }
  return true;
}

void SyncDirectory(const std::string& file) {
  const fs::path p(file);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

}  // namespace

std::optional<OutputTarget> ResolveOutputTarget(const std::string& path, std::string* error) {
  if (path == "-") return OutputTarget{OutputTarget::Kind::kStdout, path};
  std::string p = path;
  for (int hops = 0;; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) return OutputTarget{OutputTarget::Kind::kReplace, p};  // new file
      *error = path + ": " + Errno();
      return std::nullopt;
    }
    if (S_ISLNK(st.st_mode)) {
      // Follow the link ourselves: the file it names is replaced, the link stays a link.
      if (hops > 32) {
        *error = path + ": too many levels of symbolic links";
        return std::nullopt;
      }
      std::error_code ec;
      const fs::path to = fs::read_symlink(p, ec);
      if (ec) {
        *error = path + ": " + ec.message();
        return std::nullopt;
      }
      p = to.is_absolute() ? to.string() : (fs::path(p).parent_path() / to).string();
      continue;
    }
    if (S_ISREG(st.st_mode)) return OutputTarget{OutputTarget::Kind::kReplace, p};
    if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode))
      return OutputTarget{OutputTarget::Kind::kThrough, p};
    *error =
        path +
        (S_ISDIR(st.st_mode) ? ": is a directory" : ": is not a regular file, device or FIFO") +
        "; nothing written";
    return std::nullopt;
  }
}

bool CanWriteOutput(const std::string& path, std::string* error) {
  const auto target = ResolveOutputTarget(path, error);
  if (!target) return false;
  if (target->kind != OutputTarget::Kind::kReplace) return true;
  const fs::path file(target->path);
  const std::string dir = file.has_parent_path() ? file.parent_path().string() : ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    *error = path + ": the folder " + dir + " does not exist";
    return false;
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    *error = path + ": cannot write in " + dir + ": " + Errno();
    return false;
  }
  return true;
}

bool WriteFileAtomically(const std::string& path, std::string_view contents, std::string* error) {
  std::string e;
  const auto target = ResolveOutputTarget(path, &e);
  if (!target) {
    if (error) *error = e;
    return false;
  }
  if (target->kind != OutputTarget::Kind::kReplace) {
    OutputFile out;
    if (!out.Open(path, error)) return false;
    out.Write(contents);
    return out.Commit(error);
  }
  const fs::path file(target->path);
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  // Built with append: GCC 12 warns falsely (-Wrestrict) on "." + std::string temporaries.
  std::string name(".");
  name.append(file.filename().string()).append(".tmp.XXXXXX");
  std::string tmpl = (dir / name).string();
  auto fail = [&](const std::string& what) {
    const std::string why = Errno();
    if (error) *error = path + ": " + what + ": " + why;
    return false;
  };
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) return fail("cannot create a temporary file beside it");
  auto fail_fd = [&](const std::string& what) {
    const int saved = errno;
    ::close(fd);
    ::unlink(tmpl.c_str());
    errno = saved;
    return fail(what);
  };
  if (!WriteAllFd(fd, contents.data(), contents.size())) return fail_fd("write failed");
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) return fail_fd("fsync failed");
  if (::close(fd) != 0) {
    const int saved = errno;
    ::unlink(tmpl.c_str());
    errno = saved;
    return fail("close failed");
  }
  if (::rename(tmpl.c_str(), target->path.c_str()) != 0) {
    const int saved = errno;
    ::unlink(tmpl.c_str());
    errno = saved;
    return fail("rename failed");
  }
  SyncDirectory(target->path);
  return true;
}

OutputFile::~OutputFile() { Close(); }

bool OutputFile::Open(const std::string& path, std::string* error) {
  Close();
  path_ = path;
  error_.clear();
  buffer_.clear();
  const auto target = ResolveOutputTarget(path, error);
  if (!target) return false;
  kind_ = target->kind;
  target_ = target->path;
  if (kind_ == OutputTarget::Kind::kStdout) {
    writing_ = "standard output";
    fd_ = ::dup(STDOUT_FILENO);
  } else if (kind_ == OutputTarget::Kind::kThrough) {
    writing_ = path;
    fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
  } else {
    // A name of its own, created exclusively (O_EXCL): two runs on one --out never share a
    // file, and a link planted at a guessable name is never followed.
    std::string tmpl = target_ + ".XXXXXX.partial";
    fd_ = ::mkostemps(tmpl.data(), int(std::strlen(".partial")), O_CLOEXEC);
    writing_ = fd_ >= 0 ? tmpl : target_ + ".partial";
    if (fd_ >= 0 && ::fchmod(fd_, 0644) != 0) {
      ::close(fd_);
      ::unlink(tmpl.c_str());
      fd_ = -1;
    }
  }
  if (fd_ < 0) {
    *error = writing_ + ": cannot open for writing: " + Errno();
    return false;
  }
  return true;
}

bool OutputFile::WriteOut(const char* data, size_t n) {
  if (!error_.empty() || fd_ < 0) return false;
  if (!WriteAllFd(fd_, data, n)) {
    error_ = writing_ + ": write failed: " + Errno();
    return false;
  }
  return true;
}

void OutputFile::Write(std::string_view bytes) {
  if (!error_.empty() || fd_ < 0) return;
  buffer_.append(bytes);
  if (buffer_.size() >= (64u << 10)) Flush();
}

bool OutputFile::Flush() {
  if (buffer_.empty()) return ok();
  const bool written = WriteOut(buffer_.data(), buffer_.size());
  buffer_.clear();
  return written;
}

void OutputFile::Close() {
  if (fd_ >= 0) {
    Flush();
    ::close(fd_);
  }
  fd_ = -1;
}

bool OutputFile::Commit(std::string* error) {
  if (fd_ < 0) {
    if (error) *error = path_ + ": not open";
    return false;
  }
  Flush();
  // A device or pipe has nothing to make durable; a file is fsynced before it replaces the old.
  if (ok() && kind_ == OutputTarget::Kind::kReplace && ::fsync(fd_) != 0)
    error_ = writing_ + ": fsync failed: " + Errno();
  if (::close(fd_) != 0 && ok()) error_ = writing_ + ": close failed: " + Errno();
  fd_ = -1;
  if (!ok()) {
    if (error) {
      *error = error_;
      if (kind_ == OutputTarget::Kind::kReplace) *error += " (" + path_ + " left as it was)";
    }
    return false;
  }
  if (kind_ != OutputTarget::Kind::kReplace) return true;
  if (::rename(writing_.c_str(), target_.c_str()) != 0) {
    if (error) *error = path_ + ": cannot rename " + writing_ + " into place: " + Errno();
    return false;
  }
  SyncDirectory(target_);
  return true;
}

std::string OutputFile::Abandon() {
  Close();
  return writing_;
}

}  // namespace lintel
