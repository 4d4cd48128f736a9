# SPDX-License-Identifier: GPL-3.0-or-later
# Install rules and CPack packages (DEB, TGZ). Included from the top-level CMakeLists.txt, so
# paths are relative to CMAKE_CURRENT_LIST_DIR (this folder), not CMAKE_CURRENT_SOURCE_DIR.
set(TENSORCAL_PACKAGING_DIR ${CMAKE_CURRENT_LIST_DIR})
set(TENSORCAL_REPO_DIR ${CMAKE_CURRENT_LIST_DIR}/..)
# Qwt for Qt6 is not a Debian 12 package: it is bundled privately here and found via RPATH.
set(TENSORCAL_PRIVATE_LIBDIR lib/tensorcal)
# `make install` and cpack build only what they install (packaging/check-deb.sh builds the
# three programs first), not every test and benchmark.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)

foreach(program tensorcal tensorcal-cli tensorcal-sim tensorcal-report)
  if(TARGET ${program})
    set_target_properties(${program} PROPERTIES INSTALL_RPATH "$ORIGIN/../${TENSORCAL_PRIVATE_LIBDIR}")
  endif()
endforeach()

if(TENSORCAL_BUILD_UI)
  # The real file plus its SONAME and versioned links (libqwt.so.6, .6.3, .6.3.0).
  get_filename_component(_qwt_real "${Qwt_LIBRARY}" REALPATH)
  get_filename_component(_qwt_dir "${_qwt_real}" DIRECTORY)
  file(GLOB _qwt_files "${_qwt_dir}/libqwt*.so.6*")
  install(FILES ${_qwt_files} DESTINATION ${TENSORCAL_PRIVATE_LIBDIR} COMPONENT runtime)

  # Translations: the .qm files lrelease writes into the build's resources/ (they are also
  # compiled into the programs); globbed at install time because they appear at build time.
  install(CODE "file(GLOB _qm \"${CMAKE_BINARY_DIR}/resources/*.qm\")
    if(_qm)
      file(INSTALL \${_qm} DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/tensorcal/translations\")
    endif()" COMPONENT runtime)

  install(FILES ${TENSORCAL_PACKAGING_DIR}/linux/tensorcal.desktop
          DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
  install(FILES ${TENSORCAL_PACKAGING_DIR}/linux/io.tensorcal.TensorCal.metainfo.xml
          DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo COMPONENT runtime)
  foreach(size 16 24 32 48 64 128 256 512)
    install(FILES ${TENSORCAL_REPO_DIR}/resources/icons/tensorcal-${size}.png
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
            RENAME tensorcal.png COMPONENT runtime)
  endforeach()
  install(FILES ${TENSORCAL_REPO_DIR}/resources/icons/tensorcal.svg
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT runtime)
endif()

# Man pages: help2man reads each program's --help and --version at build time
# (packaging/man/make-man.sh; tensorcal-cli's page has a section per command), gzipped as
# Debian installs them. Part of ALL, so tests/scripts/test_man_pages.sh finds them.
set(TENSORCAL_MAN_DIR ${CMAKE_BINARY_DIR}/man)
set(_man_pages)
set(_man_tensorcal "calibrate cross-shaped magnetic gradient tensor arrays (desktop application)")
set(_man_tensorcal-cli "calibrate magnetic gradient tensor arrays from the command line")
set(_man_tensorcal-sim "a simulated magnetic gradient tensor array on a pseudo-terminal")
set(_man_tensorcal-report "write a TensorCal calibration report as PDF")
foreach(program tensorcal tensorcal-cli tensorcal-sim tensorcal-report)
  if(TARGET ${program})
    set(_page ${TENSORCAL_MAN_DIR}/${program}.1.gz)
    add_custom_command(OUTPUT ${_page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${TENSORCAL_MAN_DIR}
      COMMAND bash ${TENSORCAL_PACKAGING_DIR}/man/make-man.sh $<TARGET_FILE:${program}> ${program}
              "${_man_${program}}" ${_page}
      DEPENDS ${program} ${TENSORCAL_PACKAGING_DIR}/man/make-man.sh
      COMMENT "Man page ${program}.1 (help2man)" VERBATIM)
    list(APPEND _man_pages ${_page})
  endif()
endforeach()
add_custom_target(tensorcal_man ALL DEPENDS ${_man_pages})
install(FILES ${_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)

# Debian keeps a package's docs under its package name (GNUInstallDirs' DOCDIR is the project's).
set(TENSORCAL_DOC_DIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/tensorcal)
install(FILES ${TENSORCAL_REPO_DIR}/README.md ${TENSORCAL_REPO_DIR}/CHANGELOG.md
        ${TENSORCAL_REPO_DIR}/LICENSE DESTINATION ${TENSORCAL_DOC_DIR} COMPONENT runtime)
# The manual as files too (the programs carry it compiled in); the README's links into docs/
# resolve beside it.
file(GLOB TENSORCAL_DOC_PAGES CONFIGURE_DEPENDS ${TENSORCAL_REPO_DIR}/docs/*.md)
install(FILES ${TENSORCAL_DOC_PAGES} DESTINATION ${TENSORCAL_DOC_DIR}/docs COMPONENT runtime)
# Debian's place for the licence statement (machine-readable copyright format).
install(FILES ${TENSORCAL_PACKAGING_DIR}/linux/copyright DESTINATION ${TENSORCAL_DOC_DIR}
        COMPONENT runtime)

# ---- CPack -------------------------------------------------------------------------------
set(CPACK_PACKAGE_NAME tensorcal)
set(CPACK_PACKAGE_VENDOR "The TensorCal team")
set(CPACK_PACKAGE_CONTACT "The TensorCal team <tensorcal@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_INSTALL_DIRECTORY tensorcal)
# The licence (tests/scripts/test_licence.sh checks the configured CPackConfig.cmake).
set(TENSORCAL_LICENSE_SPDX GPL-3.0-or-later)
set(CPACK_RESOURCE_FILE_LICENSE ${TENSORCAL_REPO_DIR}/LICENSE)
set(CPACK_RPM_PACKAGE_LICENSE ${TENSORCAL_LICENSE_SPDX})
set(CPACK_PACKAGE_LICENSE ${TENSORCAL_LICENSE_SPDX})
set(CPACK_PACKAGE_FILE_NAME "tensorcal-${PROJECT_VERSION}-${CMAKE_SYSTEM_PROCESSOR}")
set(CPACK_GENERATOR "DEB;TGZ")
set(CPACK_STRIP_FILES ON)
set(CPACK_INCLUDE_TOPLEVEL_DIRECTORY ON)
set(CPACK_SOURCE_GENERATOR "")

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Prefix: CPackDeb defaults to /usr; the .tar.gz is relocatable (bin/, lib/tensorcal/, share/).
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "Calibration of cross-shaped magnetic gradient tensor arrays\n\
 TensorCal records four three-axis fluxgates on a cross while the array is turned,\n\
 estimates each sensor's errors from the gradient tensor's invariants (DA-LM and\n\
 alternatives) and exports calibration files, corrected data and reports. Contains\n\
 the desktop application, tensorcal-cli and the simulated instrument tensorcal-sim.")
# dpkg-shlibdeps turns the programs' NEEDED libraries into Depends; the bundled Qwt is
# private (found in the package itself through the private dir).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(TENSORCAL_BUILD_UI)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS "${_qwt_dir}")
  # Loaded at run time as plugins, so invisible to dpkg-shlibdeps: the xcb/wayland platform
  # plugins and the SVG icon engine.
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins, libqt6svg6")
endif()

include(CPack)
