# One file a subcommand (cmd_*.cpp), registered in main.cpp.
file(GLOB NEFBM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(nefbm ${NEFBM_CLI_SOURCES})
target_include_directories(nefbm PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(nefbm PRIVATE nefbm_pipeline CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(nefbm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS nefbm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
