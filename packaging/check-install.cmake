# SPDX-License-Identifier: GPL-3.0-or-later
# Installs the build into PREFIX and checks that the program, the examples (the Python ones too)
# and, when it is built, the Python module are where the README and the man page say: bin/,
# DOCDIR/examples (share/doc/resetlab), PYTHON_DIR (lib/python3/dist-packages).
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
                RESULT_VARIABLE result OUTPUT_QUIET ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${errors}")
endif()
if(IS_ABSOLUTE "${DOCDIR}")
  message(FATAL_ERROR "the documentation folder ${DOCDIR} is absolute: it would not follow the install prefix")
endif()
set(expected bin/resetlab ${DOCDIR}/LICENSE ${DOCDIR}/examples/examples.json ${DOCDIR}/examples/paper_design.json
    ${DOCDIR}/examples/python/gamma_sweep.py)
if(PYTHON_DIR)
  list(APPEND expected ${PYTHON_DIR}/resetlab.pyi)
  file(GLOB module "${PREFIX}/${PYTHON_DIR}/resetlab*.so")
  if(NOT module)
    message(FATAL_ERROR "the Python module is not in ${PREFIX}/${PYTHON_DIR}")
  endif()
endif()
foreach(f IN LISTS expected)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "${f} is not installed (looked in ${PREFIX})")
  endif()
endforeach()
file(REMOVE_RECURSE "${PREFIX}")
