add_library(syncarm_core INTERFACE)
target_include_directories(syncarm_core INTERFACE ${PROJECT_SOURCE_DIR})
