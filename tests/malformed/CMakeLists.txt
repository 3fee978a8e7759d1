# The malformed-file corpus run through the real `keypose` binary (tests/malformed/README.md).
add_executable(malformed_corpus malformed_corpus.cpp cases_files.cpp cases_values.cpp cases_paths.cpp
                                cases_regressions.cpp)
target_compile_definitions(malformed_corpus PRIVATE KP_SHARED_DATA_DIR="${KP_SHARED_DATA_DIR}")
target_link_libraries(malformed_corpus PRIVATE keypose_common)
add_dependencies(malformed_corpus keypose)
add_test(NAME malformed_corpus
         COMMAND malformed_corpus check ${CMAKE_CURRENT_BINARY_DIR}/corpus $<TARGET_FILE:keypose>)
set_tests_properties(malformed_corpus PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77)
