# "hold2", a robot made up for docs/commissioning.md ("A wider stop, now that the sensor
# confirms it"): the robot as it is, the plant of its log (serl log
# --plant-robot) and its true ODE plant. SI units, radians; every key is required.
name: hold2
chassis:
  length_m: 0.940
  width_m: 0.640
  height_m: 0.2
  mass_kg: 45.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.370, y_m: 0.270, radius_m: 0.11000, steer_offset_rad: 0.0}
  fr: {x_m: 0.370, y_m: -0.270, radius_m: 0.11165, steer_offset_rad: -0.025}
  rl: {x_m: -0.370, y_m: 0.270, radius_m: 0.11000, steer_offset_rad: 0.0}
  rr: {x_m: -0.370, y_m: -0.270, radius_m: 0.11000, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 0.8
  steer_rate_radps: 3.5
  drive_torque_nm: 12.37
  steer_torque_nm: 10
