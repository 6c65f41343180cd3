# "hold4", a robot made up after the steering change (docs/commissioning.md "Steering as
# asked"), to test it: the robot as it is, which its log comes from
# (serl log --plant-robot). SI units, radians; every key is required.
name: hold4
chassis:
  length_m: 1.200
  width_m: 0.800
  height_m: 0.2
  mass_kg: 70.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.500, y_m: 0.350, radius_m: 0.13000, steer_offset_rad: 0.0}
  fr: {x_m: 0.500, y_m: -0.350, radius_m: 0.13000, steer_offset_rad: 0.03}
  rl: {x_m: -0.500, y_m: 0.350, radius_m: 0.12740, steer_offset_rad: 0.0}
  rr: {x_m: -0.500, y_m: -0.350, radius_m: 0.13000, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 1.0
  steer_rate_radps: 2.0
  drive_torque_nm: 22.75
  steer_torque_nm: 10
