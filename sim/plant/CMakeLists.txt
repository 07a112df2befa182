# syncarm_plant: RK4 of the robot (ABA) and the target (Eq. 3) at the control period.
add_library(syncarm_plant STATIC plant.cpp)
target_link_libraries(syncarm_plant PUBLIC syncarm_model syncarm_core Eigen3::Eigen PRIVATE syncarm_warnings)
