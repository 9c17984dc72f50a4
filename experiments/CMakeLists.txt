# experiments: the `ism` command-line driver, benchmarks and experiment runners.
# Nothing here feeds back into the libraries.
add_executable(ism
  cli/main.cpp
  cli/command_info.cpp
  cli/command_param.cpp
)
target_link_libraries(ism PRIVATE ism_validation CLI11::CLI11 nlohmann_json::nlohmann_json ism_warnings)
# `B/ism` for any build folder B.
set_target_properties(ism PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
