# SPDX-License-Identifier: GPL-3.0-or-later
# The Qt layer: figure builders (shared by the window and the report), the window, the headless
# report and the OpenGL design landscape. Sources are picked up by glob.
file(GLOB_RECURSE RESETLAB_UI_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)
add_library(resetlab_ui STATIC ${RESETLAB_UI_SOURCES} ${PROJECT_SOURCE_DIR}/resources/resetlab.qrc)
add_library(ResetLab::ui ALIAS resetlab_ui)
target_include_directories(resetlab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# QCustomPlot (with the Qt headers it includes) and Eigen parsed once, not once per file.
target_precompile_headers(resetlab_ui PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/figures/qcustomplot_include.hpp <Eigen/Dense>)
target_link_libraries(resetlab_ui
  PUBLIC ResetLab::core Qt6::Core Qt6::Gui Qt6::Widgets Qt6::PrintSupport Qt6::OpenGL Qt6::OpenGLWidgets
         Qt6::Svg QCustomPlotQt6::QCustomPlotQt6
  PRIVATE resetlab_warnings ${CMAKE_DL_LIBS})
# OSMesa is loaded at run time (dlopen) by the off-screen landscape renderer: only its headers
# are needed here.
target_include_directories(resetlab_ui PRIVATE ${OSMesa_INCLUDE_DIRS})
string(REGEX MATCH "^[0-9]+" RESETLAB_OSMESA_MAJOR "${OSMesa_VERSION}")
target_compile_definitions(resetlab_ui PRIVATE RESETLAB_OSMESA_SONAME="libOSMesa.so.${RESETLAB_OSMESA_MAJOR}")
target_compile_definitions(resetlab_ui PUBLIC QT_NO_CAST_FROM_ASCII QT_NO_FOREACH QT_NO_KEYWORDS
  QT_NO_URL_CAST_FROM_STRING QT_NO_CAST_TO_ASCII)
