find_package(tinyxml2 REQUIRED)

add_library(syncarm_model STATIC
  kinematics.cpp crba.cpp rnea.cpp aba.cpp coriolis.cpp momentum.cpp
  target_rotation.cpp urdf_loader.cpp)
target_link_libraries(syncarm_model PUBLIC syncarm_core Eigen3::Eigen PRIVATE tinyxml2::tinyxml2 syncarm_warnings)
# -O3 in every build type (the trainer's env steps these passes ~10^5 times
# a second): more inlining and unrolling of the fixed-size loops; no flag here
# changes a result (no -ffast-math; -ffp-contract=off project-wide).
target_compile_options(syncarm_model PRIVATE -O3)
