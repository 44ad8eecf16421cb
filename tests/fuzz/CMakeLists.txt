# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets, built by the clang sanitizer build of the tests (cmake --preset ci). The core is
# instrumented for coverage (fuzzer-no-link), which the tests linked against it do not notice;
# each target links with -fsanitize=fuzzer,address,undefined.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RESETLAB_FUZZ needs clang (cmake --preset ci)")
endif()
target_compile_options(resetlab_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
target_link_options(resetlab_core INTERFACE -fsanitize=address,undefined)
foreach(target fuzz_design_file fuzz_frf_csv)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE ResetLab::core resetlab_warnings)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
