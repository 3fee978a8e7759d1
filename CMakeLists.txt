cmake_minimum_required(VERSION 3.25)
project(KeyposeStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(KP_WERROR "Treat warnings as errors (CI)" OFF)
option(KP_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(KP_BUILD_UI "Build the Qt user interface" ON)
option(KP_BUILD_TESTS "Build the tests" ON)
option(KP_BUILD_BENCH "Build the benchmarks" ON)
option(KP_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; see tests/fuzz/README.md)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(KP_WERROR)
  # GCC 12's flow-based warnings give false positives inside libstdc++ at -O3 (GCC bugs 105329,
  # 105651): they stay warnings, everything else is an error.
  add_compile_options(-Werror -Wno-error=restrict -Wno-error=stringop-overflow
                      -Wno-error=array-bounds -Wno-error=stringop-overread)
endif()
if(KP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(KP_FUZZ)
  # Everything instrumented for coverage and checked by ASan and UBSan; only the fuzz_* binaries
  # link libFuzzer's main (tests/fuzz/CMakeLists.txt). scripts/fuzz.sh configures this build.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KP_FUZZ needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# Where the real test data lives: ../shared/data from the project's root.
set(KP_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Real capture and audio files for tests")
get_filename_component(KP_SHARED_DATA_DIR "${KP_SHARED_DATA_DIR}" ABSOLUTE)

include(cmake/KeyposeDependencies.cmake)

add_subdirectory(core)
if(KP_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(resources)
if(KP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KP_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Formatting check: `cmake --build build --target check-format`.
find_program(KP_CLANG_FORMAT NAMES clang-format clang-format-14)
if(KP_CLANG_FORMAT)
  file(GLOB_RECURSE KP_FORMAT_FILES CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/core/*.cpp ${CMAKE_SOURCE_DIR}/core/*.h
       ${CMAKE_SOURCE_DIR}/ui/*.cpp ${CMAKE_SOURCE_DIR}/ui/*.h
       ${CMAKE_SOURCE_DIR}/app/*.cpp ${CMAKE_SOURCE_DIR}/app/*.h
       ${CMAKE_SOURCE_DIR}/tests/*.cpp ${CMAKE_SOURCE_DIR}/tests/*.h
       ${CMAKE_SOURCE_DIR}/bench/*.cpp ${CMAKE_SOURCE_DIR}/bench/*.h)
  add_custom_target(check-format
    COMMAND ${KP_CLANG_FORMAT} --dry-run --Werror ${KP_FORMAT_FILES}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    COMMENT "Checking formatting with clang-format")
  add_custom_target(format
    COMMAND ${KP_CLANG_FORMAT} -i ${KP_FORMAT_FILES}
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    COMMENT "Formatting sources with clang-format")
endif()
