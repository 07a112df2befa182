# Real vcan in CI: SocketCAN tests inside a QEMU guest running Debian's kernel
# (this host's kernel has no CAN). See README.md. The test binary is not
# discovered into the unit label: its tests need vcan0 and skip without it.
find_package(GTest REQUIRED)
add_executable(test_hil_socketcan test_socketcan.cpp)
target_link_libraries(test_hil_socketcan PRIVATE syncarm_canopen syncarm_drives syncarm_candump_log GTest::gtest
                      GTest::gtest_main syncarm_warnings)
target_compile_definitions(test_hil_socketcan PRIVATE
  SYNCARM_CANOPEN_DATA="${PROJECT_SOURCE_DIR}/tests/unit/fsw/canopen/data")

set(_vcan_run ${CMAKE_CURRENT_SOURCE_DIR}/run_vcan.sh)
set(_vcan_cache ${CMAKE_BINARY_DIR}/vcan)
# Each test boots one guest (wrapped in timeout by run_vcan.sh).
add_test(NAME vcan.socketcan
         COMMAND ${_vcan_run} --cache ${_vcan_cache} --out ${CMAKE_CURRENT_BINARY_DIR}/socketcan
                 -- ${CMAKE_CURRENT_SOURCE_DIR}/guest_socketcan.sh $<TARGET_FILE:test_hil_socketcan>)
add_test(NAME vcan.candump
         COMMAND ${_vcan_run} --cache ${_vcan_cache} --out ${CMAKE_CURRENT_BINARY_DIR}/candump
                 -- ${CMAKE_CURRENT_SOURCE_DIR}/guest_candump.sh $<TARGET_FILE:test_hil_socketcan>)
set_tests_properties(vcan.socketcan vcan.candump PROPERTIES LABELS vcan TIMEOUT 600 COST 40
                     RESOURCE_LOCK vcan_kernel_cache)
# One SIL episode over vcan0 and over CAN-over-UDP inside the guest
# (tests/sil/can/test_sil_vcan.cpp), the vcan0 run recorded with candump.
add_test(NAME vcan.sil
         COMMAND ${_vcan_run} --cache ${_vcan_cache} --timeout 540 --out ${CMAKE_CURRENT_BINARY_DIR}/sil
                 -- ${CMAKE_CURRENT_SOURCE_DIR}/guest_sil.sh $<TARGET_FILE:test_sil_vcan>)
set_tests_properties(vcan.sil PROPERTIES LABELS vcan TIMEOUT 600 COST 30
                     RESOURCE_LOCK vcan_kernel_cache)
syncarm_tests_need(LABELS vcan TARGETS test_hil_socketcan test_sil_vcan)
# The accelerator choice (vcan_accel.sh), asserted from the harness's stderr
# by check_accel.sh: a failed KVM probe runs the guest under TCG; a guest that
# KVM fails (forced "ok" probe; here QEMU cannot start KVM) is rerun under TCG;
# no override gives the line this host calls for; bad settings exit 125 (no boot);
# a stand-in KVM (fake_kvm/) walks the probe, its cache and the KVM-error watch.
foreach(_case probe-fail kvm-error auto args fake-kvm)
  add_test(NAME vcan.accel.${_case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_accel.sh ${_case} ${_vcan_cache}
                   ${CMAKE_CURRENT_BINARY_DIR}/accel)
endforeach()
set_tests_properties(vcan.accel.probe-fail vcan.accel.kvm-error vcan.accel.auto vcan.accel.args
                     vcan.accel.fake-kvm
                     PROPERTIES LABELS vcan TIMEOUT 600 COST 30 RESOURCE_LOCK vcan_kernel_cache)
