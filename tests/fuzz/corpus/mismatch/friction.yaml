friction_scale: 0.8
