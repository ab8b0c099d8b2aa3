#pragma once
/// \file
/// Library version. The CMake project reads its version from these macros.

#define AGRIMOT_VERSION_MAJOR 0
#define AGRIMOT_VERSION_MINOR 1
#define AGRIMOT_VERSION_PATCH 0

/// Single integer for preprocessor comparisons: major * 10000 + minor * 100 + patch.
#define AGRIMOT_VERSION \
  (AGRIMOT_VERSION_MAJOR * 10000 + AGRIMOT_VERSION_MINOR * 100 + AGRIMOT_VERSION_PATCH)

#define AGRIMOT_DETAIL_STR2(x) #x
#define AGRIMOT_DETAIL_STR(x) AGRIMOT_DETAIL_STR2(x)
/// "major.minor.patch"
#define AGRIMOT_VERSION_STRING              \
  AGRIMOT_DETAIL_STR(AGRIMOT_VERSION_MAJOR) \
  "." AGRIMOT_DETAIL_STR(AGRIMOT_VERSION_MINOR) "." AGRIMOT_DETAIL_STR(AGRIMOT_VERSION_PATCH)

namespace agrimot {

/// The version of the headers in use, as "major.minor.patch".
constexpr const char* version() noexcept { return AGRIMOT_VERSION_STRING; }

}  // namespace agrimot
