# The controller on the robot (docs/control.md "The controller"): measurement in, pose estimate,
# observation, policy, the action stages of stages/ and the stop, wheel commands out. What the
# environment runs in simulation and the installed package runs on a robot: only the kinematic
# model and the agents' networks below it.
serl_library(control
  SOURCES env_config.cc action_codec.cc observation.cc stage_list.cc deployed_actor.cc
          controller.cc
          stages/steer_average.cc stages/steer_filter.cc stages/residual_base.cc stages/decode.cc
          stages/rigid_twist.cc stages/steer_deadband.cc stages/steer_then_drive.cc
  PUBLIC_DEPS serl::kinematics serl::agents)
