# Benchmarks: speed targets live here, never in timed tests. Each bench_*.cpp is one executable;
# run them with `./build/bin/bench_NAME` (see bench/README.md for the figures and commands).
file(GLOB KP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${KP_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE keypose_core keypose_cli benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE KP_SHARED_DATA_DIR="${KP_SHARED_DATA_DIR}")
endforeach()
