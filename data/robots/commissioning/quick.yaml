# "quick", a robot made up for docs/commissioning.md ("A wider stop, now that the sensor
# confirms it"): the start file its commission begins from
# (serl commission --robot). SI units, radians; every key is required.
name: quick
chassis:
  length_m: 0.680
  width_m: 0.500
  height_m: 0.2
  mass_kg: 22.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.240, y_m: 0.200, radius_m: 0.08000, steer_offset_rad: 0.0}
  fr: {x_m: 0.240, y_m: -0.200, radius_m: 0.08000, steer_offset_rad: 0.0}
  rl: {x_m: -0.240, y_m: 0.200, radius_m: 0.08000, steer_offset_rad: 0.0}
  rr: {x_m: -0.240, y_m: -0.200, radius_m: 0.08000, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 1.8
  steer_rate_radps: 8.0
  drive_torque_nm: 4.4
  steer_torque_nm: 10
