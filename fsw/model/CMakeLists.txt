find_package(tinyxml2 REQUIRED)

add_library(syncarm_model STATIC
  kinematics.cpp crba.cpp rnea.cpp aba.cpp coriolis.cpp momentum.cpp
  target_rotation.cpp urdf_loader.cpp)
target_link_libraries(syncarm_model PUBLIC syncarm_core Eigen3::Eigen PRIVATE tinyxml2::tinyxml2 syncarm_warnings)
