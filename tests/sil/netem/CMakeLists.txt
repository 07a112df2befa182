# The SIL on a faulty network (issue 15): tc netem on the loopback of a
# network namespace, inside the vcan guest (this host's kernel has no netem).
# See README.md. The binary is not discovered into a label: its tests only
# make sense inside the guest, driven by guest_netem.sh.
add_executable(test_sil_netem test_sil_netem.cpp test_netem_compare.cpp netem_record.cpp)
target_link_libraries(test_sil_netem PRIVATE syncarm_sil_fixture GTest::gtest GTest::gtest_main
                      syncarm_warnings)

syncarm_tests_need(LABELS netem TARGETS test_sil_netem)
set(_netem_run ${PROJECT_SOURCE_DIR}/tests/sil/vcan/run_vcan.sh --cache ${CMAKE_BINARY_DIR}/vcan --timeout 560)
set(_netem_guest ${CMAKE_CURRENT_SOURCE_DIR}/guest_netem.sh $<TARGET_FILE:test_sil_netem>)
# Lockstep over DDS and over CAN-over-UDP (netem on the DDS legs), and
# free-running, under each condition; and the blackout (default run).
add_test(NAME netem.sil
         COMMAND ${_netem_run} --out ${CMAKE_CURRENT_BINARY_DIR}/sil -- ${_netem_guest} "dds can free blackout" 20)
set_tests_properties(netem.sil PROPERTIES LABELS netem TIMEOUT 600 COST 160
                     RESOURCE_LOCK vcan_kernel_cache)
# Lockstep over CAN-over-UDP with netem on the tunnel too (tunnel): minutes
# (a lost frame in the tunnel stalls a tick for the 2 s TPDO wait, or
# aborts the episode after the sim's 20 s), so opt-in (label slow), 10 agent steps.
add_test(NAME netem.can
         COMMAND ${_netem_run} --out ${CMAKE_CURRENT_BINARY_DIR}/can -- ${_netem_guest} "tunnel" 10)
set_tests_properties(netem.can PROPERTIES LABELS "netem;slow" TIMEOUT 600 RESOURCE_LOCK vcan_kernel_cache)
