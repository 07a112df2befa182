# syncarm_flight_config: the flight table loader (fsw/config/flight.cfg). See
# README.md. Header-only use of fsw/gnc (parameter types) and fsw/exec (the
# guidance period bounding the LET deadline).
add_library(syncarm_flight_config STATIC flight_config.cpp)
target_link_libraries(syncarm_flight_config PUBLIC syncarm_core Eigen3::Eigen PRIVATE syncarm_warnings)
