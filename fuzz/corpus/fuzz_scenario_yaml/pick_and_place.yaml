# Pick and place: the seed paper's task (its section VI). From Home the arm moves over a
# 0.3 kg cylinder, descends, grasps it, lifts it, carries it 0.28 m to another place, puts it
# down, releases it, and returns Home. Every key and unit: docs/scenarios.md.
#
# Positions are of the end-effector frame (j2n6s300_end_effector, the centre of the hand) in
# the robot's base frame (m): origin on the base's bottom plane, +z up. Moves between waypoints
# are joint-space minimum-jerk segments; a segment without duration_s takes the shortest time
# that keeps every joint within speed_limit_fraction of its speed limit (36 deg/s for joints 1
# to 3, 48 deg/s for joints 4 to 6) and within acceleration_limit_deg_s2.
name: pick_and_place
description: >
  The seed paper's pick-and-place task on the Jaco2: Home, over the cylinder, descend, grasp,
  lift, carry, put down, release, back Home.

robot:
  urdf: robots/jaco2/j2n6s300.urdf                # path, relative to this file
  side_file: robots/jaco2/j2n6s300_actuators.yaml  # peak torques, friction, encoders, Home

simulation:
  accuracy: 1.0e-8   # relative accuracy of Simbody's error-controlled integrator (unitless)
  friction: true     # viscous + smoothed Coulomb joint friction from the side file
  gravity: true      # 9.81 m/s^2 along -z

payload:             # the object: a solid cylinder, held between grasp and release
  mass_kg: 0.3
  radius_m: 0.03
  height_m: 0.10
  offset_in_hand_m: [0.0, 0.0, 0.0]  # its centre of mass in the end-effector frame (m)

trajectory:
  type: waypoints
  speed_limit_fraction: 0.9          # computed moves peak at 90 % of the speed limit (unitless)
  acceleration_limit_deg_s2: 200     # computed moves peak below this |qdd| (deg/s^2)
  start: {named: home}               # kinova-ros Home, from the side file
  start_dwell_s: 0.5                 # hold still before the first move (s)
  waypoints:
    - name: above_cylinder           # 14 cm above the cylinder, hand pointing down
      position_m: [0.30, -0.50, 0.20]
      orientation_rpy_deg: [180, 0, 90]   # roll, pitch, yaw (deg): the hand's z axis points down
    - name: at_cylinder              # straight down onto it (keeps the orientation)
      offset_m: [0.0, 0.0, -0.14]
      event: grasp                   # the payload attaches on arrival
      dwell_s: 0.5                   # the fingers close (s)
    - name: lift
      offset_m: [0.0, 0.0, 0.14]
    - name: above_place              # 0.28 m away
      position_m: [0.50, -0.30, 0.20]
    - name: at_place
      offset_m: [0.0, 0.0, -0.14]
      event: release                 # the payload detaches on arrival
      dwell_s: 0.5                   # the fingers open (s)
    - name: retreat
      offset_m: [0.0, 0.0, 0.14]
    - name: home
      named: home
      dwell_s: 0.3                   # settle at Home (s)

# The default sensor for `estbench measure` without sensor options: the paper's encoder model,
# uniform noise on +-0.026 rad (+-1.5 deg, its "absolute position sensor precision").
sensor:
  name: paper_uniform
  noise: {kind: uniform, bound_rad: 0.026}
