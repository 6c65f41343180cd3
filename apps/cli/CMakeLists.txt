# The serl command: options and one thin file per command. Tests link the library to run the
# commands without a subprocess.
serl_library(cli
  SOURCES cli_options.cc drive_command.cc check_env_command.cc train_command.cc eval_command.cc
          goals_command.cc plot_command.cc log_command.cc calibrate_command.cc tune_command.cc
          compare_command.cc sweep_command.cc export_command.cc act_command.cc
          command_steps.cc commission_command.cc commission_report.cc commission_targets.cc
  PUBLIC_DEPS Boost::program_options
  PRIVATE_DEPS serl::training serl::experiments serl::figures serl::evaluation serl::io)

add_executable(serl main.cc)
target_link_libraries(serl PRIVATE serl::cli serl::agents serl_build_options)
# The binary lands at build/serl, where the README says it is.
set_target_properties(serl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
