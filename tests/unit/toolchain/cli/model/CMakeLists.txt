# The model eval tool against an independent NumPy model (Debian python3-numpy).
add_test(NAME model_eval_vs_numpy
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_model_eval.py
                 $<TARGET_FILE:syncarm-model> ${PROJECT_SOURCE_DIR}/sim/models/servicer.urdf
                 ${CMAKE_CURRENT_SOURCE_DIR}/eval_cases.json ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(model_eval_vs_numpy PROPERTIES LABELS unit)
syncarm_add_gtest(test_model_eval SOURCES test_model_eval.cpp LIBS syncarm_model_eval LABELS unit)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(test_model_eval PRIVATE nlohmann_json::nlohmann_json)
