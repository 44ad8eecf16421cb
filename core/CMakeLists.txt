# SPDX-License-Identifier: GPL-3.0-or-later
# The core library: C++20 + Eigen, no Qt. One folder per concept (src/<concept>/ mirrors
# include/resetlab/<concept>/), one concept per file; sources are picked up by glob.
file(GLOB_RECURSE RESETLAB_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE RESETLAB_CORE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/resetlab/*.hpp)

add_library(resetlab_core STATIC ${RESETLAB_CORE_SOURCES} ${RESETLAB_CORE_HEADERS})
add_library(ResetLab::core ALIAS resetlab_core)
target_include_directories(resetlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# A concept's private headers (core/src/<concept>/*.hpp), for the few that another concept reads.
target_include_directories(resetlab_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(resetlab_core
  PUBLIC Eigen3::Eigen Threads::Threads nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb ${RESETLAB_NLOPT_TARGET} DSDP::dsdp resetlab_warnings)
target_compile_definitions(resetlab_core PUBLIC RESETLAB_VERSION="${PROJECT_VERSION}")
set_target_properties(resetlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Eigen and nlohmann-json are header-only and most sources include them: parsed once. Not with
# GCC 12: with these headers precompiled it reports false -Warray-bounds errors in std::string's
# inlined copies (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_precompile_headers(resetlab_core PRIVATE <Eigen/Dense> <nlohmann/json.hpp> <complex> <functional> <memory>
                            <optional> <string> <vector>)
endif()
# GCC 12 at -O3 (the release build) warns -Wrestrict falsely where it inlines
# operator+(const char*, std::string&&): a memcpy of "9223372036854775810 or more bytes" that may
# overlap (GCC bug 105329). Silenced in the files where it arises, for GCC before 13 only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  set_source_files_properties(src/base/text_file.cpp src/design/design_validation.cpp src/tour/tour_quantity.cpp
                              src/tuning/autotune_export.cpp PROPERTIES COMPILE_OPTIONS -Wno-restrict)
endif()

# The built-in paper design: resources/examples/paper_design.json (the first example of File →
# Open Example) compiled into the library, so that every command has it without a data folder.
set(RESETLAB_PAPER_DESIGN ${PROJECT_SOURCE_DIR}/resources/examples/paper_design.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RESETLAB_PAPER_DESIGN})
file(READ ${RESETLAB_PAPER_DESIGN} RESETLAB_PAPER_DESIGN_JSON)
configure_file(paper_design_json.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/paper_design_json.hpp @ONLY)
target_include_directories(resetlab_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The registered controller structures: one file each in src/structures/kinds/ (each ends with
# RESETLAB_REGISTER_STRUCTURE(<file stem>, …)), listed here so that none is left out of the link.
file(GLOB RESETLAB_STRUCTURE_KINDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/structures/kinds/*.cpp)
set(RESETLAB_STRUCTURE_DECLARATIONS "")
set(RESETLAB_STRUCTURE_LIST "")
foreach(kind_file IN LISTS RESETLAB_STRUCTURE_KINDS)
  get_filename_component(kind ${kind_file} NAME_WE)
  string(APPEND RESETLAB_STRUCTURE_DECLARATIONS "const Structure& ${kind}();\n")
  string(APPEND RESETLAB_STRUCTURE_LIST "&catalog::${kind}(), ")
endforeach()
configure_file(structure_catalog.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/structure_catalog.cpp @ONLY)
target_sources(resetlab_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/structure_catalog.cpp)
