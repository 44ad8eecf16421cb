# SPDX-License-Identifier: GPL-3.0-or-later
# The Python module's pytest suite (python3-pytest), against the resetlab binary of the same build.
set(_env
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
  "RESETLAB_BINARY=$<TARGET_FILE:resetlab>"
  "RESETLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "RESETLAB_SANITIZED_BUILD=$<BOOL:${RESETLAB_SANITIZE}>"
  "QT_QPA_PLATFORM=offscreen")
if(RESETLAB_SANITIZE)
  # The module is tested as the build made it, sanitized: Python itself is not, so the sanitizer's
  # runtime is preloaded into it. CPython keeps its objects at exit by design, so leaks are not
  # checked there (the C++ suites check them); a small quarantine keeps the memory test meaningful.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(_runtime libclang_rt.asan-x86_64.so)
  else()
    set(_runtime libasan.so)
  endif()
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${_runtime}
                  OUTPUT_VARIABLE _asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _env "LD_PRELOAD=${_asan_runtime}"
    "ASAN_OPTIONS=detect_leaks=0:quarantine_size_mb=16:abort_on_error=1:intercept_tls_get_addr=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
add_test(NAME python.module
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.module PROPERTIES ENVIRONMENT "${_env}" LABELS python TIMEOUT 900)
