syncarm_add_gtest(test_fsw_config SOURCES test_flight_config.cpp
                  LIBS syncarm_flight_config syncarm_gnc syncarm_alloc_counter LABELS unit)
# Every numeric key x {nan, inf, -inf, beyond its bound, zero} (docs/icd/inputs.md).
syncarm_add_gtest(test_fsw_config_values SOURCES test_flight_config_values.cpp
                  LIBS syncarm_flight_config LABELS unit)
# The README's key and status tables are the rows; the shipped table holds the rows' defaults.
syncarm_add_gtest(test_fsw_config_doc SOURCES test_flight_table_doc.cpp
                  LIBS syncarm_flight_config syncarm_gnc LABELS unit)
