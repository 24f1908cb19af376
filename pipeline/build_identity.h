#pragma once
// The identity of the build this binary came from: 16 hex digits of a hash
// over the sources of core/ and pipeline/, the compiler, the build type and
// the sanitizer flags (cmake/build_identity.cmake, run at every build). Two
// binaries with one identity compute the same bits from the same inputs, so
// it is part of the key of every artifact whose bytes the code decides
// (tiles, tables, alias maps), and `nefbm --version` and each run's manifest
// say it.

#include <string_view>

namespace nefbm {

std::string_view build_identity();
// The project's version (CMakeLists.txt), e.g. "0.1.0".
std::string_view build_version();

}  // namespace nefbm
