# The default scenario matrix: the README's main command runs it (scripts/main.sh) and its
# leaderboard is committed under results/default/. Every key and unit:
# docs/running-a-matrix.md.
#
# It reproduces the seed paper -- pick and place and the periodic toy sampled at 50 Hz with
# uniform noise on +-0.026 rad; the Kalman filter with q = 0.01; end-fit and best-fit FOAW with
# the band d = 0.026 rad (band = 0: the sensor's noise bound, which is 0.026 rad for
# paper_uniform) -- and extends it across sampling rates (50 Hz to 10 kHz), to the Jaco2's real
# encoder quantization, to a chirp, a wiping circle and a hand-over, and across tuning: a Kalman q sweep for
# the delay/overshoot trade-off, FOAW window caps and both best-fit band tests.
#
# 5 scenarios x (5 rates x 2 sensors + 6 rate-sensor pairs of the four further sensors, each
# at the rates where it is real) x 10 seeds = 800 cells; 36 estimator configurations of 13
# plugins: 28,800 runs. Then the tuning section below tunes every plugin per rate and sensor on
# seeds the leaderboard never trains on.
name: default                   # the run folder: results/default

scenarios:                      # files, relative to this file's folder
  - pick_and_place.yaml
  - periodic_toy.yaml
  - chirp.yaml
  - wiping_circle.yaml          # two continuous 8 cm circles at table height (10.3 s)
  - handover.yaml               # a 1.6 kg hand-over with 1 s and 1.5 s still periods (15.0 s)

rates_hz: [50, 100, 500, 1000, 10000]   # sampling rates of the position sensor (Hz)
truth_rate_hz: 10000                     # the dense simulated truth every rate samples (Hz)

sensors:
  # The paper's sensor: the Jaco2's +-1.5 deg absolute-position precision at start-up, as
  # uniform noise on +-d, d = 0.026 rad.
  paper_uniform:
    noise: {kind: uniform, bound_rad: 0.026}
  # The Jaco2's joint encoders after indexation: 3,686,400 counts per turn on joints 1-3
  # (KA-75+ actuators) and 2,534,400 on joints 4-6 (KA-58), kinova-ros issue 243; no noise.
  jaco2_encoder:
    quantization:
      counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]
  # Sensors the answer must also hold for (issue 25), each at the rates where it is real, so
  # that every rate has three or four sensors to leave out and the run stays under 30 minutes.
  # A coarse absolute encoder: 13 bits a turn (7.67e-4 rad a count), Gaussian read noise of
  # 1e-4 rad and 0.5 % of samples lost in bursts of 2 on average (a magnetic or low-cost
  # optical encoder on a fieldbus).
  coarse_encoder:
    noise: {kind: gaussian, sigma_rad: 1.0e-4}
    quantization: {counts_per_turn: 8192}
    drops: {probability: 0.005, burst_mean_samples: 2}
    rates_hz: [100, 1000]
  # Gaussian noise of 0.01 rad, no grid: a potentiometer or an absolute sensor at start-up.
  gaussian_noise:
    noise: {kind: gaussian, sigma_rad: 0.01}
    rates_hz: [50, 500]
  # The Jaco2's encoders on a ROS joint_states topic stamped with an error of up to +-1 ms
  # (scenarios/sensors/ros_stamp_1ms.yaml), at the 100 Hz the Kinova driver publishes.
  ros_stamp_1ms:
    quantization:
      counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]
    stamp: {at: sample, error_s: 0.001}
    rates_hz: [100]
  # A logger sampling faster than the robot refreshes its state: the Jaco2's encoders at 1 kHz,
  # 6 % of the rows repeating the previous row exactly (as a public Franka Panda log does;
  # scenarios/sensors/stale_logger_1khz.yaml, docs/sensors.md "Repeated readings").
  stale_logger_1khz:
    quantization:
      counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]
    repeats: {probability: 0.06, burst_mean_samples: 1}
    rates_hz: [1000]

seeds: {count: 10, first: 1}    # seeds of the sensor's noise; 10 give the intervals meaning

estimators:
  - plugin: finite_difference
  # The paper's filter is q = 0.01 (per-step Q = diag(0, 0, q)); the sweep shows how q trades
  # delay against overshoot and the width of the 3-sigma bounds.
  - plugin: kalman
    parameters:
      q: [0.0001, 0.001, 0.01, 0.1, 1, 10, 100]   # (rad/s^2)^2 per step
  # The paper's FOAWs: band d = the sensor's noise bound (0.026 rad for paper_uniform); window
  # caps of 16 samples (the plugins' default) and 64.
  - plugin: foaw_endfit
    parameters:
      window_max: [16, 64]      # samples
  # Best-fit FOAW with both readings of the band test: 0 = the least-squares line over the
  # window (Kikuuwe, iCub), 1 = the line through y_k with the least-squares slope (Sinclair).
  - plugin: foaw_bestfit
    parameters:
      band_test: [0, 1]
  # The Kalman family beside the paper's filter (docs/estimators.md): constant velocity
  # (2 states) and constant jerk (4 states), the adaptive bank (no tuning knob), and the RTS
  # smoother of the 3-state model at three of the filter's q (non-causal, ranked apart).
  - plugin: kalman_cv
    parameters:
      q: [0.000001, 0.001, 1]        # (rad/s)^2 per step
  - plugin: kalman_cj
    parameters:
      q: [0.01, 1, 100]              # (rad/s^3)^2 per step
  - plugin: kalman_adaptive
  - plugin: kalman_rts
    parameters:
      order: [3]
      q: [0.0001, 0.01, 1]           # (rad/s^2)^2 per step, as kalman's
  # The field's causal estimators, each knob in physical units, three values a decade or more
  # apart (the tuning below finds each one's best per rate and sensor).
  - plugin: savitzky_golay
    parameters:
      window_s: [0.1, 0.4, 1.6]      # s, order 2
  - plugin: alpha_beta_gamma
    parameters:
      q_c: [0.05, 0.5, 5]            # (rad/s^3)^2/Hz
  - plugin: butterworth_difference
    parameters:
      cutoff_hz: [1, 3, 10]          # Hz
  - plugin: levant_differentiator
    parameters:
      lipschitz_bound: [3, 30, 300]  # rad/s^3
  # End-fit FOAW with its window capped in seconds (20 ms at every rate) instead of samples.
  - plugin: foaw_endfit
    parameters:
      window_max_s: [0.02]           # s
  # The centred Savitzky-Golay smoother (non-causal, ranked apart): O(window) per sample, so
  # one window (100 ms, order 2).
  - plugin: savitzky_golay_centred
    parameters:
      window_s: [0.1]                # s
      order: [2]

scoring:
  warmup_s: 0.5                 # estimates before 0.5 s are not scored (plus each plugin's own warm-up)
  delay_search_min_s: -0.05     # delay tau* searched in [-0.05, 0.5] s
  delay_search_max_s: 0.5

limits:
  timeout_s: 120                # per run

# Raw estimates and truth kept for the time plots (the paper's Figures 5-7): every scenario
# and sensor at 50 Hz and 1 kHz, seed 1, the first 2.5 s.
keep:
  rates_hz: [50, 1000]
  seeds: [1]
  window_s: [0, 2.5]

# `estbench tune` (docs/tuning.md): every estimator above tuned per rate and sensor on training
# seeds 101-102 (never scored), with the same budget of evaluations for each (16 of the shared
# global DIRECT phase + 8 of each objective's local BOBYQA refinement; a choice at an end of its
# range widens that end and searches again, at most twice), minimizing the geometric mean over
# the training scenarios of each one's velocity RMSE (scale-free: the fast motions do not decide
# for the slow ones). The choices are scored on the 10 seeds of the leaderboard, tuned on all
# scenarios, on the scored one itself, and on the other four (leave-one-scenario-out); each
# cell is also scored with the tuned_all parameters of every other sensor at its rate and of
# its neighbouring rates (leave-one-sensor-out, leave-one-rate-out). Plugins that declare ABI
# 1.1 tuning ranges are searched over those; the ranges below are for the plugins that declare
# none.
tuning:
  training_seeds: [101, 102]
  held_out_seeds: {count: 10, first: 1}
  objective: vel_rmse           # per scenario: mean over training seeds x joints
  across_scenarios: geometric   # then the geometric mean over the training scenarios
  budget: {global_evaluations: 16, local_evaluations: 8}
  widen_bounds: 2
  leave_one_scenario_out: true
  leave_one_sensor_out: true
  leave_one_rate_out: true
  estimators:
    # The centred smoother costs O(window) per sample (about 1 us per joint-sample for 0.1 s
    # at 10 kHz): its window is held at 0.1 s, order 2, and it is scored, not searched.
    savitzky_golay_centred:
      fixed: {window_s: 0.1, order: 2}
    foaw_endfit:
      search: {window_max: {low: 2, high: 64, scale: integer}} # samples
    foaw_bestfit:
      search: {window_max: {low: 2, high: 16, scale: integer}} # samples; O(window) per sample
