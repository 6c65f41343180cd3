# "hold1", a robot made up for docs/commissioning.md ("A wider stop, now that the sensor
# confirms it"): the start file its commission begins from
# (serl commission --robot). SI units, radians; every key is required.
name: hold1
chassis:
  length_m: 0.860
  width_m: 0.560
  height_m: 0.2
  mass_kg: 33.0
wheel_body:
  mass_kg: 2
  width_m: 0.06
wheels:
  fl: {x_m: 0.330, y_m: 0.230, radius_m: 0.09500, steer_offset_rad: 0.0}
  fr: {x_m: 0.330, y_m: -0.230, radius_m: 0.09500, steer_offset_rad: 0.0}
  rl: {x_m: -0.330, y_m: 0.230, radius_m: 0.09500, steer_offset_rad: 0.0}
  rr: {x_m: -0.330, y_m: -0.230, radius_m: 0.09500, steer_offset_rad: 0.0}
limits:
  wheel_speed_mps: 1.2
  steer_rate_radps: 4.5
  drive_torque_nm: 7.84
  steer_torque_nm: 10
