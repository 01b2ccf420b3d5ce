# Wiping a table: from a pose 10 cm above the table the hand, pointing down, wipes two full
# circles of radius 8 cm at table height without stopping, then lifts off. Written as one curve (trajectory waypoint with
# curve: {kind: circle}); estbench solves inverse kinematics along it and times it so that
# every joint stays within speed_limit_fraction of its speed limit and within
# acceleration_limit_deg_s2. Every key and unit: docs/scenarios.md.
name: wiping_circle
description: >
  Table wiping: from 10 cm above the table down onto it, two continuous circles of radius
  8 cm at table height with the hand pointing down, lift off.

robot:
  urdf: ../robots/jaco2/j2n6s300.urdf
  side_file: ../robots/jaco2/j2n6s300_actuators.yaml

simulation:
  accuracy: 1.0e-8
  friction: true
  gravity: true

realism:
  workspace_floor_z_m: 0.0   # the table top: the base stands on it (base frame z = 0)

trajectory:
  type: waypoints
  speed_limit_fraction: 0.9
  acceleration_limit_deg_s2: 200
  start:                             # above the circle's start, reached by IK from Home
    position_m: [0.48, -0.30, 0.15]
    orientation_rpy_deg: [180, 0, 90]  # the hand's z axis points down
  start_dwell_s: 0.3
  waypoints:
    - name: wipe                       # an approach move to the circle's start comes first
      curve:
        kind: circle
        center_m: [0.40, -0.30, 0.05]  # 5 cm above the table: the hand's centre over a sponge
        radius_m: 0.08
        turns: 2
      orientation_rpy_deg: [180, 0, 90]  # the hand's z axis keeps pointing down
    - name: lift_off
      offset_m: [0.0, 0.0, 0.10]
      dwell_s: 0.3

sensor:
  name: paper_uniform
  noise: {kind: uniform, bound_rad: 0.026}
