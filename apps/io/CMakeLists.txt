# Files and configs: the YAML reader and config visitor, atomic files, CSV tables, data paths,
# robot, plant, goal, gains and motion-log files, the training config, a run's files and
# provenance. Every error names file, line and key.
serl_library(io
  SOURCES atomic_file.cc csv_table.cc data_paths.cc yaml_reader.cc yaml_config.cc robot_file.cc
          plant_file.cc goal_file.cc gains_file.cc motion_log_file.cc sim_kind.cc train_config.cc
          run_files.cc policy_export.cc
  PUBLIC_DEPS serl::kinematics serl::dynamics serl::agents serl::curriculum yaml-cpp)
target_compile_definitions(serl_io PRIVATE SERL_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# The revision the binary is built from (not the tree's when it runs): regenerated every build.
set(SERL_REVISION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/serl/io/build_revision.h)
add_custom_target(serl_build_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SERL_REVISION_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteRevision.cmake
  BYPRODUCTS ${SERL_REVISION_HEADER}
  COMMENT "serl: recording the source revision")
add_dependencies(serl_io serl_build_revision)
target_include_directories(serl_io PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
