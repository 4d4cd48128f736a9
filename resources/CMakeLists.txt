# SPDX-License-Identifier: GPL-3.0-or-later
# Icons, translations and other resources compiled into the programs.
add_library(tensorcal_resources STATIC tensorcal.qrc)
target_link_libraries(tensorcal_resources PUBLIC Qt6::Core)
file(GLOB TENSORCAL_TS_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/translations/*.ts)
if(TENSORCAL_TS_FILES)
  # lupdate reads the programs' sources, not this target's (it has none): build the target
  # update_translations to refresh the .ts files; strings gone from the code are dropped.
  file(GLOB_RECURSE TENSORCAL_TR_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/ui/*.cpp ${PROJECT_SOURCE_DIR}/ui/*.h
       ${PROJECT_SOURCE_DIR}/app/*.cpp ${PROJECT_SOURCE_DIR}/app/*.h)
  qt_add_translations(tensorcal_resources TS_FILES ${TENSORCAL_TS_FILES}
                      SOURCES ${TENSORCAL_TR_SOURCES}
                      LUPDATE_OPTIONS -locations none -no-obsolete
                      RESOURCE_PREFIX /i18n)
endif()
