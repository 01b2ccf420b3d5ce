# A tiny matrix for the runner tests: 1 scenario x 2 rates x 2 sensors x 2 seeds = 8 cells,
# 4 estimator configurations: 32 runs.
name: tiny
scenarios:
  - short_toy.yaml
rates_hz: [50, 250]
truth_rate_hz: 1000
sensors:
  uniform:
    noise: {kind: uniform, bound_rad: 0.01}
  encoder:
    quantization: {counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]}
seeds: {count: 2, first: 1}
estimators:
  - plugin: finite_difference
  - plugin: kalman
    parameters:
      q: [0.01, 1]
  - plugin: foaw_endfit
scoring:
  warmup_s: 0.1
  delay_search_min_s: -0.02
  delay_search_max_s: 0.1
limits:
  timeout_s: 30
keep:
  rates_hz: [50]
  seeds: [1]
  window_s: [0, 0.6]
