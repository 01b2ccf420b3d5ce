# Reference trajectories: analytic profiles with exact answers.
foreach(unit minimum_jerk joint_segment_trajectory segment_timing phase_law oscillation_trajectory
             trajectory_scan smooth_time_law cartesian_curve move_limit_check joint_path_trajectory
             chained_trajectory)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES estbench_trajectory)
endforeach()
