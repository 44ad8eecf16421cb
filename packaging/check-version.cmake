# SPDX-License-Identifier: GPL-3.0-or-later
# Checks that the packaging files name the project version.
# Usage: cmake -DVERSION=x.y.z -DMETAINFO=file.metainfo.xml -DMAN_PAGE=file.1 -P check-version.cmake

foreach(_var VERSION METAINFO MAN_PAGE)
  if(NOT DEFINED ${_var})
    message(FATAL_ERROR "check-version.cmake: -D${_var}=... is required")
  endif()
endforeach()

file(READ ${METAINFO} _metainfo)
string(REGEX MATCH "<release[^>]*version=\"([^\"]*)\"" _release "${_metainfo}")
if(NOT CMAKE_MATCH_1 STREQUAL VERSION)
  message(FATAL_ERROR
    "${METAINFO}: newest <release> is version \"${CMAKE_MATCH_1}\", expected \"${VERSION}\"")
endif()

file(STRINGS ${MAN_PAGE} _th REGEX "^\\.TH ")
if(NOT _th MATCHES "\"ResetLab ${VERSION}\"")
  message(FATAL_ERROR "${MAN_PAGE}: .TH line is \"${_th}\", expected it to name \"ResetLab ${VERSION}\"")
endif()
message(STATUS "packaging files name version ${VERSION}")
