# A short periodic toy for the matrix and runner tests: 1.2 s of small sinusoids about Home,
# so that simulating its truth and running a tiny matrix takes well under a second.
name: short_toy
description: >
  Test fixture: 1.2 s of sinusoids about Home with 0.3 s ramps.

robot:
  urdf: robots/jaco2/j2n6s300.urdf
  side_file: robots/jaco2/j2n6s300_actuators.yaml

simulation:
  accuracy: 1.0e-6
  friction: true
  gravity: true

trajectory:
  type: sinusoids
  duration_s: 1.2
  ramp_in_s: 0.3
  ramp_out_s: 0.3
  centre: {named: home}
  joints:
    - {amplitude_deg: 3, frequency_hz: 0.8, phase_deg: 0}
    - {amplitude_deg: 3, frequency_hz: 0.8, phase_deg: 90}
    - {amplitude_deg: 3, frequency_hz: 0.8, phase_deg: 45}
    - {amplitude_deg: 3, frequency_hz: 0.8, phase_deg: 180}
    - {amplitude_deg: 3, frequency_hz: 0.8, phase_deg: 30}
    - {amplitude_deg: 3, frequency_hz: 0.8, phase_deg: 270}
