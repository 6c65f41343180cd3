# "agile", a robot made up for docs/commissioning.md ("A wider stop, now that the sensor
# confirms it"): the robot as it is, the plant of its log (serl log
# --plant-robot) and its true ODE plant. SI units, radians; every key is required.
name: agile
chassis:
  length_m: 0.800
  width_m: 0.600
  height_m: 0.2
  mass_kg: 30.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.300, y_m: 0.250, radius_m: 0.09000, steer_offset_rad: 0.0}
  fr: {x_m: 0.300, y_m: -0.250, radius_m: 0.09000, steer_offset_rad: -0.025}
  rl: {x_m: -0.300, y_m: 0.250, radius_m: 0.09180, steer_offset_rad: 0.0}
  rr: {x_m: -0.300, y_m: -0.250, radius_m: 0.09000, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 1.6
  steer_rate_radps: 6.0
  drive_torque_nm: 6.75
  steer_torque_nm: 10
