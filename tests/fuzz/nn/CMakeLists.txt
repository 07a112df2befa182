# libFuzzer target for the policy-image parser. Built only in the `fuzz`
# preset (clang, -fsanitize=fuzzer,address,undefined); every other build gets
# a ctest (label fuzz) that builds that preset and runs the target for 60 s.
if(SYNCARM_FUZZ)
  add_executable(fuzz_policy_image fuzz_policy_image.cpp)
  target_link_libraries(fuzz_policy_image PRIVATE syncarm_nn syncarm_policy_fixtures syncarm_warnings)
  target_link_options(fuzz_policy_image PRIVATE -fsanitize=fuzzer)
else()
  add_test(NAME fuzz.nn.policy_image
           COMMAND ${PROJECT_SOURCE_DIR}/tests/fuzz/run_fuzz.sh fuzz_policy_image
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus 60)
  set_tests_properties(fuzz.nn.policy_image PROPERTIES LABELS fuzz TIMEOUT 1500 COST 70)
endif()
