radius_scale: {fl: 0.95, rr: 1.04}
steer_offset_rad: {fr: 0.0524}
drive_torque_scale: {rl: 0}
friction_scale: 1.0
pose_noise_m: 0.001
pose_noise_rad: 0.002
steer_noise_rad: 0.001
spin_noise_radps: 0.05
