serl_library(dynamics
  SOURCES drive_acceleration.cc plant_options.cc plant_randomization.cc sensor_noise.cc kinematic_simulator.cc ode_simulator.cc
          pose_regulation_env.cc env_checker.cc twist_drive.cc simulator_factory.cc excitation.cc
  PUBLIC_DEPS serl::kinematics serl::control
  PRIVATE_DEPS PkgConfig::ODE)
