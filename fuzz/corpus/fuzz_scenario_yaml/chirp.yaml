# Chirp: every joint sweeps from 0.05 Hz to 1 Hz (linear chirp) with a small amplitude about
# Home. It stresses what the two other scenarios do not: a motion whose frequency content
# climbs, so an estimator's delay and bandwidth show (a smoothing estimator tuned for the slow
# start lags and attenuates at the fast end), and very slow motion at the start, where the
# speed is close to the noise. At 1 Hz the joints reach about 80 % of their speed limits and
# 200 to 240 deg/s^2. Every key and unit: docs/scenarios.md.
#
# q_j(t) = offset_j + r(t) * amplitude_j * sin(phi_j(t)),
# phi_j(t) = phase_j + 2 pi (f0 t + (f1 - f0) t^2 / (2 duration_s)),
# with the same smooth ramps r(t) as the periodic toy.
name: chirp
description: >
  A linear chirp on every joint, 0.05 Hz to 1 Hz over 12 s, 4 to 6 degrees about Home.

robot:
  urdf: robots/jaco2/j2n6s300.urdf                # path, relative to this file
  side_file: robots/jaco2/j2n6s300_actuators.yaml

simulation:
  accuracy: 1.0e-8   # relative integrator accuracy (unitless)
  friction: true
  gravity: true

trajectory:
  type: chirp
  sweep: linear              # linear or exponential frequency sweep
  start_frequency_hz: 0.05   # f0, at t = 0
  end_frequency_hz: 1.0      # f1, at t = duration_s
  duration_s: 12.0           # whole motion and sweep time (s)
  ramp_in_s: 1.0             # envelope rise time (s)
  ramp_out_s: 1.0            # envelope fall time (s)
  centre: {named: home}
  joints:                    # one entry per joint, joint 1 first
    - {amplitude_deg: 5, phase_deg: 0}
    - {amplitude_deg: 4, phase_deg: 90}
    - {amplitude_deg: 5, phase_deg: 180}
    - {amplitude_deg: 6, phase_deg: 45}
    - {amplitude_deg: 6, phase_deg: 270}
    - {amplitude_deg: 6, phase_deg: 135}

# A sensor this scenario is meant for: the Jaco2's own encoders (3,686,400 counts per turn
# for joints 1 to 3, 2,534,400 for joints 4 to 6) with a little Gaussian noise.
sensor:
  name: jaco2_encoder
  noise: {kind: gaussian, sigma_rad: 1.0e-4}
  quantization: {counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]}
