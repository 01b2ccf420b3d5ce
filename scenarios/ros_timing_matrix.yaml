# ROS-like timing (issue 11, item 3): the Jaco2's encoder as the default matrix has it, beside
# the same encoder stamped with a +-1 ms error (ros_stamp_1ms, which declares the rates it is
# published at: 500 Hz is skipped with a note, not an error), and the paper's noisy sensor
# beside a subscriber that stamps on receipt. docs/sensors.md, "Stamps"; figures in
# docs/metrics.md. Run: build/bin/estbench run scenarios/ros_timing_matrix.yaml
name: ros_timing

scenarios:
  - pick_and_place.yaml

rates_hz: [50, 100, 500, 1000]
truth_rate_hz: 10000

sensors:
  jaco2_encoder:
    quantization:
      counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]
  ros_stamp_1ms:                 # scenarios/sensors/ros_stamp_1ms.yaml
    quantization:
      counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]
    stamp: {at: sample, error_s: 0.001}
    rates_hz: [50, 100, 1000]
  paper_uniform:
    noise: {kind: uniform, bound_rad: 0.026}
  paper_ros_receipt:             # stamped by the subscriber: 0.5-1 ms late, now and then bunched
    noise: {kind: uniform, bound_rad: 0.026}
    jitter_fraction_of_period: 0.05
    stamp: {at: receipt, delay_s: 0.0005, delay_spread_s: 0.0005,
            bunching: {probability: 0.01, mean_messages: 3}}

seeds: {count: 5, first: 1}

estimators:
  - plugin: finite_difference
  - plugin: kalman
    parameters:
      q: [0.01, 1]               # (rad/s^2)^2 per step
  - plugin: kalman_adaptive

scoring:
  warmup_s: 0.5
  delay_search_min_s: -0.05
  delay_search_max_s: 0.5

keep: none
