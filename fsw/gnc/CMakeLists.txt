# syncarm_gnc: control (Eq. 8), guidance support (observation, reward,
# success, singularity), the closed-loop step, the DLS baseline and the
# network as a guidance law, the clearance monitor and the run-time
# assurance guard over a law. Pure maths (STYLE §2).
add_library(syncarm_gnc STATIC
  base_trajectory.cpp
  joint_rate_integrator.cpp
  saturation.cpp
  controller.cpp
  ee_state.cpp
  observation.cpp
  reward.cpp
  success_monitor.cpp
  episode_scorer.cpp
  singularity.cpp
  dls_guidance.cpp
  closed_loop.cpp
  policy_guidance.cpp
  distance.cpp
  clearance.cpp
  rta_envelope.cpp
  rta_guidance.cpp)
target_link_libraries(syncarm_gnc PUBLIC syncarm_model syncarm_nn syncarm_core Eigen3::Eigen
                                  PRIVATE syncarm_warnings)
