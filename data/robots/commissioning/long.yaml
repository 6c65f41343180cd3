# "long", a robot made up for docs/commissioning.md ("A wider stop, now that the sensor
# confirms it"): the start file its commission begins from
# (serl commission --robot). SI units, radians; every key is required.
name: long
chassis:
  length_m: 1.200
  width_m: 0.540
  height_m: 0.2
  mass_kg: 45.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.500, y_m: 0.220, radius_m: 0.11000, steer_offset_rad: 0.0}
  fr: {x_m: 0.500, y_m: -0.220, radius_m: 0.11000, steer_offset_rad: 0.0}
  rl: {x_m: -0.500, y_m: 0.220, radius_m: 0.11000, steer_offset_rad: 0.0}
  rr: {x_m: -0.500, y_m: -0.220, radius_m: 0.11000, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 1.3
  steer_rate_radps: 4.0
  drive_torque_nm: 12.37
  steer_torque_nm: 10
