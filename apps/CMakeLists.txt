# serl::apps: what the CLI needs around the libraries (files, configs, command bodies); tests
# link it to exercise the commands without a subprocess.
add_library(serl_apps
  lib/atomic_file.cc lib/cli_options.cc lib/data_paths.cc lib/robot_file.cc
  lib/simulator_factory.cc lib/yaml_reader.cc lib/yaml_config.cc lib/train_config.cc
  lib/goal_file.cc lib/episode_runner.cc lib/test_protocol.cc lib/run_files.cc lib/trainer.cc
  lib/csv_table.cc lib/gnuplot.cc lib/motion_log_file.cc lib/plant_file.cc
  lib/calibration_report.cc lib/analytic_policy.cc lib/gain_tuning.cc lib/comparison.cc lib/actor_policy.cc lib/sweep.cc lib/sweep_mpi.cc
  lib/run_figures.cc lib/sweep_figures.cc
  lib/learner.cc lib/time_split.cc lib/td3_learner.cc lib/ppo_learner.cc lib/ssrl_learner.cc
  drive_command.cc check_env_command.cc train_command.cc eval_command.cc goals_command.cc
  plot_command.cc log_command.cc calibrate_command.cc tune_command.cc
  compare_command.cc sweep_command.cc)
add_library(serl::apps ALIAS serl_apps)
# The revision the binary is built from (not the tree's when it runs): regenerated every build.
set(SERL_REVISION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/serl/apps/build_revision.h)
add_custom_target(serl_build_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SERL_REVISION_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteRevision.cmake
  BYPRODUCTS ${SERL_REVISION_HEADER}
  COMMENT "serl: recording the source revision")
add_dependencies(serl_apps serl_build_revision)
target_include_directories(serl_apps PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(serl_apps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(serl_apps PRIVATE SERL_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_link_libraries(serl_apps
  PUBLIC serl::kinematics serl::kinematics_calibration serl::dynamics serl::agents serl::curriculum yaml-cpp
         Boost::program_options Threads::Threads
  PRIVATE serl_build_options NLopt::nlopt MPI::MPI_CXX)

add_executable(serl main.cc)
target_link_libraries(serl PRIVATE serl::apps serl_build_options)
# The binary lands at build/serl, where the README says it is.
set_target_properties(serl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
