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
syncarm_target_runner(image_tool syncarm-image)
add_test(NAME cli.image.roundtrip COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_image_test.sh ${image_tool})
set_tests_properties(cli.image.roundtrip PROPERTIES LABELS unit)
syncarm_tests_need(LABELS unit TARGETS syncarm-image)

syncarm_add_gtest(test_nn_mlp_torch SOURCES test_mlp_torch.cpp
                  LIBS syncarm_policy_fixtures LABELS "unit;threads")
target_compile_definitions(test_nn_mlp_torch PRIVATE
  SYNCARM_TORCH_REFERENCE="${CMAKE_CURRENT_SOURCE_DIR}/torch_reference.py")

# Same bits on every CPU (docs/determinism.md, "NN engine bits"): the engine
# against a scalar float reference and golden hashes, on any CPU (also run
# under qemu-x86_64 -cpu Nehalem/Haswell and qemu-aarch64).
add_library(syncarm_mlp_bits_cases STATIC mlp_bits_cases.cpp)
target_link_libraries(syncarm_mlp_bits_cases PUBLIC syncarm_policy_fixtures
                      PRIVATE syncarm_warnings)
syncarm_add_gtest(test_nn_mlp_bits SOURCES test_mlp_bits.cpp
                  LIBS syncarm_mlp_bits_cases LABELS unit)
target_compile_options(test_nn_mlp_bits PRIVATE -ffp-contract=off)  # the reference's order
# x86-64: the test's own copies of the kernel, one per ISA level, and one with
# the old flags (fused), each checked against the same goldens on this host.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(_copies "forwardX8664 x86-64 off" "forwardV3 x86-64-v3 off" "forwardV4 x86-64-v4 off"
              "forwardV3Fused x86-64-v3 fast")
  set(_objs)
  foreach(_copy IN LISTS _copies)
    separate_arguments(_c UNIX_COMMAND "${_copy}")
    list(GET _c 0 _name)
    list(GET _c 1 _march)
    list(GET _c 2 _contract)
    add_library(nn_isa_${_name} OBJECT mlp_isa_copy.cpp)
    target_link_libraries(nn_isa_${_name} PRIVATE syncarm_nn syncarm_warnings)
    target_compile_definitions(nn_isa_${_name} PRIVATE SYNCARM_COPY_NAME=${_name})
    # The flags of fsw/nn/forward.cpp, but this -march and this contraction.
    target_compile_options(nn_isa_${_name} PRIVATE -O3 -fno-trapping-math -march=${_march}
                                                   -ffp-contract=${_contract})
    list(APPEND _objs $<TARGET_OBJECTS:nn_isa_${_name}>)
  endforeach()
  syncarm_add_gtest(test_nn_mlp_bits_isa SOURCES test_mlp_bits_isa.cpp ${_objs}
                    LIBS syncarm_mlp_bits_cases LABELS unit)
endif()
