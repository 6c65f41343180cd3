# "slow", a robot made up for docs/commissioning.md ("A wider stop, now that the sensor
# confirms it"): the robot as it is, the plant of its log (serl log
# --plant-robot) and its true ODE plant. SI units, radians; every key is required.
name: slow
chassis:
  length_m: 0.800
  width_m: 0.600
  height_m: 0.2
  mass_kg: 40.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.300, y_m: 0.250, radius_m: 0.10000, steer_offset_rad: 0.0}
  fr: {x_m: 0.300, y_m: -0.250, radius_m: 0.10250, steer_offset_rad: 0.0}
  rl: {x_m: -0.300, y_m: 0.250, radius_m: 0.10000, steer_offset_rad: 0.03}
  rr: {x_m: -0.300, y_m: -0.250, radius_m: 0.10000, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 0.5
  steer_rate_radps: 2.0
  drive_torque_nm: 10.0
  steer_torque_nm: 10
