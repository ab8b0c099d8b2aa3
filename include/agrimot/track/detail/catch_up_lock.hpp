#pragma once
/// \file
/// The lock under which the const readers of a tracker bring deferred predictions up to date.

#include <atomic>
#include <cstdint>
#include <mutex>

namespace agrimot {
namespace detail {

/// What lets readers of a tracker bring deferred predictions up to date from several threads at
/// once: the frame the whole world model was last brought up to, and a lock for doing so. A copy
/// has a lock of its own.
class CatchUpLock {
 public:
  CatchUpLock() = default;
  CatchUpLock(const CatchUpLock& other) noexcept : synced_frame_(other.synced_frame()) {}
  CatchUpLock& operator=(const CatchUpLock& other) noexcept {
    synced_frame_.store(other.synced_frame(), std::memory_order_release);
    return *this;
  }
  ~CatchUpLock() = default;

  /// The frame every track was last brought up to (0: none yet). Once it reads the current
  /// frame, every track is up to date and readers need no lock.
  std::int64_t synced_frame() const noexcept {
    return synced_frame_.load(std::memory_order_acquire);
  }
  /// Records that every track is up to date at `frame`; call with mutex() held.
  void set_synced(std::int64_t frame) noexcept {
    synced_frame_.store(frame, std::memory_order_release);
  }
  /// Held while a reader brings tracks up to date.
  std::mutex& mutex() noexcept { return mutex_; }

 private:
  std::atomic<std::int64_t> synced_frame_{0};
  std::mutex mutex_;
};

}  // namespace detail
}  // namespace agrimot
