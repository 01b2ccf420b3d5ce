# A logger that samples faster than the robot updates its state: the Jaco2's encoders exactly
# as the default matrix's jaco2_encoder, logged at 1 kHz, where now and then a row repeats the
# previous row's positions bit for bit (the logger read a state the robot had not yet
# refreshed; its own stamp still advances). 6 % of the rows, one at a time, as measured on a
# public Franka Panda log (6.1 % of its rows repeat the previous state exactly; issue 25).
# docs/sensors.md, "Repeated readings".
# `estbench measure SCENARIO --sensor scenarios/sensors/stale_logger_1khz.yaml --rate 1000 ...`
name: stale_logger_1khz
quantization:
  counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]
repeats:
  probability: 0.06         # chance that a run of repeated rows starts at a row
  burst_mean_samples: 1     # mean run length (geometric): one row at a time
rates_hz: [1000]
