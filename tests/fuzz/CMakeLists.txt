# libFuzzer targets for every reader, and for the PLY writer (the library reads no PLY)
# (docs/robustness.md, "Fuzzing"): one source file per target, all in one executable,
# agrimot_fuzz --target=<name>, so that the readers' headers (nlohmann-json and Eigen above all)
# are compiled once rather than once per target. Each target feeds its reader arbitrary bytes:
# the reader must return a value or throw agrimot::Error, and what it returns must keep the
# target's property (most read back equal after writing); anything else aborts, which libFuzzer
# reports with the input. Clang only, with AddressSanitizer and UndefinedBehaviorSanitizer, which
# the dev preset has anyway.
set(fuzz_targets mot_txt detection_frame sequence_json image_detections ground_truth_json pcd
                 l515_intrinsics abb_robtarget abb_pose_log ply)
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "agrimot: fuzz targets skipped: they need Clang's libFuzzer")
  return()
endif()
if(NOT (TARGET agrimot::io AND TARGET agrimot::l515 AND TARGET agrimot::abb))
  message(STATUS "agrimot: fuzz targets skipped: they need the io, l515 and abb components")
  return()
endif()
include(CheckCXXSourceCompiles)
list(JOIN fuzz_flags " " CMAKE_REQUIRED_FLAGS)
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] AGRIMOT_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
if(NOT AGRIMOT_HAVE_LIBFUZZER)
  message(STATUS "agrimot: fuzz targets skipped: ${CMAKE_CXX_COMPILER} cannot link "
                 "-fsanitize=fuzzer (Debian: apt-get install libclang-rt-14-dev)")
  return()
endif()

list(TRANSFORM fuzz_targets APPEND .cpp OUTPUT_VARIABLE fuzz_sources)
add_executable(agrimot_fuzz main.cpp ${fuzz_sources})
target_link_libraries(agrimot_fuzz PRIVATE agrimot::io agrimot::l515 agrimot::abb agrimot_warnings)
target_compile_options(agrimot_fuzz PRIVATE ${fuzz_flags})
target_link_options(agrimot_fuzz PRIVATE ${fuzz_flags})
# One unit: the headers are parsed once.
set_target_properties(agrimot_fuzz PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)

# ctest: each target for a few seconds from its seed corpus (tests/fuzz/corpus/<target>/, read
# only); what libFuzzer finds new goes to the build folder. A finding fails the test (libFuzzer
# exits non-zero and leaves the input as <build>/tests/fuzz/<target>/crash-*). Longer runs: see
# docs/robustness.md.
set(AGRIMOT_FUZZ_SECONDS 1 CACHE STRING "Seconds each fuzz target runs under ctest")
foreach(target IN LISTS fuzz_targets)
  set(work "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  add_test(NAME fuzz.${target}
    COMMAND agrimot_fuzz --target=${target} -max_total_time=${AGRIMOT_FUZZ_SECONDS}
            -timeout=10 -rss_limit_mb=2048 -create_missing_dirs=1 -print_final_stats=1
            -artifact_prefix=${work}/ ${work}/corpus "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}")
endforeach()
