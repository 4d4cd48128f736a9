# SPDX-License-Identifier: GPL-3.0-or-later
# tensorcal_ui: Qt widgets and view models over tensorcal_core. No numerics here.
# One folder per panel (acquire, calibrate, positioning, report), plus sources, session, widgets,
# shell and text. Includes are written from ui/: "session/session_store.h".
file(GLOB_RECURSE TENSORCAL_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
                                                ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(tensorcal_ui STATIC ${TENSORCAL_UI_SOURCES})
target_include_directories(tensorcal_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tensorcal_ui PUBLIC tensorcal_core Qt6::Widgets Qt6::SerialPort Qt6::Svg
                                          Qt6::PrintSupport Qt6::Concurrent Qwt::Qwt
                                   PRIVATE tensorcal_resources nlohmann_json::nlohmann_json)
tensorcal_target_defaults(tensorcal_ui)
