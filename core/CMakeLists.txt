# keypose_core: the analysis library. No Qt anywhere below this folder.
# Each sub-folder is its own small library, so that a module builds and tests alone; a module
# links only to the modules it names (docs/architecture.md: each layer depends only on those above it).
function(kp_core_module name)
  cmake_parse_arguments(M "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(keypose_${name} STATIC ${sources})
    target_include_directories(keypose_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(keypose_${name} PUBLIC ${M_DEPS})
    set_target_properties(keypose_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(keypose_${name} INTERFACE)
    target_include_directories(keypose_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(keypose_${name} INTERFACE ${M_DEPS})
  endif()
  add_library(keypose::${name} ALIAS keypose_${name})
endfunction()

configure_file(common/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/common/version.h @ONLY)

kp_core_module(common DEPS Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(keypose_common INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)
kp_core_module(audio DEPS keypose_common PkgConfig::FFTW3F PkgConfig::SNDFILE)
kp_core_module(motion DEPS keypose_common)
kp_core_module(eval DEPS keypose_common)
kp_core_module(analysis DEPS keypose_audio keypose_motion keypose_eval)
kp_core_module(synth DEPS keypose_analysis)
kp_core_module(annotation DEPS keypose_analysis PkgConfig::EXPAT PkgConfig::CAIRO
               PkgConfig::PANGOCAIRO)

# In a fuzz build (-DKP_FUZZ=ON) the numerical stages named here go without libFuzzer's
# comparison tracing, which records the operands of every integer comparison so that the fuzzer
# can match the magic values and names a reader compares against. Numerical loops compare only
# counters, and the tracing took half of the analysis harnesses' time (tests/fuzz/README.md).
# Their edges are still counted. Everything not named (every reader, parser and name matcher, and
# any new file) keeps it.
if(KP_FUZZ)
  set(kp_numerical
      audio/attack_refinement.cpp audio/audio_analysis.cpp audio/beat_period_refinement.cpp
      audio/beat_tracker.cpp audio/low_band.cpp audio/meter.cpp audio/metrical_guard.cpp
      audio/onset_function.cpp audio/sample_source.cpp audio/spectrogram.cpp
      audio/tempo_estimator.cpp
      motion/body_frame.cpp motion/butterworth.cpp motion/centre_of_mass.cpp
      motion/gap_filling.cpp motion/landmark_tracks.cpp motion/motion_processing.cpp
      motion/packed_points.cpp motion/rule_inputs.cpp
      analysis/body_dips.cpp analysis/body_pulses.cpp analysis/key_pose_rules.cpp
      analysis/motion_rhythm.cpp analysis/motion_tempo.cpp analysis/offset_estimation.cpp
      analysis/part_candidates.cpp analysis/performance_comparison.cpp analysis/pipeline.cpp
      analysis/primitive_classes.cpp analysis/tempo_guard.cpp)
  foreach(f ${kp_numerical})
    if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
      message(FATAL_ERROR "core/CMakeLists.txt names ${f}, which does not exist")
    endif()
  endforeach()
  set_source_files_properties(${kp_numerical} PROPERTIES COMPILE_OPTIONS
                              -fno-sanitize-coverage=trace-cmp)
endif()

add_library(keypose_core INTERFACE)
target_link_libraries(keypose_core INTERFACE keypose_common keypose_audio keypose_motion
                      keypose_eval keypose_analysis keypose_synth keypose_annotation)
add_library(keypose::core ALIAS keypose_core)
