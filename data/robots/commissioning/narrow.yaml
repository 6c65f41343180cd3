# "narrow", a robot made up for docs/commissioning.md ("A wider stop, now that the sensor
# confirms it"): the start file its commission begins from
# (serl commission --robot). SI units, radians; every key is required.
name: narrow
chassis:
  length_m: 0.700
  width_m: 0.460
  height_m: 0.2
  mass_kg: 30.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.250, y_m: 0.180, radius_m: 0.09000, steer_offset_rad: 0.0}
  fr: {x_m: 0.250, y_m: -0.180, radius_m: 0.09000, steer_offset_rad: 0.0}
  rl: {x_m: -0.250, y_m: 0.180, radius_m: 0.09000, steer_offset_rad: 0.0}
  rr: {x_m: -0.250, y_m: -0.180, radius_m: 0.09000, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 1.1
  steer_rate_radps: 5.0
  drive_torque_nm: 6.75
  steer_torque_nm: 10
