# libFuzzer target for the table service's chunk handler (see tests/fuzz/nn).
if(SYNCARM_FUZZ)
  add_executable(fuzz_table_chunks fuzz_table_chunks.cpp)
  target_link_libraries(fuzz_table_chunks PRIVATE syncarm_tables syncarm_policy_fixtures
                        syncarm_warnings)
  target_link_options(fuzz_table_chunks PRIVATE -fsanitize=fuzzer)
else()
  add_test(NAME fuzz.tables.chunks
           COMMAND ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzz.sh fuzz_table_chunks
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus 60)
  set_tests_properties(fuzz.tables.chunks PROPERTIES LABELS fuzz TIMEOUT 1500 COST 70)
endif()
