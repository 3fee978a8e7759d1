# The command-line commands live in keypose_cli (no Qt) so the mains stay thin and tests can call
# the commands in-process.
file(GLOB KP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_library(keypose_cli STATIC ${KP_CLI_SOURCES})
target_include_directories(keypose_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keypose_cli PUBLIC keypose_core CLI11::CLI11)

add_executable(keypose keypose_main.cpp)
target_link_libraries(keypose PRIVATE keypose_cli)
install(TARGETS keypose RUNTIME DESTINATION bin)

if(KP_BUILD_UI)
  add_executable(keypose-studio studio_main.cpp)
  target_link_libraries(keypose-studio PRIVATE keypose_ui)
  install(TARGETS keypose-studio RUNTIME DESTINATION bin)
endif()

# The manual pages of both programs (docs/man; tests/cli/test_help.cpp keeps them in step with
# the --help texts).
include(GNUInstallDirs)
install(FILES ${CMAKE_SOURCE_DIR}/docs/man/keypose.1 ${CMAKE_SOURCE_DIR}/docs/man/keypose-studio.1
        DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
