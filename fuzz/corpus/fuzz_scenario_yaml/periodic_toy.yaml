# The periodic toy: the seed paper's toy problem ("a noise corrupted periodic function") as a
# real motion of the arm: every joint follows a sinusoid about Home, through the same
# simulation as the pick and place. Every key and unit: docs/scenarios.md.
#
# q_j(t) = offset_j + r(t) * amplitude_j * sin(2 pi frequency_j t + phase_j), where the
# envelope r(t) rises smoothly (minimum-jerk) from 0 to 1 over ramp_in_s and falls back over
# the last ramp_out_s, so the arm starts and ends at rest. The ramps and amplitudes keep every
# joint below about 82 % of its speed limit; loading the file checks that by a dense scan.
name: periodic_toy
description: >
  The seed paper's toy problem: one sinusoid per joint about Home, 0.2 to 0.3 Hz, with smooth
  2 s ramps in and out.

robot:
  urdf: robots/jaco2/j2n6s300.urdf                # path, relative to this file
  side_file: robots/jaco2/j2n6s300_actuators.yaml

simulation:
  accuracy: 1.0e-8   # relative integrator accuracy (unitless)
  friction: true
  gravity: true

trajectory:
  type: sinusoids
  duration_s: 12.0   # whole motion, ramps included (s)
  ramp_in_s: 2.0     # envelope rise time (s)
  ramp_out_s: 2.0    # envelope fall time at the end (s)
  centre: {named: home}   # each joint's offset unless it gives offset_deg / offset_rad
  joints:                 # one entry per joint, joint 1 first
    - {amplitude_deg: 20, frequency_hz: 0.20, phase_deg: 0}     # peak 25 deg/s (limit 36)
    - {amplitude_deg: 15, frequency_hz: 0.25, phase_deg: 90}    # 24 deg/s (36)
    - {amplitude_deg: 20, frequency_hz: 0.20, phase_deg: 45}    # 25 deg/s (36)
    - {amplitude_deg: 25, frequency_hz: 0.25, phase_deg: 180}   # 39 deg/s (48)
    - {amplitude_deg: 20, frequency_hz: 0.30, phase_deg: 30}    # 38 deg/s (48)
    - {amplitude_deg: 30, frequency_hz: 0.20, phase_deg: 270}   # 38 deg/s (48)

# The paper's sensor: uniform noise on +-0.026 rad.
sensor:
  name: paper_uniform
  noise: {kind: uniform, bound_rad: 0.026}
