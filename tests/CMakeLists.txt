include(GoogleTest)

# Core and command-line tests: one GoogleTest executable per folder of tests/core (and tests/cli),
# so a module's tests build and run alone: `ninja -C build test_audio && ./build/bin/test_audio`.
function(kp_gtest_folder folder name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE KP_SHARED_DATA_DIR="${KP_SHARED_DATA_DIR}"
                             KP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                             KP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  # A test without ../shared/data skips (tests/shared_data.h) and ctest counts it as skipped.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
                       SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

file(GLOB KP_CORE_TEST_FOLDERS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/core/*)
foreach(dir ${KP_CORE_TEST_FOLDERS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(module ${dir} NAME)
    kp_gtest_folder(core/${module} test_${module} keypose_core)
  endif()
endforeach()
kp_gtest_folder(cli test_cli keypose_cli)
add_subdirectory(fuzz)
add_subdirectory(malformed)
if(TARGET test_cli)
  add_dependencies(test_cli keypose)
endif()

# UI tests: one QtTest executable per file, run under Xvfb (a QOpenGLWidget cannot run on the
# offscreen platform). They share one lock so that two Xvfb servers never race for a display.
# tests/ui/skeleton and tests/ui/review link only their own library, so they build alone.
if(KP_BUILD_UI)
  set(CMAKE_AUTOMOC ON)
  find_program(KP_XVFB_RUN xvfb-run)
  function(kp_ui_tests glob library)
    file(GLOB sources CONFIGURE_DEPENDS ${glob})
    foreach(src ${sources})
      get_filename_component(name ${src} NAME_WE)
      set(target ui_${name})
      add_executable(${target} ${src})
      target_link_libraries(${target} PRIVATE ${library} Qt6::Test)
      target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_compile_definitions(${target} PRIVATE KP_SHARED_DATA_DIR="${KP_SHARED_DATA_DIR}"
                                 KP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
                                 KP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
      # Each with settings of its own (tests/ui/run_isolated.sh).
      set(isolated ${CMAKE_CURRENT_SOURCE_DIR}/ui/run_isolated.sh)
      if(KP_XVFB_RUN)
        add_test(NAME ${target} COMMAND ${isolated} ${KP_XVFB_RUN} -a -s "-screen 0 1600x1000x24"
                                        $<TARGET_FILE:${target}>)
      else()
        add_test(NAME ${target} COMMAND ${isolated} $<TARGET_FILE:${target}>)
      endif()
      set_tests_properties(${target} PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 600
                                                SKIP_REGULAR_EXPRESSION "needs the real files of")
    endforeach()
  endfunction()
  kp_ui_tests(${CMAKE_CURRENT_SOURCE_DIR}/ui/test_*.cpp keypose_ui)
  kp_ui_tests(${CMAKE_CURRENT_SOURCE_DIR}/ui/skeleton/test_*.cpp keypose_ui_skeleton)
  kp_ui_tests(${CMAKE_CURRENT_SOURCE_DIR}/ui/review/test_*.cpp keypose_ui_review)
endif()

# The desktop files (.desktop, AppStream metainfo, shared-mime-info) through the freedesktop
# validators, and their installation; skipped (77) when no validator is installed.
add_test(NAME desktop_files
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resources/validate_desktop_files.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR} ${KP_SHARED_DATA_DIR})
set_tests_properties(desktop_files PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
