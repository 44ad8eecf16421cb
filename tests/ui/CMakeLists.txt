# SPDX-License-Identifier: GPL-3.0-or-later
# Qt Test: one executable per *_test.cpp, run on the offscreen platform.
file(GLOB RESETLAB_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(CMAKE_AUTOMOC ON)
# The first test's precompiled header (QCustomPlot with the Qt headers it pulls in, Qt Test, Eigen)
# serves every other: they are compiled with the same flags.
set(RESETLAB_UI_TEST_PCH "")
foreach(test_source ${RESETLAB_UI_TESTS})
  get_filename_component(test_name ${test_source} NAME_WE)
  add_executable(ui_${test_name} ${test_source})
  target_link_libraries(ui_${test_name} PRIVATE ResetLab::ui Qt6::Test resetlab_warnings)
  if(RESETLAB_UI_TEST_PCH STREQUAL "")
    target_precompile_headers(ui_${test_name} PRIVATE ${PROJECT_SOURCE_DIR}/ui/figures/qcustomplot_include.hpp <QtTest>
                              <Eigen/Dense>)
    set(RESETLAB_UI_TEST_PCH ui_${test_name})
  else()
    target_precompile_headers(ui_${test_name} REUSE_FROM ${RESETLAB_UI_TEST_PCH})
  endif()
  # The end-to-end comparisons run the command line as a user does.
  target_compile_definitions(ui_${test_name} PRIVATE RESETLAB_BINARY="$<TARGET_FILE:resetlab>")
  add_dependencies(ui_${test_name} resetlab)
  add_test(NAME ui.${test_name} COMMAND ui_${test_name})
  set_tests_properties(ui.${test_name} PROPERTIES LABELS ui TIMEOUT 300
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;RESETLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
