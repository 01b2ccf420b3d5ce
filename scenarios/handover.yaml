# A hand-over: the arm picks up a 1.6 kg object (80 % of the Jaco2's 2 kg rated payload), lifts
# it, carries it to a person beside the robot, lets go as the person takes it and holds still
# (the truth is at rest for 1.5 s there, and for 1 s at the grasp: still periods for the
# false-motion-at-rest metric), and returns Home. Every key and unit: docs/scenarios.md.
name: handover
description: >
  Hand-over of a 1.6 kg object: grasp (held still 1 s), lift, carry to a person, release to
  the person and hold still 1.5 s, back Home.

robot:
  urdf: ../robots/jaco2/j2n6s300.urdf
  side_file: ../robots/jaco2/j2n6s300_actuators.yaml

simulation:
  accuracy: 1.0e-8
  friction: true
  gravity: true

payload:                       # a 1.6 kg bottle-like cylinder
  mass_kg: 1.6
  radius_m: 0.04
  height_m: 0.20
  offset_in_hand_m: [0.0, 0.0, 0.0]

trajectory:
  type: waypoints
  speed_limit_fraction: 0.8
  acceleration_limit_deg_s2: 150    # gentler than the 200 °/s² firmware guess: a heavy object
  start: {named: home}
  waypoints:
    - name: at_object                # the object stands close to the base, hand pointing down
      position_m: [0.30, -0.35, 0.12]
      orientation_rpy_deg: [180, 0, 90]
      event: grasp
      dwell_s: 1.0                   # the fingers close: the arm is still (s)
    - name: handover                 # lifted and carried towards the person
      position_m: [0.10, -0.45, 0.35]
      event: release                 # the person takes it on arrival
      dwell_s: 1.5                   # the arm stays still (s)
    - name: home
      named: home
      dwell_s: 0.3
sensor:
  name: paper_uniform
  noise: {kind: uniform, bound_rad: 0.026}
