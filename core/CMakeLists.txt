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

# In a fuzz build (-DKP_FUZZ=ON) the numerical code goes without libFuzzer's comparison tracing,
# which records the operands of every integer comparison so that the fuzzer can match the magic
# values a reader compares against. Numerical loops compare only counters, and the tracing took
# half of the analysis harnesses' time (tests/fuzz/README.md). Their edges are still counted; the
# readers and parsers named here keep it.
if(KP_FUZZ)
  set(kp_parsers audio/audio_file.cpp motion/asf_amc_reader.cpp motion/bvh_reader.cpp
      motion/c3d_parameters.cpp motion/c3d_reader.cpp motion/file_bytes.cpp
      motion/marker_table_reader.cpp motion/motion_file.cpp analysis/analysis_json.cpp
      analysis/parameters.cpp)
  file(GLOB kp_numerical CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
       audio/*.cpp motion/*.cpp analysis/*.cpp)
  list(REMOVE_ITEM kp_numerical ${kp_parsers})
  set_source_files_properties(${kp_numerical} PROPERTIES COMPILE_OPTIONS
                              -fno-sanitize-coverage=trace-cmp)
endif()

add_library(keypose_core INTERFACE)
target_link_libraries(keypose_core INTERFACE keypose_common keypose_audio keypose_motion
                      keypose_eval keypose_analysis keypose_synth keypose_annotation)
add_library(keypose::core ALIAS keypose_core)
