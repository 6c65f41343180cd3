# The default robot of docs/design.md ("Robot"): numbers are ours, the paper gives none.
# SI units, radians; body frame x forward, y left; every key is required.
name: default
chassis:
  length_m: 0.8
  width_m: 0.6
  height_m: 0.2
  mass_kg: 40
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:  # front-left, front-right, rear-left, rear-right
  fl: {x_m: 0.30, y_m: 0.25, radius_m: 0.10, steer_offset_rad: 0.0}
  fr: {x_m: 0.30, y_m: -0.25, radius_m: 0.10, steer_offset_rad: 0.0}
  rl: {x_m: -0.30, y_m: 0.25, radius_m: 0.10, steer_offset_rad: 0.0}
  rr: {x_m: -0.30, y_m: -0.25, radius_m: 0.10, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 1.0
  steer_rate_radps: 4.0
  drive_torque_nm: 10
  steer_torque_nm: 10
