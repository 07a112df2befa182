syncarm_add_gtest(test_fsw_model
  SOURCES test_urdf_loader.cpp test_urdf_collision.cpp test_kinematics.cpp test_dynamics.cpp test_conservation.cpp
          test_target_rotation.cpp test_joint_axis.cpp test_rotation.cpp
  LIBS syncarm_model
  LABELS unit)
# GCC 12 warns that Eigen's scalar code (EIGEN_DONT_VECTORIZE, every
# architecture) may read a dynamic-size object (capacity 18) before it is
# written, e.g. in maxCoeff: a false positive inside Eigen.
set_property(SOURCE test_dynamics.cpp APPEND PROPERTY COMPILE_OPTIONS -Wno-maybe-uninitialized)
# Its own binary: the allocation counter replaces the process's allocator.
syncarm_add_gtest(test_fsw_model_no_allocation
  SOURCES test_no_allocation.cpp
  LIBS syncarm_model syncarm_alloc_counter
  LABELS unit)
