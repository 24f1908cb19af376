find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Unit tests of core/, one file per file tested.
file(GLOB NEFBM_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
add_executable(nefbm_core_tests ${NEFBM_CORE_TESTS})
target_include_directories(nefbm_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nefbm_core_tests PRIVATE nefbm_core GTest::gtest_main)
target_compile_definitions(nefbm_core_tests PRIVATE NEFBM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(nefbm_core_tests DISCOVERY_TIMEOUT 60)

# pipeline/ and the CLI driven as a user would: the real binary, real catalog.
file(GLOB NEFBM_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*_test.cpp)
add_executable(nefbm_cli_tests ${NEFBM_CLI_TESTS})
target_include_directories(nefbm_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nefbm_cli_tests PRIVATE nefbm_pipeline GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(nefbm_cli_tests PRIVATE
  NEFBM_BIN="$<TARGET_FILE:nefbm>" NEFBM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(nefbm_cli_tests nefbm)
gtest_discover_tests(nefbm_cli_tests DISCOVERY_TIMEOUT 60)

# Benchmarks: built with the suite, run by hand (tests/bench/README.md); not
# in the sanitizer builds (NEFBM_SANITIZE), which only run the tests.
if(NOT NEFBM_SANITIZE)
  add_executable(nefbm_model_bench bench/model_bench.cpp)
  target_link_libraries(nefbm_model_bench PRIVATE nefbm_core benchmark::benchmark)
  add_executable(nefbm_table_bench bench/table_bench.cpp)
  target_link_libraries(nefbm_table_bench PRIVATE nefbm_core benchmark::benchmark)
  add_executable(nefbm_render_bench bench/render_bench.cpp)
  target_link_libraries(nefbm_render_bench PRIVATE nefbm_core benchmark::benchmark)
  target_compile_definitions(nefbm_render_bench PRIVATE NEFBM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(nefbm_sampler_bench bench/sampler_bench.cpp)
  target_link_libraries(nefbm_sampler_bench PRIVATE nefbm_pipeline)
endif()

# `nefbm submit` against a real one-node Slurm the script brings up and stops
# (tests/slurm/slurm_test.sh); skipped (77) where the machine cannot run one.
# Not in the sanitizer builds: it tests the cluster path, once is enough.
if(NOT NEFBM_SANITIZE)
  add_test(NAME Slurm.SubmitMergeRequeue
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh $<TARGET_FILE:nefbm> ${PROJECT_SOURCE_DIR})
  set_tests_properties(Slurm.SubmitMergeRequeue PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()

# `cmake --install` into a temporary prefix, the quickstart run from there
# outside the source tree, and the Debian package CPack builds
# (tests/install/install_test.sh). Not in the sanitizer builds: it tests what
# is shipped, once is enough.
if(NOT NEFBM_SANITIZE)
  add_test(NAME Install.QuickstartFromAPrefixAndTheDebianPackage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(Install.QuickstartFromAPrefixAndTheDebianPackage PROPERTIES TIMEOUT 600)
endif()
