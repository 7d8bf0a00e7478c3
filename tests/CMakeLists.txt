# GoogleTest suite; one file per core area, plus the CLI. Labels: "unit" (fast, always) and "cli".
include(GoogleTest)

add_executable(gerotor_tests
  test_validation.cpp
  test_profile.cpp
  test_chambers.cpp
  test_analysis.cpp
  test_design_io.cpp
  test_cli.cpp
)
target_link_libraries(gerotor_tests PRIVATE gerotor_core gerotor_cli_lib GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_options(gerotor_tests PRIVATE ${GEROTOR_WARNINGS})
target_compile_definitions(gerotor_tests PRIVATE
  GEROTOR_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  GEROTOR_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
gtest_discover_tests(gerotor_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The CLI binary itself, as a user runs it: exit codes and outputs.
add_test(NAME cli_analyze_default COMMAND gerotor analyze)
add_test(NAME cli_check_examples COMMAND gerotor check ${PROJECT_SOURCE_DIR}/examples/automotive-lube-pump.json)
add_test(NAME cli_invalid_design_exit_2 COMMAND gerotor check ${CMAKE_CURRENT_SOURCE_DIR}/data/invalid-overlapping-arcs.json)
set_tests_properties(cli_invalid_design_exit_2 PROPERTIES WILL_FAIL TRUE)
set_tests_properties(cli_analyze_default cli_check_examples cli_invalid_design_exit_2 PROPERTIES LABELS cli)
