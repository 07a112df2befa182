syncarm_add_gtest(test_fsw_config SOURCES test_flight_config.cpp
                  LIBS syncarm_flight_config syncarm_gnc syncarm_alloc_counter LABELS unit)
