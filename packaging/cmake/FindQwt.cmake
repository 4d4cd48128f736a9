# SPDX-License-Identifier: GPL-3.0-or-later
# Finds Qwt >= 6.2 built for Qt6 and defines the imported target Qwt::Qwt.
# Looks in QWT_ROOT (the prefix packaging/deps/build-qwt.sh installs into), then system paths
# (Fedora, Arch, MSYS2, vcpkg and newer Debian ship libqwt-qt6).
find_path(Qwt_INCLUDE_DIR NAMES qwt_plot.h
  HINTS ${QWT_ROOT} ENV QWT_ROOT
  PATH_SUFFIXES include include/qwt include/qwt-qt6 include/qt6/qwt include/qwt6-qt6)
find_library(Qwt_LIBRARY NAMES qwt qwt-qt6 qwt6-qt6
  HINTS ${QWT_ROOT} ENV QWT_ROOT PATH_SUFFIXES lib lib64)
if(Qwt_INCLUDE_DIR AND EXISTS "${Qwt_INCLUDE_DIR}/qwt_global.h")
  file(STRINGS "${Qwt_INCLUDE_DIR}/qwt_global.h" _qwt_ver REGEX "^#define QWT_VERSION_STR")
  string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" Qwt_VERSION "${_qwt_ver}")
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Qwt REQUIRED_VARS Qwt_LIBRARY Qwt_INCLUDE_DIR VERSION_VAR Qwt_VERSION)
if(Qwt_FOUND AND NOT TARGET Qwt::Qwt)
  add_library(Qwt::Qwt SHARED IMPORTED)
  set_target_properties(Qwt::Qwt PROPERTIES IMPORTED_LOCATION "${Qwt_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${Qwt_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "Qt6::Widgets;Qt6::Svg;Qt6::PrintSupport;Qt6::Concurrent"
    INTERFACE_COMPILE_DEFINITIONS "QWT_DLL")
endif()
