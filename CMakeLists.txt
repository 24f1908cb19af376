cmake_minimum_required(VERSION 3.25)
project(nefbm VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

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

set(NEFBM_DATA_DIR ${CMAKE_INSTALL_DATADIR}/nefbm)  # under the install prefix; see install() below
add_subdirectory(core)
add_subdirectory(pipeline)

# `cmake --install` puts what a render node needs without the source tree
# under the prefix: bin/nefbm (pipeline/cli/), and under share/nefbm/ the
# catalog, scenes and meshes (configs/) and the shipped jobs, which find each
# other there by the same relative paths as in the source tree; the docs
# under share/doc/nefbm/. An installed nefbm reads that catalog by default
# (pipeline/catalog.cpp).
install(DIRECTORY configs jobs DESTINATION ${NEFBM_DATA_DIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
if(EXISTS ${PROJECT_SOURCE_DIR}/docs)
  install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()

# `cpack -G DEB` in the build folder: a Debian package of the same files under
# /usr, its library dependencies found by dpkg-shlibdeps; the fonts the
# reports' labels are drawn in are a dependency of their own.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME nefbm)
set(CPACK_PACKAGE_CONTACT "nefbm maintainers <nefbm@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Batch renderer for measured-material catalogs (NEF Beard-Maxwell BRDF)")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS fonts-dejavu-core)
include(CPack)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
