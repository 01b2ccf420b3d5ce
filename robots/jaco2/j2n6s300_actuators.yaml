# What the URDF cannot hold for the Kinova Jaco2 j2n6s300. Every number's source: robots/README.md.
# Units are in the key names. Friction values are CHOSEN, not identified (none exist for this arm).
robot: j2n6s300
end_effector_link: j2n6s300_end_effector
# kinova-ros j2n6s300.srdf group_state "Home" (rad, joints 1..6).
home_q_rad: [4.8046852, 2.92482, 1.002, 4.2031852, 1.4458, 1.3233]
# Maximum load per JACO arm: 2 kg, Kinova's kinova-movo documentation
# (docs/Concepts/c_avoiding_damage_equipment.md, commit 9f515fa4; the MOVO carries standard JACO
# 6- and 7-DOF arms). Kinova's own Gen2 specification sheet was not available (robots/README.md).
# Scenarios with a heavier payload are refused unless they say allow_unrealistic: true.
rated_payload_kg: 2.0
joints:
  j2n6s300_joint_1:   # KA-75+ actuator, 160:1
    peak_torque_nm: 30.5
    viscous_friction_nm_s_per_rad: 0.1
    coulomb_friction_nm: 1.0
    coulomb_smoothing_rad_s: 0.05
    encoder_counts_per_turn: 3686400
  j2n6s300_joint_2:   # KA-75+
    peak_torque_nm: 30.5
    viscous_friction_nm_s_per_rad: 0.1
    coulomb_friction_nm: 1.0
    coulomb_smoothing_rad_s: 0.05
    encoder_counts_per_turn: 3686400
  j2n6s300_joint_3:   # KA-75+
    peak_torque_nm: 30.5
    viscous_friction_nm_s_per_rad: 0.1
    coulomb_friction_nm: 1.0
    coulomb_smoothing_rad_s: 0.05
    encoder_counts_per_turn: 3686400
  j2n6s300_joint_4:   # KA-58 actuator, 110:1
    peak_torque_nm: 6.8
    viscous_friction_nm_s_per_rad: 0.03
    coulomb_friction_nm: 0.3
    coulomb_smoothing_rad_s: 0.1
    encoder_counts_per_turn: 2534400
  j2n6s300_joint_5:   # KA-58
    peak_torque_nm: 6.8
    viscous_friction_nm_s_per_rad: 0.03
    coulomb_friction_nm: 0.3
    coulomb_smoothing_rad_s: 0.1
    encoder_counts_per_turn: 2534400
  j2n6s300_joint_6:   # KA-58
    peak_torque_nm: 6.8
    viscous_friction_nm_s_per_rad: 0.03
    coulomb_friction_nm: 0.3
    coulomb_smoothing_rad_s: 0.1
    encoder_counts_per_turn: 2534400
