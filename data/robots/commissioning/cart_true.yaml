# "cart", a robot made up for docs/commissioning.md ("A wider stop, now that the sensor
# confirms it"): the robot as it is, the plant of its log (serl log
# --plant-robot) and its true ODE plant. SI units, radians; every key is required.
name: cart
chassis:
  length_m: 1.000
  width_m: 0.600
  height_m: 0.2
  mass_kg: 50.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.400, y_m: 0.250, radius_m: 0.10000, steer_offset_rad: 0.0}
  fr: {x_m: 0.400, y_m: -0.250, radius_m: 0.09800, steer_offset_rad: 0.0}
  rl: {x_m: -0.400, y_m: 0.250, radius_m: 0.10000, steer_offset_rad: 0.03}
  rr: {x_m: -0.400, y_m: -0.250, radius_m: 0.10000, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 0.9
  steer_rate_radps: 3.0
  drive_torque_nm: 12.5
  steer_torque_nm: 10
