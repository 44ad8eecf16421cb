# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(ResetLab
  VERSION 0.1.0
  DESCRIPTION "Workbench for designing and tuning reset controllers"
  HOMEPAGE_URL "https://resetlab.example.org"
  LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Relative, so that it lands under the install prefix (/usr/share/doc/resetlab in the package);
# set before GNUInstallDirs, whose default would be share/doc/ResetLab.
set(CMAKE_INSTALL_DOCDIR "share/doc/resetlab" CACHE PATH "Documentation folder")
include(GNUInstallDirs)
include(CTest)

option(RESETLAB_WERROR "Treat compiler warnings as errors" OFF)
option(RESETLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RESETLAB_BUILD_UI "Build the Qt window, the report renderer and the GUI tests" ON)
option(RESETLAB_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(RESETLAB_PYTHON "Build the resetlab Python module where pybind11 and Python are found" ON)

# Flags every ResetLab target gets (third-party code is not compiled here).
add_library(resetlab_warnings INTERFACE)
target_compile_options(resetlab_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  $<$<BOOL:${RESETLAB_WERROR}>:-Werror>)
if(RESETLAB_SANITIZE)
  target_compile_options(resetlab_warnings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(resetlab_warnings INTERFACE -fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)
# oneTBB: the one parallel loop (core/parallel.hpp): work stealing, nested loops that share the
# cores, cancellation and exceptions carried to the caller.
find_package(TBB 2021 REQUIRED)
# NLopt: the automatic tuner's optimiser (core/autotune.hpp). Debian's libnlopt-cxx-dev ships two
# configs named NLopt, for the C library (target NLopt::nlopt) and for its C++ build
# (NLopt::nlopt_cxx); nlopt.hpp wraps the C API, so either serves.
find_package(NLopt 2.7 REQUIRED)
if(TARGET NLopt::nlopt)
  set(RESETLAB_NLOPT_TARGET NLopt::nlopt)
elseif(TARGET NLopt::nlopt_cxx)
  set(RESETLAB_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  message(FATAL_ERROR "NLopt was found but defines neither NLopt::nlopt nor NLopt::nlopt_cxx")
endif()

# DSDP 5 (Benson & Ye; Debian libdsdp-dev): the SDP solver of the H_β LMI (stability/h_beta_lmi.hpp).
# Its licence (University of Chicago, permissive: copy, modify and redistribute with the notice
# kept) mixes with GPL-3.0-or-later; CSDP's CPL does not. Debian ships neither a CMake config nor a
# pkg-config file for it: the header and the library are found directly.
find_path(DSDP_INCLUDE_DIR dsdp/dsdp5.h REQUIRED)
find_library(DSDP_LIBRARY NAMES dsdp REQUIRED)
add_library(DSDP::dsdp UNKNOWN IMPORTED)
set_target_properties(DSDP::dsdp PROPERTIES IMPORTED_LOCATION ${DSDP_LIBRARY} INTERFACE_INCLUDE_DIRECTORIES ${DSDP_INCLUDE_DIR})

add_subdirectory(core)

if(RESETLAB_BUILD_UI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport OpenGL OpenGLWidgets Svg Test)
  find_package(QCustomPlotQt6 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
    add_subdirectory(ui)
  endif()
endif()

add_subdirectory(app)

if(RESETLAB_PYTHON)
  # Debian's Python, where python3-numpy and python3-pytest are (not another python3 on PATH).
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    add_subdirectory(python)
  else()
    message(STATUS "The Python module is not built: install pybind11-dev and python3-dev (packaging/debian-deps.sh)")
  endif()
endif()

if(BUILD_TESTING)
  find_package(GTest 1.10 REQUIRED)
  add_subdirectory(tests)
endif()

if(RESETLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/packaging/CMakeLists.txt)
  add_subdirectory(packaging)
endif()

set(_resetlab_found "Eigen ${Eigen3_VERSION}, oneTBB ${TBB_VERSION}, NLopt ${NLopt_VERSION}, DSDP ${DSDP_LIBRARY}, nlohmann_json ${nlohmann_json_VERSION}, CLI11 ${CLI11_VERSION}")
if(RESETLAB_BUILD_UI)
  string(APPEND _resetlab_found ", Qt ${Qt6_VERSION}, QCustomPlot, OSMesa ${OSMesa_VERSION}")
endif()
message(STATUS "ResetLab ${PROJECT_VERSION}: build type ${CMAKE_BUILD_TYPE}, UI ${RESETLAB_BUILD_UI}, "
               "tests ${BUILD_TESTING}, Werror ${RESETLAB_WERROR}, sanitizers ${RESETLAB_SANITIZE}, "
               "fuzzers ${RESETLAB_FUZZ}; found ${_resetlab_found}")
