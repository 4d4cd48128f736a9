# SPDX-License-Identifier: GPL-3.0-or-later
# Thin mains. Command implementations live in app/cli/cmd_*.cpp and register themselves.
file(GLOB TENSORCAL_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(tensorcal-cli ${TENSORCAL_CLI_SOURCES})
target_link_libraries(tensorcal-cli PRIVATE tensorcal_core nlohmann_json::nlohmann_json)
target_include_directories(tensorcal-cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
tensorcal_target_defaults(tensorcal-cli)
if(TENSORCAL_STATIC_CERES_ACTIVE)
  target_link_options(tensorcal-cli PRIVATE -static-libstdc++ -static-libgcc)  # see TensorCalStaticCeres
endif()
install(TARGETS tensorcal-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

file(GLOB TENSORCAL_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
if(TENSORCAL_SIM_SOURCES)
  add_executable(tensorcal-sim ${TENSORCAL_SIM_SOURCES})
  target_link_libraries(tensorcal-sim PRIVATE tensorcal_core util)
  tensorcal_target_defaults(tensorcal-sim)
  install(TARGETS tensorcal-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(TENSORCAL_BUILD_UI)
  add_executable(tensorcal gui/main.cpp)
  target_link_libraries(tensorcal PRIVATE tensorcal_ui)
  tensorcal_target_defaults(tensorcal)
  install(TARGETS tensorcal RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

  # The PDF report needs Qt; tensorcal-cli execs this so that it never loads Qt itself.
  add_executable(tensorcal-report report/main.cpp)
  target_link_libraries(tensorcal-report PRIVATE tensorcal_ui)
  tensorcal_target_defaults(tensorcal-report)
  add_dependencies(tensorcal-cli tensorcal-report)
  install(TARGETS tensorcal-report RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
