# SPDX-License-Identifier: GPL-3.0-or-later
# The `resetlab` Python module: the core for scripts, notebooks and CI. pybind11 (Debian
# pybind11-dev) because it maps the core's value types, exceptions and NumPy arrays with no code
# generator and no runtime of its own; the module links the core statically.
pybind11_add_module(resetlab_python MODULE
  module.cpp
  cancellable.cpp
  design_binding.cpp
  study_binding.cpp
  tune_binding.cpp
  python_values.cpp)
target_include_directories(resetlab_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(resetlab_python PRIVATE ResetLab::core resetlab_warnings)
# pybind11's headers are third-party code: no -Wshadow/-Wold-style-cast of ours on them.
target_include_directories(resetlab_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS} ${Python_INCLUDE_DIRS})
# `import resetlab` from the build tree: PYTHONPATH=<build>/python.
set_target_properties(resetlab_python PROPERTIES
  OUTPUT_NAME resetlab
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
add_custom_command(TARGET resetlab_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/resetlab.pyi ${CMAKE_BINARY_DIR}/python/resetlab.pyi)

# Installed where Debian's Python finds its packages (/usr/lib/python3/dist-packages).
set(RESETLAB_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE PATH "Where the Python module is installed")
install(TARGETS resetlab_python LIBRARY DESTINATION ${RESETLAB_PYTHON_INSTALL_DIR})
install(FILES resetlab.pyi DESTINATION ${RESETLAB_PYTHON_INSTALL_DIR})
