# libFuzzer target for the CANopen codec, master, node and the cannelloni
# decoder (same mechanism as tests/fuzz/nn: built in the `fuzz` preset; other
# builds get a ctest, label fuzz, that builds that preset and runs it 60 s).
if(SYNCARM_FUZZ)
  add_executable(fuzz_canopen_codec fuzz_canopen_codec.cpp)
  target_link_libraries(fuzz_canopen_codec PRIVATE syncarm_canopen_node syncarm_can_loop syncarm_warnings)
  target_link_options(fuzz_canopen_codec PRIVATE -fsanitize=fuzzer)
else()
  add_test(NAME fuzz.canopen.codec
           COMMAND ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzz.sh fuzz_canopen_codec
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus 60)
  set_tests_properties(fuzz.canopen.codec PROPERTIES LABELS fuzz TIMEOUT 1500 COST 70)
endif()
