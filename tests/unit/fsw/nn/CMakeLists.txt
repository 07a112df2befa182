# Fixtures shared by the nn, tables, fuzz and bench targets.
add_library(syncarm_policy_fixtures STATIC policy_fixtures.cpp)
target_link_libraries(syncarm_policy_fixtures PUBLIC syncarm_image_writer PRIVATE syncarm_warnings)
target_compile_definitions(syncarm_policy_fixtures
                           PRIVATE SYNCARM_TEST_KEYS_DIR="${PROJECT_SOURCE_DIR}/tests/data/keys")

syncarm_add_gtest(test_nn_crc32c SOURCES test_crc32c.cpp LIBS syncarm_nn LABELS unit)
syncarm_add_gtest(test_nn_policy_image SOURCES test_policy_image.cpp
                  LIBS syncarm_policy_fixtures LABELS unit)
syncarm_add_gtest(test_nn_image_corruption SOURCES test_image_corruption.cpp
                  LIBS syncarm_policy_fixtures LABELS unit)
# Bad values in a well-signed image: refused at verify and at commit (event).
syncarm_add_gtest(test_nn_image_values SOURCES test_image_values.cpp
                  LIBS syncarm_tables syncarm_policy_fixtures LABELS unit)
target_compile_definitions(test_nn_image_values PRIVATE
  SYNCARM_IMAGES_DIR="${PROJECT_SOURCE_DIR}/policy/images")
syncarm_add_gtest(test_nn_mlp SOURCES test_mlp.cpp
                  LIBS syncarm_policy_fixtures syncarm_alloc_counter LABELS unit)
syncarm_add_gtest(test_nn_key_file SOURCES test_key_file.cpp
                  LIBS syncarm_nn syncarm_image_writer syncarm_alloc_counter LABELS unit)

# The ground tool end to end (keygen, pack, sign, inspect, verify, rejects).
add_test(NAME cli.image.roundtrip
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_image_test.sh $<TARGET_FILE:syncarm-image>)
set_tests_properties(cli.image.roundtrip PROPERTIES LABELS unit)

syncarm_add_gtest(test_nn_mlp_torch SOURCES test_mlp_torch.cpp
                  LIBS syncarm_policy_fixtures LABELS unit)
target_compile_definitions(test_nn_mlp_torch PRIVATE
  SYNCARM_TORCH_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/torch_reference.py")
