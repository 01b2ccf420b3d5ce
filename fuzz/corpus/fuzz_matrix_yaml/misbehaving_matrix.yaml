# Plugins that crash, abort, hang, throw or return NaN, beside good ones: the run
# must complete with the right status for each and every good result.
# Run with --plugin-dir <build>/test_plugins.
name: misbehaving
scenarios:
  - short_toy.yaml
rates_hz: [50]
truth_rate_hz: 1000
sensors:
  uniform:
    noise: {kind: uniform, bound_rad: 0.01}
seeds: [1, 2]
estimators:
  - plugin: finite_difference
  - plugin: crashes
  - plugin: crashes
    parameters: {abort: 1}
  - plugin: hangs
  - plugin: update_throws
  - plugin: nan_output
  - plugin: kalman
limits:
  timeout_s: 1.5
keep: none
