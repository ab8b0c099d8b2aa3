// The fuzzing executable: libFuzzer's entry points, running the target named by --target=<name>
// (libFuzzer leaves flags that start with "--" to the program). One executable for every target
// compiles the readers' headers once instead of once per target.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "targets.hpp"

namespace {

struct Named {
  const char* name;
  agrimot::fuzz::Target run;
};

constexpr Named kTargets[] = {
    {"mot_txt", agrimot::fuzz::mot_txt},
    {"detection_frame", agrimot::fuzz::detection_frame},
    {"sequence_json", agrimot::fuzz::sequence_json},
    {"image_detections", agrimot::fuzz::image_detections},
    {"ground_truth_json", agrimot::fuzz::ground_truth_json},
    {"pcd", agrimot::fuzz::pcd},
    {"l515_intrinsics", agrimot::fuzz::l515_intrinsics},
    {"abb_robtarget", agrimot::fuzz::abb_robtarget},
    {"abb_pose_log", agrimot::fuzz::abb_pose_log},
    {"ply", agrimot::fuzz::ply},
};

agrimot::fuzz::Target selected = nullptr;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  constexpr const char* flag = "--target=";
  for (int i = 1; i < *argc; ++i) {
    const char* arg = (*argv)[i];
    if (std::strncmp(arg, flag, std::strlen(flag)) != 0) continue;
    for (const Named& t : kTargets) {
      if (std::strcmp(arg + std::strlen(flag), t.name) == 0) selected = t.run;
    }
  }
  if (selected == nullptr) {
    std::fprintf(stderr, "agrimot_fuzz: name a target with --target=<name>, one of:");
    for (const Named& t : kTargets) std::fprintf(stderr, " %s", t.name);
    std::fprintf(stderr, "\n");
    std::exit(2);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  selected(data, size);
  return 0;
}
