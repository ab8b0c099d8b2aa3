#pragma once
/// \file
/// The experiment over many plants, run in parallel: each plant is independent, so the results
/// are those of one thread, in plant order, whatever the number of threads.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <memory>
#include <system_error>
#include <thread>
#include <vector>

#include "agrimot/dataset/sequence_source.hpp"
#include "experiment_config.hpp"
#include "plant_run.hpp"

namespace agrimot {

/// Makes the source of plant `index` (called on the worker thread that runs it).
using SourceFactory = std::function<std::unique_ptr<SequenceSource>(std::size_t index)>;

/// Called after each frame with the plant, its frames done and its frame count; it is called from
/// the worker threads, so it must be safe to call concurrently.
using PlantProgress = std::function<void(std::size_t plant, std::size_t done, std::size_t total)>;

/// run_plant for plants 0 ... plants - 1 on up to `threads` threads (0: one per hardware
/// thread). Results are in plant order. Once a plant fails no further plant is started, and the
/// exception of the first failed plant (in plant order) is rethrown when every thread is done.
inline std::vector<PlantResult> run_plants(std::size_t plants, const SourceFactory& make_source,
                                           const ExperimentConfig& config, std::size_t threads = 0,
                                           const PlantProgress& progress = {}) {
  config.check();
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  threads = std::min(threads, std::max<std::size_t>(plants, 1));
  std::vector<PlantResult> results(plants);
  std::vector<std::exception_ptr> errors(plants);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  const auto work = [&] {
    for (std::size_t i = next++; i < plants && !failed; i = next++) {
      try {
        const std::unique_ptr<SequenceSource> source = make_source(i);
        FrameProgress on_frame;
        if (progress) {
          on_frame = [&, i](std::size_t done, std::size_t total) { progress(i, done, total); };
        }
        results[i] = run_plant(*source, config, on_frame);
      } catch (...) {
        errors[i] = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads to be had (a process limit): the ones started do the work
    }
  }
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  return results;
}

}  // namespace agrimot
