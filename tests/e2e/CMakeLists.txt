# SPDX-License-Identifier: GPL-3.0-or-later
# End-to-end tests: run the built `resetlab` binary as a user or a CI pipeline would.
# One add_test per script; each gets LABELS e2e.
find_program(RESETLAB_BASH bash REQUIRED)

if(RESETLAB_BUILD_UI)
  add_test(NAME e2e.report
           COMMAND ${RESETLAB_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/report_e2e.sh $<TARGET_FILE:resetlab>
                   ${PROJECT_SOURCE_DIR}/tests/data/golden)
  set_tests_properties(e2e.report PROPERTIES LABELS e2e TIMEOUT 300 SKIP_RETURN_CODE 77)
endif()

# The exported controller, compiled with the project's C compiler and run against `simulate`.
add_test(NAME e2e.export
         COMMAND ${RESETLAB_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/export_e2e.sh $<TARGET_FILE:resetlab> ${CMAKE_C_COMPILER})
set_tests_properties(e2e.export PROPERTIES LABELS e2e TIMEOUT 300)
