find_package(nlohmann_json 3 REQUIRED)
add_library(syncarm_sim_config STATIC scenario_config.cpp)
# Gains, limits and thresholds come from the flight table (fsw/config).
target_link_libraries(syncarm_sim_config PUBLIC syncarm_core Eigen3::Eigen
                      PRIVATE syncarm_flight_config nlohmann_json::nlohmann_json syncarm_warnings)
