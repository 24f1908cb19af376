cmake_minimum_required(VERSION 3.25)
project(nefbm LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE ccache)
if(CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE})
endif()

# -Wno-restrict: GCC 12 warns falsely on std::string concatenation (GCC bug 105329).
# -fno-math-errno: nothing reads errno after a math function, and without it
# every std::sqrt carries a branch to the library for the errno of a negative
# argument. Results are the same IEEE values either way.
add_compile_options(-Wall -Wextra -Wpedantic -Wno-restrict -fno-math-errno)

# -DNEFBM_SANITIZE=address,undefined or =thread: tests/run's sanitizer builds
# (build/asan, build/tsan). -O1 -g keeps stacks readable and the suite quick.
# -fno-sanitize=vptr: oneTBB's flow-graph headers trip UBSan's vptr check
# falsely. The benchmarks are left out (tests/CMakeLists.txt).
set(NEFBM_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined or thread (empty: none)")
if(NEFBM_SANITIZE)
  add_compile_options(-fsanitize=${NEFBM_SANITIZE} -O1 -g -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${NEFBM_SANITIZE})
  if(NEFBM_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize=vptr -fno-sanitize-recover=undefined)
    add_link_options(-fno-sanitize=vptr)
  endif()
endif()

find_package(TBB REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(embree 3 REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
find_package(tinyobjloader REQUIRED)

add_subdirectory(core)
add_subdirectory(pipeline)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
