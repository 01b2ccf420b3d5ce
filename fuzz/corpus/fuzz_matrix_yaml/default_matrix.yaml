# The default scenario matrix: the README's main command runs it (scripts/main.sh) and its
# leaderboard is committed under results/default/. Every key and unit:
# docs/running-a-matrix.md.
#
# It reproduces the seed paper -- pick and place and the periodic toy sampled at 50 Hz with
# uniform noise on +-0.026 rad; the Kalman filter with q = 0.01; end-fit and best-fit FOAW with
# the band d = 0.026 rad (band = 0: the sensor's noise bound, which is 0.026 rad for
# paper_uniform) -- and extends it across sampling rates (50 Hz to 10 kHz), to the Jaco2's real
# encoder quantization, to a third scenario (a chirp), and across tuning: a Kalman q sweep for
# the delay/overshoot trade-off, FOAW window caps and both best-fit band tests.
#
# 3 scenarios x 5 rates x 2 sensors x 10 seeds = 300 cells; 12 estimator configurations:
# 3600 runs, every one of them at every rate with every seed.
name: default                   # the run folder: results/default

scenarios:                      # files, relative to this file's folder
  - pick_and_place.yaml
  - periodic_toy.yaml
  - chirp.yaml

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
