syncarm_add_gtest(test_tables_service SOURCES test_table_service.cpp
                  LIBS syncarm_tables syncarm_policy_fixtures syncarm_alloc_counter LABELS unit)
syncarm_add_gtest(test_tables_rejects SOURCES test_table_rejects.cpp
                  LIBS syncarm_tables syncarm_policy_fixtures LABELS unit)
syncarm_add_gtest(test_tables_image_store SOURCES test_image_store.cpp
                  LIBS syncarm_tables LABELS unit)
# Processes that die (issue 15): a saver SIGKILLed at random instants.
syncarm_add_gtest(test_tables_image_store_kill SOURCES test_image_store_kill.cpp
                  LIBS syncarm_tables LABELS "unit;threads")
