# libFuzzer harnesses for nefbm's input readers: a standalone project, built
# apart from the main (GCC) build because libFuzzer and the sanitizers need
# clang and every line of the code under test instrumented:
#
#   cmake -S tests/fuzz -B build/fuzz -DCMAKE_CXX_COMPILER=clang++
#   cmake --build build/fuzz -j2
#
# (tests/fuzz/run.sh does both, then fuzzes; tests/fuzz/README.md explains.)
# core/ and the few pipeline/ files the harnesses need are compiled here again
# with the sanitizer flags; the GCC-built libraries of build/release are not used.
cmake_minimum_required(VERSION 3.25)
project(nefbm_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz build needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

get_filename_component(NEFBM_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_program(CCACHE ccache)
if(CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE})
endif()

# The same for the code under test and the harnesses: -fsanitize=fuzzer at
# compile time is libFuzzer's coverage instrumentation (fuzzer-no-link for the
# library, so only the harnesses link libFuzzer's main).
set(NEFBM_SANITIZERS address,undefined)
add_compile_options(-g -O1 -fno-omit-frame-pointer -fno-sanitize-recover=undefined -Wall -Wextra)
add_link_options(-fsanitize=fuzzer,${NEFBM_SANITIZERS})

# As the top-level CMakeLists.txt finds them.
find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(embree 3 REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
find_package(tinyobjloader REQUIRED)

file(GLOB_RECURSE NEFBM_CORE_SOURCES CONFIGURE_DEPENDS ${NEFBM_ROOT}/core/*.cpp)
add_library(nefbm_fuzz_code STATIC ${NEFBM_CORE_SOURCES}
  ${NEFBM_ROOT}/pipeline/catalog.cpp ${NEFBM_ROOT}/pipeline/job_spec.cpp ${NEFBM_ROOT}/pipeline/tile_store.cpp
  ${NEFBM_ROOT}/pipeline/measurement_file.cpp)
target_compile_options(nefbm_fuzz_code PRIVATE -fsanitize=fuzzer-no-link,${NEFBM_SANITIZERS})
# core/io/yaml_field.h includes only <yaml-cpp/node/node.h>, which declares
# YAML::Node's copy constructor but leaves its inline definition to
# <yaml-cpp/node/impl.h>; GCC happens to emit it out of line in yaml_field.cpp,
# clang at -O1 does not, and the link fails. Until the header includes impl.h,
# every TU here gets it.
target_compile_options(nefbm_fuzz_code PRIVATE -include yaml-cpp/yaml.h)
target_include_directories(nefbm_fuzz_code PUBLIC ${NEFBM_ROOT}/core ${NEFBM_ROOT}/pipeline)
# The harnesses are never installed: the catalog beside an installed binary
# (pipeline/catalog.cpp) is not there, and the source tree's is read.
target_compile_definitions(nefbm_fuzz_code PRIVATE NEFBM_SOURCE_DIR="${NEFBM_ROOT}"
                           NEFBM_INSTALLED_CATALOG="../share/nefbm/configs/materials")
target_link_libraries(nefbm_fuzz_code PUBLIC yaml-cpp TBB::tbb embree OpenEXR::OpenEXR PNG::PNG
                      PRIVATE xxhash tinyobjloader::tinyobjloader nlohmann_json::nlohmann_json)

# One harness a target: <name>_fuzz.cpp -> build/fuzz/<name>_fuzz.
set(NEFBM_FUZZ_HARNESSES material scene job table alias checked_file tiles measurements)
foreach(h IN LISTS NEFBM_FUZZ_HARNESSES)
  add_executable(${h}_fuzz ${h}_fuzz.cpp)
  target_compile_options(${h}_fuzz PRIVATE -fsanitize=fuzzer,${NEFBM_SANITIZERS})
  target_compile_definitions(${h}_fuzz PRIVATE NEFBM_SOURCE_DIR="${NEFBM_ROOT}")
  target_link_libraries(${h}_fuzz PRIVATE nefbm_fuzz_code)
endforeach()
