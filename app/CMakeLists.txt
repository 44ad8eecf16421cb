# SPDX-License-Identifier: GPL-3.0-or-later
file(GLOB RESETLAB_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# Commands that need Qt (the report, the window benchmarks) have a stand-in in builds without it.
set(RESETLAB_APP_QT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/report_command.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench_ui.cpp)
set(RESETLAB_APP_NO_QT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/without_ui.cpp)
if(RESETLAB_BUILD_UI AND EXISTS ${PROJECT_SOURCE_DIR}/ui/window/run_gui.hpp AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/report_command.cpp)
  set(RESETLAB_APP_WITH_UI ON)
  list(REMOVE_ITEM RESETLAB_APP_SOURCES ${RESETLAB_APP_NO_QT_SOURCES})
else()
  set(RESETLAB_APP_WITH_UI OFF)
  list(REMOVE_ITEM RESETLAB_APP_SOURCES ${RESETLAB_APP_QT_SOURCES})
endif()
add_executable(resetlab ${RESETLAB_APP_SOURCES})
target_link_libraries(resetlab PRIVATE ResetLab::core CLI11::CLI11 nlohmann_json::nlohmann_json resetlab_warnings)
# CLI11 and nlohmann-json are header-only and every command includes them: parsed once, not once
# per command.
target_precompile_headers(resetlab PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
if(RESETLAB_APP_WITH_UI)
  target_link_libraries(resetlab PRIVATE ResetLab::ui)
  target_compile_definitions(resetlab PRIVATE RESETLAB_WITH_UI=1)
endif()
install(TARGETS resetlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
