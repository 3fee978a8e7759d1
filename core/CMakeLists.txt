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

add_library(keypose_core INTERFACE)
target_link_libraries(keypose_core INTERFACE keypose_common keypose_audio keypose_motion
                      keypose_eval keypose_analysis keypose_synth keypose_annotation)
add_library(keypose::core ALIAS keypose_core)
