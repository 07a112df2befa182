# fsw/io unit tests: the telecommand handler (fsw/io/telecommand.*) on a real
# executive and table service, without a DDS domain (the generated C structs
# of syncarm.h only), and the domain's wait on a real one. The flight
# components are tested in tests/unit/fsw/app.
syncarm_add_gtest(test_fsw_io
  SOURCES test_telecommand_fields.cpp test_telecommand_repeat_and_ping.cpp
          test_telecommand_table_commands.cpp test_telecommand_mode.cpp
          test_telecommand_sources.cpp test_telecommand_multi_client.cpp
  LIBS syncarm_io syncarm_policy_fixtures
  LABELS "unit;threads")
# DdsDomain::wait's spin-then-block on a real loopback domain (one participant).
syncarm_add_gtest(test_fsw_io_dds_wait
  SOURCES test_dds_wait.cpp
  LIBS syncarm_io syncarm_ground syncarm_sil_slot
  LABELS "unit;threads")

# The flight writers' serdata pool on a real Cyclone domain in the process
# (loopback config): Cyclone's own serializer is the reference.
syncarm_add_gtest(test_fsw_io_serdata_pool
  SOURCES test_serdata_pool.cpp
  LIBS syncarm_io syncarm_ground syncarm_sil_slot
  LABELS unit)
