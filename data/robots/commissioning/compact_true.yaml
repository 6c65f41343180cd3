# "compact", a robot made up for docs/commissioning.md ("A wider stop, now that the sensor
# confirms it"): the robot as it is, the plant of its log (serl log
# --plant-robot) and its true ODE plant. SI units, radians; every key is required.
name: compact
chassis:
  length_m: 0.760
  width_m: 0.540
  height_m: 0.2
  mass_kg: 26.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.280, y_m: 0.220, radius_m: 0.08500, steer_offset_rad: 0.015}
  fr: {x_m: 0.280, y_m: -0.220, radius_m: 0.08500, steer_offset_rad: 0.0}
  rl: {x_m: -0.280, y_m: 0.220, radius_m: 0.08500, steer_offset_rad: 0.0}
  rr: {x_m: -0.280, y_m: -0.220, radius_m: 0.08628, steer_offset_rad: -0.02}
limits:
  wheel_speed_mps: 1.4
  steer_rate_radps: 6.0
  drive_torque_nm: 5.52
  steer_torque_nm: 10
