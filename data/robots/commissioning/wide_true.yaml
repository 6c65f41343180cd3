# "wide", a robot made up for docs/commissioning.md ("A wider stop, now that the sensor
# confirms it"): the robot as it is, the plant of its log (serl log
# --plant-robot) and its true ODE plant. SI units, radians; every key is required.
name: wide
chassis:
  length_m: 0.640
  width_m: 0.740
  height_m: 0.2
  mass_kg: 28.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.220, y_m: 0.320, radius_m: 0.09000, steer_offset_rad: 0.03}
  fr: {x_m: 0.220, y_m: -0.320, radius_m: 0.09000, steer_offset_rad: 0.0}
  rl: {x_m: -0.220, y_m: 0.320, radius_m: 0.09000, steer_offset_rad: 0.0}
  rr: {x_m: -0.220, y_m: -0.320, radius_m: 0.09180, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 1.1
  steer_rate_radps: 4.5
  drive_torque_nm: 6.3
  steer_torque_nm: 10
