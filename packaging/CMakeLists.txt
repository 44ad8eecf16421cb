# SPDX-License-Identifier: GPL-3.0-or-later
# Desktop integration, man page, licence, examples, packaging tests and the CPack DEB package of
# ResetLab.
# Expects the including project to have called include(GNUInstallDirs) and to define the target
# `resetlab` with its own install() rule.

set(RESETLAB_APP_ID org.resetlab.ResetLab)
set(RESETLAB_DESKTOP_FILE  ${CMAKE_CURRENT_SOURCE_DIR}/${RESETLAB_APP_ID}.desktop)
set(RESETLAB_METAINFO_FILE ${CMAKE_CURRENT_SOURCE_DIR}/${RESETLAB_APP_ID}.metainfo.xml)
set(RESETLAB_MIME_FILE     ${CMAKE_CURRENT_SOURCE_DIR}/resetlab-design.xml)
set(RESETLAB_ICON_SVG      ${CMAKE_CURRENT_SOURCE_DIR}/icons/${RESETLAB_APP_ID}.svg)
set(RESETLAB_MAN_PAGE      ${CMAKE_CURRENT_SOURCE_DIR}/resetlab.1)
set(RESETLAB_LICENSE_FILE  ${CMAKE_CURRENT_SOURCE_DIR}/../LICENSE)
set(RESETLAB_ICON_SIZES 16 32 48 64 128 256)

# --- Desktop entry, AppStream metadata, MIME type, scalable icon, licence --------------------------
install(FILES ${RESETLAB_DESKTOP_FILE}  DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${RESETLAB_METAINFO_FILE} DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${RESETLAB_MIME_FILE}     DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
install(FILES ${RESETLAB_ICON_SVG}
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${RESETLAB_LICENSE_FILE}  DESTINATION ${CMAKE_INSTALL_DOCDIR})

# --- Examples: the designs of File → Open Example (built into the window) for the command line ----
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../resources/examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)

# --- Raster icons, rendered from the SVG at build time ---------------------------------------------
find_program(RESETLAB_RSVG_CONVERT rsvg-convert)
if(RESETLAB_RSVG_CONVERT)
  set(_resetlab_icon_pngs)
  foreach(_size IN LISTS RESETLAB_ICON_SIZES)
    set(_dir ${CMAKE_CURRENT_BINARY_DIR}/icons/${_size}x${_size})
    set(_png ${_dir}/${RESETLAB_APP_ID}.png)
    add_custom_command(
      OUTPUT ${_png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${_dir}
      COMMAND ${RESETLAB_RSVG_CONVERT} --width=${_size} --height=${_size}
              --output=${_png} ${RESETLAB_ICON_SVG}
      DEPENDS ${RESETLAB_ICON_SVG}
      COMMENT "Rendering ${_size}x${_size} application icon"
      VERBATIM)
    list(APPEND _resetlab_icon_pngs ${_png})
    install(FILES ${_png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${_size}x${_size}/apps)
  endforeach()
  add_custom_target(resetlab_icons ALL DEPENDS ${_resetlab_icon_pngs})
else()
  message(STATUS "rsvg-convert not found: PNG application icons are skipped "
                 "(only the scalable SVG icon is installed)")
endif()

# --- Man page, compressed reproducibly (no name, no timestamp) -------------------------------------
find_program(RESETLAB_GZIP gzip)
if(RESETLAB_GZIP)
  set(_man_copy ${CMAKE_CURRENT_BINARY_DIR}/man/resetlab.1)
  add_custom_command(
    OUTPUT ${_man_copy}.gz
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man
    COMMAND ${CMAKE_COMMAND} -E copy ${RESETLAB_MAN_PAGE} ${_man_copy}
    COMMAND ${RESETLAB_GZIP} -9nf ${_man_copy}
    DEPENDS ${RESETLAB_MAN_PAGE}
    COMMENT "Compressing man page resetlab.1"
    VERBATIM)
  add_custom_target(resetlab_man ALL DEPENDS ${_man_copy}.gz)
  install(FILES ${_man_copy}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(STATUS "gzip not found: the man page is installed uncompressed")
  install(FILES ${RESETLAB_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# --- Tests of the packaging files -------------------------------------------------------------------
if(BUILD_TESTING)
  find_program(RESETLAB_DESKTOP_FILE_VALIDATE desktop-file-validate)
  if(RESETLAB_DESKTOP_FILE_VALIDATE)
    add_test(NAME packaging.desktop_file_validate
             COMMAND ${RESETLAB_DESKTOP_FILE_VALIDATE} ${RESETLAB_DESKTOP_FILE})
  else()
    message(STATUS "desktop-file-validate not found: desktop entry test skipped")
  endif()

  find_program(RESETLAB_APPSTREAMCLI appstreamcli)
  if(RESETLAB_APPSTREAMCLI)
    add_test(NAME packaging.appstream_validate
             COMMAND ${RESETLAB_APPSTREAMCLI} validate --no-net ${RESETLAB_METAINFO_FILE})
  else()
    message(STATUS "appstreamcli not found: AppStream metadata test skipped")
  endif()

  find_program(RESETLAB_GROFF groff)
  if(RESETLAB_GROFF)
    # groff exits 0 even when it warns, so any output at all fails the test.
    add_test(NAME packaging.man_page_lint
             COMMAND ${RESETLAB_GROFF} -ww -man -z ${RESETLAB_MAN_PAGE})
    set_tests_properties(packaging.man_page_lint PROPERTIES FAIL_REGULAR_EXPRESSION ".")
  else()
    message(STATUS "groff not found: man page lint test skipped")
  endif()

  # The release listed in the metainfo file and the man page header must match the project.
  add_test(NAME packaging.version_consistency
           COMMAND ${CMAKE_COMMAND}
                   -DVERSION=${PROJECT_VERSION}
                   -DMETAINFO=${RESETLAB_METAINFO_FILE}
                   -DMAN_PAGE=${RESETLAB_MAN_PAGE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check-version.cmake)

  # What the package holds, where the README says: installed into a scratch prefix.
  add_test(NAME packaging.install_layout
           COMMAND ${CMAKE_COMMAND}
                   -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   -DPREFIX=${CMAKE_BINARY_DIR}/install-layout-test
                   -DDOCDIR=${CMAKE_INSTALL_DOCDIR}
                   -DPYTHON_DIR=$<$<TARGET_EXISTS:resetlab_python>:${RESETLAB_PYTHON_INSTALL_DIR}>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check-install.cmake)
endif()

# --- Debian package ---------------------------------------------------------------------------------
set(RESETLAB_HOMEPAGE "https://resetlab.example.org")
if(PROJECT_HOMEPAGE_URL)
  set(RESETLAB_HOMEPAGE "${PROJECT_HOMEPAGE_URL}")
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME resetlab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "ResetLab developers")
set(CPACK_PACKAGE_CONTACT "ResetLab developers <dev@resetlab.org>")
set(CPACK_PACKAGE_HOMEPAGE_URL "${RESETLAB_HOMEPAGE}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "workbench for designing and tuning reset controllers")
set(CPACK_RESOURCE_FILE_LICENSE ${RESETLAB_LICENSE_FILE})
set(CPACK_RPM_PACKAGE_LICENSE "GPL-3.0-or-later")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES TRUE)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_NAME resetlab)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "ResetLab developers <dev@resetlab.org>")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${RESETLAB_HOMEPAGE}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION TRUE)
# Loaded at run time, so dpkg-shlibdeps cannot see them: the Qt window system plugins (xcb,
# wayland), the Mesa drivers for on-screen OpenGL, and the fonts the reports are set in.
# libosmesa6 is opened at run time (dlopen), so dpkg-shlibdeps cannot see it.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libosmesa6")
# The Python module (lib/python3/dist-packages/resetlab*.so) is loaded by python3, which
# dpkg-shlibdeps does not see; NumPy is imported when it first returns an array.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri, fonts-dejavu-core, python3, python3-numpy")
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
"ResetLab designs and tunes reset controllers for precision motion. It places
a Reset PID, whose constant-in-gain, lead-in-phase reset element takes over
the phase lead of the differentiator, side by side with a classical PID on a
precision positioning stage.

It shows describing-function Bode plots including higher-order harmonics,
sensitivity and complementary sensitivity, loop metrics, a stability check
and sampled time-domain tracking and noise simulations, and writes PDF and PNG
reports from the command line without a display.

License: GPL-3.0-or-later.")

set(CPACK_SOURCE_GENERATOR TGZ)
set(CPACK_SOURCE_PACKAGE_FILE_NAME resetlab-${PROJECT_VERSION})
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build/" "/out/" "/\\\\.cache/")

include(CPack)
