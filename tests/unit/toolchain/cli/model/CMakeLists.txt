# The model eval tool against an independent NumPy model (Debian python3-numpy).
syncarm_target_runner(model_tool syncarm-model)
syncarm_tests_need(LABELS unit TARGETS syncarm-model)
add_test(NAME model_eval_vs_numpy
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_model_eval.py
                 ${model_tool} ${PROJECT_SOURCE_DIR}/sim/models/servicer.urdf
                 ${CMAKE_CURRENT_SOURCE_DIR}/eval_cases.json ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(model_eval_vs_numpy PROPERTIES LABELS unit)
syncarm_add_gtest(test_model_eval SOURCES test_model_eval.cpp LIBS syncarm_model_eval LABELS unit)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(test_model_eval PRIVATE nlohmann_json::nlohmann_json)
# Bad input to the tool: a clean non-zero exit naming the culprit, never a crash.
set(model_eval_dir ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME model_eval_rejects_branched_urdf
         COMMAND ${model_eval_dir}/expect_failure.sh "link 'base' has two child joints"
                 ${model_tool} eval --urdf ${model_eval_dir}/bad_branch.urdf
                 --cases ${PROJECT_SOURCE_DIR}/sim/models/demo_cases.json --out ${CMAKE_CURRENT_BINARY_DIR}/unused.json)
add_test(NAME model_eval_rejects_missing_urdf
         COMMAND ${model_eval_dir}/expect_failure.sh "cannot open URDF file"
                 ${model_tool} eval --urdf /nonexistent.urdf
                 --cases ${PROJECT_SOURCE_DIR}/sim/models/demo_cases.json --out ${CMAKE_CURRENT_BINARY_DIR}/unused.json)
add_test(NAME model_eval_rejects_bad_case
         COMMAND ${model_eval_dir}/expect_failure.sh "case 'random-0': 'qm' must be an array of 1 numbers"
                 ${model_tool} eval --urdf ${model_eval_dir}/one_link.urdf
                 --cases ${model_eval_dir}/eval_cases.json --out ${CMAKE_CURRENT_BINARY_DIR}/unused.json)
set_tests_properties(model_eval_rejects_branched_urdf model_eval_rejects_missing_urdf
                     model_eval_rejects_bad_case PROPERTIES LABELS unit)
