# SPDX-License-Identifier: GPL-3.0-or-later
include(GoogleTest)

# Core: one *_test.cpp per core header, all linked into one GoogleTest binary against ResetLab::core.
file(GLOB RESETLAB_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp)
add_executable(core_tests ${RESETLAB_CORE_TESTS})
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
target_link_libraries(core_tests PRIVATE ResetLab::core GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
  resetlab_warnings)
# The export tests compile the exported C with the system C compiler (the project's C language).
target_compile_definitions(core_tests PRIVATE
  RESETLAB_C_COMPILER="${CMAKE_C_COMPILER}"
  RESETLAB_EXPORT_DRIVER="${CMAKE_CURRENT_SOURCE_DIR}/core/export_driver.c"
  RESETLAB_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RESETLAB_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources"
  RESETLAB_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples"
  RESETLAB_SANITIZED_BUILD=$<BOOL:${RESETLAB_SANITIZE}>)
# GoogleTest, Eigen and nlohmann-json parsed once for the 40-odd test files (with clang: see
# core/CMakeLists.txt for GCC 12).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_precompile_headers(core_tests PRIVATE <gtest/gtest.h> <Eigen/Dense> <nlohmann/json.hpp>)
endif()
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

if(RESETLAB_BUILD_UI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()

add_subdirectory(cli)

if(TARGET resetlab_python)
  add_subdirectory(python)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/CMakeLists.txt)
  add_subdirectory(e2e)
endif()
