find_package(tinyxml2 REQUIRED)

add_library(syncarm_model STATIC
  kinematics.cpp crba.cpp rnea.cpp aba.cpp coriolis.cpp momentum.cpp
  target_rotation.cpp urdf_loader.cpp urdf_parse.cpp)
target_link_libraries(syncarm_model PUBLIC syncarm_core Eigen3::Eigen PRIVATE tinyxml2::tinyxml2 syncarm_warnings)
# -O3 in every build type (the trainer's env steps these passes ~10^5 times
# a second): more inlining and unrolling of the fixed-size loops; no flag here
# changes a result (no -ffast-math; -ffp-contract=off project-wide).
target_compile_options(syncarm_model PRIVATE -O3)
# Forward kinematics stores each joint's rotation as scalars and reads it
# back at once: GCC's SLP vectorizer turns those reads into packed loads that
# stall on store forwarding (perf annotate). Without SLP the pass is 0.86x
# the pre-issue-16 time instead of 1.0x (docs/determinism.md § Speed:
# dynamics). Same bits: SLP only packs the same scalar operations.
set_source_files_properties(kinematics.cpp PROPERTIES COMPILE_OPTIONS -fno-tree-slp-vectorize)
