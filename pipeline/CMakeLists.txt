# Orchestration over core/: the catalog, job specs, planner, flow graph and
# reports (pipeline/reports/), and the CLI (pipeline/cli/). Every .cpp here
# and under reports/ belongs to the library; the CLI is its own target.
file(GLOB NEFBM_PIPELINE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/reports/*.cpp)
# The build's identity (build_identity.h), generated at every build from the
# sources themselves, so that an edit without a reconfigure still changes it.
set(NEFBM_BUILD_IDENTITY_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_identity.cpp)
add_custom_target(nefbm_build_identity
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${NEFBM_BUILD_IDENTITY_CPP}
          -DVERSION=${PROJECT_VERSION}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DSANITIZE=${NEFBM_SANITIZE}" -P ${PROJECT_SOURCE_DIR}/cmake/build_identity.cmake
  BYPRODUCTS ${NEFBM_BUILD_IDENTITY_CPP}
  COMMENT "Build identity"
  VERBATIM)
add_library(nefbm_pipeline STATIC ${NEFBM_PIPELINE_SOURCES} ${NEFBM_BUILD_IDENTITY_CPP})
add_dependencies(nefbm_pipeline nefbm_build_identity)
target_include_directories(nefbm_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nefbm_pipeline PUBLIC nefbm_core PRIVATE nlohmann_json::nlohmann_json)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)  # labels and heat maps (reports/)
target_link_libraries(nefbm_pipeline PRIVATE PkgConfig::CAIRO)
# Ceres Solver: the least squares of `nefbm fit`, included by reference_fit.cpp only.
find_package(Ceres REQUIRED)
target_link_libraries(nefbm_pipeline PRIVATE Ceres::ceres)
# The installed catalog relative to the installed binary (../share/nefbm/configs/materials
# under the default layout), so that it holds whatever prefix the files are installed under.
file(RELATIVE_PATH NEFBM_INSTALLED_CATALOG ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${NEFBM_DATA_DIR}/configs/materials)
target_compile_definitions(nefbm_pipeline PRIVATE NEFBM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           NEFBM_INSTALLED_CATALOG="${NEFBM_INSTALLED_CATALOG}")

add_subdirectory(cli)
