# Files and configs: the YAML reader and config visitor, atomic files, CSV tables, data paths,
# robot, plant, goal, gains and motion-log files, the training config, a run's files and
# provenance. Every error names file, line and key.
# What a controller on a robot reads (installed, docs/export.md): YAML configs, robot and gains
# files, and a policy file into a serl::Controller; nothing of training or simulation.
set(serl_controller_io_sources
  atomic_file.cc yaml_reader.cc yaml_config.cc robot_file.cc gains_file.cc controller_file.cc)
serl_library(controller_io SOURCES ${serl_controller_io_sources}
  PUBLIC_DEPS serl::control yaml-cpp)
set(serl_io_sources
  csv_table.cc data_paths.cc directory_lock.cc plant_file.cc goal_file.cc motion_log_file.cc sim_kind.cc
  train_config.cc run_files.cc policy_export.cc policy_provenance.cc config_reference.cc)
serl_library(io SOURCES ${serl_io_sources}
  PUBLIC_DEPS serl::controller_io serl::kinematics serl::dynamics serl::agents serl::curriculum
              yaml-cpp)
# The revision the binary is built from (not the tree's when it runs): regenerated every build.
set(SERL_REVISION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/serl/io/build_revision.h)
add_custom_target(serl_build_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${SERL_REVISION_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteRevision.cmake
  BYPRODUCTS ${SERL_REVISION_HEADER}
  COMMENT "serl: recording the source revision")
function(serl_io_private_setup target)
  target_compile_definitions(${target} PRIVATE SERL_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  add_dependencies(${target} serl_build_revision)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
endfunction()
serl_io_private_setup(serl_io)

# The same files built once more with ASan and UBSan, on top of the uninstrumented libraries
# below them: what the README's test command runs the text loaders' fuzz harnesses on
# (tests/fuzz/CMakeLists.txt), at the cost of these few files instead of an instrumented tree.
if(SERL_SANITIZED_LOADERS)
  add_library(serl_io_sanitized STATIC ${serl_io_sources} ${serl_controller_io_sources})
  target_include_directories(serl_io_sanitized PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(serl_io_sanitized
    PUBLIC serl::control serl::kinematics serl::dynamics serl::agents serl::curriculum yaml-cpp
           serl_loader_sanitizers
    PRIVATE serl_build_options)
  serl_io_private_setup(serl_io_sanitized)
endif()
