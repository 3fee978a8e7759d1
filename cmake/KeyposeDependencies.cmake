# Every dependency, found through its CMake config or pkg-config; a missing one names the
# Debian package that provides it.
function(kp_require found what package)
  if(NOT ${found})
    message(FATAL_ERROR "${what} not found: install the Debian package '${package}' "
                        "(./run.sh and ./test.sh do this for you).")
  endif()
endfunction()

find_package(PkgConfig QUIET)
kp_require(PKG_CONFIG_FOUND "pkg-config" "pkg-config")
pkg_check_modules(FFTW3F IMPORTED_TARGET fftw3f)
kp_require(FFTW3F_FOUND "FFTW3 (single precision)" "libfftw3-dev")
pkg_check_modules(SNDFILE IMPORTED_TARGET sndfile)
kp_require(SNDFILE_FOUND "libsndfile" "libsndfile1-dev")
find_package(Eigen3 3.3 CONFIG QUIET)
kp_require(Eigen3_FOUND "Eigen3" "libeigen3-dev")
find_package(nlohmann_json 3 CONFIG QUIET)
kp_require(nlohmann_json_FOUND "nlohmann_json" "nlohmann-json3-dev")
find_package(CLI11 2 CONFIG QUIET)
kp_require(CLI11_FOUND "CLI11" "libcli11-dev")
find_package(Threads REQUIRED)

if(KP_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  kp_require(GTest_FOUND "GoogleTest" "libgtest-dev")
endif()
if(KP_BUILD_BENCH)
  find_package(benchmark CONFIG QUIET)
  kp_require(benchmark_FOUND "Google Benchmark" "libbenchmark-dev")
endif()

if(KP_BUILD_UI)
  find_package(Qt6 6.4 QUIET COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Concurrent
                                     Multimedia PrintSupport Svg Test LinguistTools)
  if(NOT Qt6_FOUND)
    message(FATAL_ERROR "Qt6 not found: install the Debian packages 'qt6-base-dev', "
      "'libqt6opengl6-dev', 'qt6-multimedia-dev', 'qt6-tools-dev', 'qt6-l10n-tools' and 'qt6-svg-dev'.")
  endif()
  find_package(QCustomPlotQt6 CONFIG QUIET)
  kp_require(QCustomPlotQt6_FOUND "QCustomPlot for Qt6" "libqcustomplot-dev")
endif()
