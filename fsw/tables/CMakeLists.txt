# fsw/tables: the policy-image table service (upload, commit, swap, rollback,
# persistence, boot).
add_library(syncarm_tables STATIC table_service.cpp table_status.cpp image_store.cpp)
target_link_libraries(syncarm_tables PUBLIC syncarm_nn PRIVATE syncarm_warnings)
