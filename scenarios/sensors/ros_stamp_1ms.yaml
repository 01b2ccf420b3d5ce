# A ROS-like joint_states sensor: the Jaco2's encoders exactly as the default matrix's
# jaco2_encoder (add `rounding: truncate` under quantization for an incremental encoder's
# counts), each message stamped with an error of up to +-1 ms (the driver's clock and the
# moment it takes the stamp), published at 50, 100 or 1000 Hz. docs/sensors.md, "Stamps".
# `estbench measure SCENARIO --sensor scenarios/sensors/ros_stamp_1ms.yaml --rate 1000 ...`
name: ros_stamp_1ms
quantization:
  counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]
stamp:
  at: sample
  error_s: 0.001       # s: stamp = sampling instant + uniform(-1 ms, 1 ms)
rates_hz: [50, 100, 1000]
