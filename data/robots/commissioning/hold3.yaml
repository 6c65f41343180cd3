# "hold3", a robot made up after the steering change (docs/commissioning.md "Steering as
# asked"), to test it: the start file its commission begins from
# (serl commission --robot). SI units, radians; every key is required.
name: hold3
chassis:
  length_m: 0.700
  width_m: 0.500
  height_m: 0.2
  mass_kg: 22.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.250, y_m: 0.200, radius_m: 0.07500, steer_offset_rad: 0.0}
  fr: {x_m: 0.250, y_m: -0.200, radius_m: 0.07500, steer_offset_rad: 0.0}
  rl: {x_m: -0.250, y_m: 0.200, radius_m: 0.07500, steer_offset_rad: 0.0}
  rr: {x_m: -0.250, y_m: -0.200, radius_m: 0.07500, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 2.0
  steer_rate_radps: 7.0
  drive_torque_nm: 4.12
  steer_torque_nm: 10
