# Fast reversals: joints 1 to 3 swing +-4 deg and joints 4 to 6 +-5 deg about Home, reversing
# every 0.44 s at up to 95 % of their speed limits and up to 300 deg/s^2 (Kinova staff's guess
# at the actuators' firmware acceleration limit, kinova-ros issue 380). It stresses what the
# smooth scenarios do not: many velocity zero-crossings at high jerk, where a long averaging
# window or a slow filter overshoots and lags. Every key and unit: docs/scenarios.md.
#
# The two turning points are written once (YAML anchors &out / &back) and repeated (*out,
# *back); errors in them are reported at the line that defines them.
name: fast_reversals
description: >
  Back and forth about Home, +-4 deg (joints 1-3) and +-5 deg (joints 4-6), a reversal every
  0.44 s at up to 95 % of the speed limits.

robot:
  urdf: robots/jaco2/j2n6s300.urdf                # path, relative to this file
  side_file: robots/jaco2/j2n6s300_actuators.yaml

simulation:
  accuracy: 1.0e-8   # relative integrator accuracy (unitless)
  friction: true
  gravity: true

trajectory:
  type: waypoints
  speed_limit_fraction: 0.95        # computed moves peak at 95 % of the speed limit
  acceleration_limit_deg_s2: 300    # and below 300 deg/s^2
  start: {named: home}
  start_dwell_s: 0.3                # s
  waypoints:
    # Home + (4, -4, 4, 5, -5, 5) deg and Home - the same (Home = 275.29, 167.58, 57.41,
    # 240.82, 82.84, 75.82 deg).
    - &out {name: out, q_deg: [279.29, 163.58, 61.41, 245.82, 77.84, 80.82]}
    - &back {name: back, q_deg: [271.29, 171.58, 53.41, 235.82, 87.84, 70.82]}
    - *out
    - *back
    - *out
    - *back
    - *out
    - *back
    - *out
    - *back
    - *out
    - *back
    - *out
    - *back
    - *out
    - *back
    - *out
    - *back
    - *out
    - *back
    - *out
    - *back
    - {name: home, named: home, dwell_s: 0.3}

# A sensor this scenario is meant for: the Jaco2's encoders with a little Gaussian noise.
sensor:
  name: jaco2_encoder
  noise: {kind: gaussian, sigma_rad: 1.0e-4}
  quantization: {counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]}
