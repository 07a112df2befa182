syncarm_add_gtest(test_fsw_model
  SOURCES test_urdf_loader.cpp test_kinematics.cpp test_dynamics.cpp test_conservation.cpp
          test_target_rotation.cpp test_joint_axis.cpp
  LIBS syncarm_model
  LABELS unit)
# Its own binary: the allocation counter replaces the process's allocator.
syncarm_add_gtest(test_fsw_model_no_allocation
  SOURCES test_no_allocation.cpp
  LIBS syncarm_model syncarm_alloc_counter
  LABELS unit)
