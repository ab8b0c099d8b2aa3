#pragma once
// An output folder written completely or not at all: its files go to a new folder beside it,
// under a name no other file has, which replaces the output folder in one step on commit().
// A failure, an exception or an interruption (pending_outputs.hpp) removes the staging folder and
// leaves what was at the output path as it was.

#include <stdio.h>  // renameat2 (glibc >= 2.28)
#include <sys/stat.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <system_error>

#include <agrimot/core/error.hpp>

#include "output_file.hpp"
#include "pending_outputs.hpp"

namespace agrimot_tools {

/// A staging folder for `out` (see the file comment). Not copyable: it owns the folder.
class StagingFolder {
 public:
  /// What commit() may do to a folder already at the output path.
  enum class Existing {
    replace,  ///< swap it out and remove it
    refuse,   ///< fail: the output path must be free
  };

  /// Creates the staging folder beside `out`. Throws agrimot::Error naming `out` when it cannot.
  explicit StagingFolder(std::filesystem::path out) : out_(std::move(out)) {
    auto& pending = PendingOutputs::instance();
    const auto lock = pending.hold();
    for (int attempt = 0; path_.empty(); ++attempt) {
      const std::filesystem::path name = detail::temporary_name(out_);
      if (::mkdir(name.c_str(), 0777) == 0) {
        path_ = name;
        pending.add(name);
      } else if (errno != EEXIST || attempt == 100) {
        throw detail::system_error(out_.string(), "cannot create a folder beside it", errno);
      }
    }
  }

  ~StagingFolder() {
    if (!path_.empty()) PendingOutputs::instance().discard(path_);
  }
  StagingFolder(const StagingFolder&) = delete;
  StagingFolder& operator=(const StagingFolder&) = delete;

  /// The staging folder: write the output's files here.
  const std::filesystem::path& path() const noexcept { return path_; }

  /// `message` with the staging folder's path replaced by the output path: what a user should
  /// read in an error about a file inside it.
  std::string as_output(std::string message) const {
    const std::string staged = path_.string();
    for (auto at = message.find(staged); !staged.empty() && at != std::string::npos;
         at = message.find(staged, at)) {
      message.replace(at, staged.size(), out_.string());
      at += out_.string().size();
    }
    return message;
  }

  /// Puts the staging folder at the output path, in one rename: where a folder is there already
  /// (and `existing` allows), the two are exchanged and the old one is then removed. Throws
  /// agrimot::Error naming the output path when that fails; it then keeps what it held.
  void commit(Existing existing) {
    auto& pending = PendingOutputs::instance();
    const auto lock = pending.hold();
    const int how = existing == Existing::replace && std::filesystem::exists(out_)
                        ? RENAME_EXCHANGE
                        : RENAME_NOREPLACE;
    if (::renameat2(AT_FDCWD, path_.c_str(), AT_FDCWD, out_.c_str(), how) == 0) {
      // After an exchange the old folder is at the staging path, and is removed with it.
      pending.discard(path_);
      path_.clear();
      return;
    }
    if (errno != EINVAL && errno != ENOSYS) {
      throw detail::system_error(out_.string(), "cannot put the results in place", errno);
    }
    commit_in_two_renames(how == RENAME_EXCHANGE);
  }

 private:
  /// For a file system that cannot exchange or refuse in one rename: the old folder is moved
  /// aside first (and back if the second rename fails).
  void commit_in_two_renames(bool replace) {
    auto& pending = PendingOutputs::instance();
    const std::filesystem::path aside = detail::temporary_name(out_);
    if (replace) {
      if (std::rename(out_.c_str(), aside.c_str()) != 0) {
        throw detail::system_error(out_.string(), "cannot move the old results aside", errno);
      }
      pending.add(aside);
    } else if (std::filesystem::exists(out_)) {
      throw agrimot::Error(out_.string() + ": already exists");
    }
    if (std::rename(path_.c_str(), out_.c_str()) != 0) {
      const int error = errno;
      if (replace && std::rename(aside.c_str(), out_.c_str()) == 0) pending.drop(aside);
      throw detail::system_error(out_.string(), "cannot put the results in place", error);
    }
    pending.drop(path_);
    path_.clear();
    if (replace) pending.discard(aside);
  }

  std::filesystem::path out_;
  std::filesystem::path path_;
};

}  // namespace agrimot_tools
