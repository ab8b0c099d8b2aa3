#pragma once
// One output of a tool, written completely or not at all (docs/robustness.md, "The tools'
// contract").
//
// What the path names decides how it is written:
// - "-" is standard output, and an existing FIFO, character or block device or socket is a
//   stream: opened and written to on commit(), never replaced;
// - anything else (a new name, a regular file, or a symbolic link to either, which stays a link)
//   is written by stage() to a new temporary file beside it, flushed to the disk, and renamed over
//   it by commit(). Until then an existing file keeps its whole old content; a failure, an
//   exception or an interruption (pending_outputs.hpp) removes the temporary file.
// The temporary file is created with O_EXCL under a name no other file has, so nothing that was
// there before is ever removed, and it gets the replaced file's permissions (else 0666 less the
// umask, as any new file).

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>

#include <agrimot/core/error.hpp>

#include "pending_outputs.hpp"

namespace agrimot_tools {

namespace detail {

/// "<path>: <what>: <the system's reason>".
inline agrimot::Error system_error(const std::string& path, const std::string& what, int error) {
  return agrimot::Error(path + ": " + what + ": " + std::strerror(error));
}

/// Writes all of `text` to `fd`, resuming after interrupted and short writes.
inline void write_all(int fd, const std::string& text, const std::string& path) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw system_error(path, "cannot write", errno);
    data += n;
    left -= static_cast<std::size_t>(n);
  }
}

/// A name for a temporary file beside `target` that no call in any process has used yet.
inline std::filesystem::path temporary_name(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
  return target.parent_path() /
         ("." + target.filename().string() + "." + std::to_string(::getpid()) + "." +
          std::to_string(counter++) + "." + std::to_string(ticks % 1000000007) + ".tmp");
}

/// What `path` names once symbolic links are followed, whether or not that exists: the file
/// to write, so that a link stays a link.
inline std::filesystem::path link_target(const std::string& path) {
  namespace fs = std::filesystem;
  fs::path target(path);
  std::error_code ec;
  for (int depth = 0; fs::is_symlink(fs::symlink_status(target, ec)); ++depth) {
    if (depth == 40) throw agrimot::Error(path + ": too many levels of symbolic links");
    const fs::path next = fs::read_symlink(target, ec);
    if (ec) throw system_error(path, "cannot read the link", ec.value());
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  return target;
}

}  // namespace detail

/// An output file or stream (see the file comment). Not copyable: it owns its temporary file.
class OutputFile {
 public:
  /// Decides how `path` is written. Throws agrimot::Error naming it when it is a folder or empty.
  explicit OutputFile(std::string path) : path_(std::move(path)) {
    namespace fs = std::filesystem;
    if (path_.empty()) throw agrimot::Error("an output path is empty");
    if (path_ == "-") {
      stream_ = true;
      return;
    }
    target_ = detail::link_target(path_);
    std::error_code ec;
    const fs::file_status status = fs::status(target_, ec);
    if (fs::is_directory(status)) throw agrimot::Error(path_ + ": is a folder, not a file");
    stream_ = fs::exists(status) && !fs::is_regular_file(status);
  }

  ~OutputFile() {
    if (!temporary_.empty()) PendingOutputs::instance().discard(temporary_);
  }
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// The path as given.
  const std::string& path() const noexcept { return path_; }

  /// Writes `text` to the temporary file (a stream keeps it for commit()). Throws agrimot::Error
  /// naming the path when the file cannot be created, written or flushed to the disk (a full
  /// disk, the file-size limit, ...); nothing is left behind then.
  void stage(const std::string& text) {
    if (stream_) {
      text_ = text;
      return;
    }
    auto& pending = PendingOutputs::instance();
    int fd = -1;
    {
      const auto lock = pending.hold();
      for (int attempt = 0; fd < 0; ++attempt) {
        const std::filesystem::path name = detail::temporary_name(target_);
        fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
          temporary_ = name;
          pending.add(name);
        } else if (errno != EEXIST || attempt == 100) {
          throw detail::system_error(path_, "cannot create a file beside it", errno);
        }
      }
    }
    try {
      struct stat old {};
      if (::stat(target_.c_str(), &old) == 0 && ::fchmod(fd, old.st_mode & 07777) != 0) {
        throw detail::system_error(path_, "cannot give the new file the old one's permissions",
                                   errno);
      }
      detail::write_all(fd, text, path_);
      if (::fsync(fd) != 0) throw detail::system_error(path_, "cannot write", errno);
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::close(fd) != 0) throw detail::system_error(path_, "cannot write", errno);
  }

  /// Moves the staged file into place (or writes the stream). Throws agrimot::Error naming the
  /// path when that fails; a file then keeps its old content.
  void commit() {
    if (stream_) {
      write_stream();
      return;
    }
    auto& pending = PendingOutputs::instance();
    const auto lock = pending.hold();
    if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
      throw detail::system_error(path_, "cannot replace", errno);
    }
    pending.drop(temporary_);
    temporary_.clear();
    sync_folder();
  }

 private:
  void write_stream() const {
    if (path_ == "-") {
      std::fflush(stdout);
      detail::write_all(STDOUT_FILENO, text_, "<stdout>");
      return;
    }
    const int fd = ::open(target_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) throw detail::system_error(path_, "cannot open", errno);
    try {
      detail::write_all(fd, text_, path_);
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::close(fd) != 0) throw detail::system_error(path_, "cannot write", errno);
  }

  /// Makes the rename itself durable (best effort: not every file system can sync a folder).
  void sync_folder() const {
    const std::filesystem::path folder =
        target_.has_parent_path() ? target_.parent_path() : std::filesystem::path(".");
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
  }

  std::string path_;
  std::filesystem::path target_;
  bool stream_ = false;
  std::filesystem::path temporary_;
  std::string text_;
};

/// Stages and commits one output.
inline void write_output(const std::string& path, const std::string& text) {
  OutputFile out(path);
  out.stage(text);
  out.commit();
}

}  // namespace agrimot_tools
