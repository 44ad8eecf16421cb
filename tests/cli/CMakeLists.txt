# SPDX-License-Identifier: GPL-3.0-or-later
# End-to-end tests of the resetlab command line: run the built binary, check output and exit codes.
add_executable(cli_tests cli_test.cpp cli_stage_test.cpp examples_test.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json resetlab_warnings)
target_compile_definitions(cli_tests PRIVATE RESETLAB_BINARY="$<TARGET_FILE:resetlab>"
  RESETLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples"
  RESETLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RESETLAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data"
  RESETLAB_CLI_HAS_UI=$<BOOL:${RESETLAB_BUILD_UI}>)
add_dependencies(cli_tests resetlab)
target_precompile_headers(cli_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 300
  ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
