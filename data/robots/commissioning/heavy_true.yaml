# "heavy", a robot made up for docs/commissioning.md ("A wider stop, now that the sensor
# confirms it"): the robot as it is, the plant of its log (serl log
# --plant-robot) and its true ODE plant. SI units, radians; every key is required.
name: heavy
chassis:
  length_m: 1.100
  width_m: 0.800
  height_m: 0.2
  mass_kg: 80.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.450, y_m: 0.350, radius_m: 0.13650, steer_offset_rad: 0.02}
  fr: {x_m: 0.450, y_m: -0.350, radius_m: 0.14000, steer_offset_rad: 0.0}
  rl: {x_m: -0.450, y_m: 0.350, radius_m: 0.14000, steer_offset_rad: 0.0}
  rr: {x_m: -0.450, y_m: -0.350, radius_m: 0.14000, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 1.2
  steer_rate_radps: 2.5
  drive_torque_nm: 28.0
  steer_torque_nm: 10
