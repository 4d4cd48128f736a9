# Icons, translations and other resources compiled into the programs.
add_library(tensorcal_resources STATIC tensorcal.qrc)
target_link_libraries(tensorcal_resources PUBLIC Qt6::Core)
file(GLOB TENSORCAL_TS_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/translations/*.ts)
if(TENSORCAL_TS_FILES)
  qt_add_translations(tensorcal_resources TS_FILES ${TENSORCAL_TS_FILES}
                      RESOURCE_PREFIX /i18n)
endif()
