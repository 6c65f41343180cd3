# One Catch2 executable per library folder; every TEST_CASE is its own CTest test, labelled with
# the folder, and in suites marked HAS_SLOW those tagged [slow] with "<folder>_slow" (ctest -L
# kinematics, ctest -LE slow). (Discovering "[slow]" in a suite without any makes Catch2's
# CMake module warn that the executable has no tests.)
function(serl_test_suite name)
  cmake_parse_arguments(ARG "HAS_SLOW" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name}_tests ${ARG_SOURCES})
  target_include_directories(${name}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name}_tests PRIVATE ${ARG_DEPS} Catch2::Catch2WithMain serl_build_options)
  target_compile_definitions(${name}_tests PRIVATE
    SERL_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  # "-w NoTests": a test whose name CTest cannot pass back to Catch2 whole (a ';' splits it as
  # a CMake list) matches nothing, and must fail instead of passing without running.
  if(ARG_HAS_SLOW)
    catch_discover_tests(${name}_tests TEST_SPEC "~[slow]" EXTRA_ARGS -w NoTests
                         PROPERTIES LABELS "${name}")
    # One label "<folder>_slow" (Catch2's generated set_tests_properties splits a list of
    # labels into stray arguments); ctest's -L and -LE take regular expressions, so both
    # "-L <folder>" and "-LE slow" match it.
    catch_discover_tests(${name}_tests TEST_SPEC "[slow]" EXTRA_ARGS -w NoTests
                         PROPERTIES LABELS "${name}_slow")
  else()
    catch_discover_tests(${name}_tests EXTRA_ARGS -w NoTests PROPERTIES LABELS "${name}")
  endif()
endfunction()

serl_test_suite(kinematics
  SOURCES kinematics/pose2_test.cc kinematics/swerve_kinematics_test.cc
          kinematics/ideal_reference_test.cc kinematics/calibration_test.cc
          kinematics/coasting_calibration_test.cc
          kinematics/steer_then_drive_test.cc kinematics/minimum_time_bound_test.cc
          kinematics/minimum_time_test.cc kinematics/pose_filter_test.cc
  DEPS serl::kinematics serl::kinematics_calibration serl::kinematics_minimum_time serl::dynamics
       Ceres::ceres)
# The minimum-time test checks the transcription's gradients, internal to its library.
target_include_directories(kinematics_tests PRIVATE ${PROJECT_SOURCE_DIR}/kinematics)
serl_test_suite(dynamics
  SOURCES dynamics/ode_simulator_test.cc dynamics/ode_agreement_test.cc
          dynamics/kinematic_simulator_test.cc dynamics/pose_regulation_env_test.cc
          dynamics/sensor_noise_test.cc dynamics/twist_drive_test.cc dynamics/excitation_test.cc
          dynamics/plant_randomization_test.cc
          support/allocation_counter.cc
  DEPS serl::dynamics Threads::Threads)
serl_test_suite(control
  SOURCES control/controller_test.cc control/deployed_actor_test.cc support/allocation_counter.cc
  DEPS serl::control serl::controller_io)
serl_test_suite(agents
  SOURCES agents/mlp_test.cc agents/adam_test.cc agents/replay_buffer_test.cc
          agents/action_noise_test.cc agents/td3_test.cc agents/checkpoint_test.cc
          agents/ppo_test.cc agents/ssrl_test.cc agents/lane_pool_test.cc agents/caps_test.cc
          agents/analytic_controller_test.cc
          support/allocation_counter.cc
  DEPS serl::agents)
serl_test_suite(curriculum
  SOURCES curriculum/episode_classifier_test.cc curriculum/difficulty_evaluator_test.cc
          curriculum/goal_generator_test.cc
  DEPS serl::curriculum)
# The top floor, a suite per room; the suites that drive commands link serl::cli.
serl_test_suite(io
  SOURCES apps/io/robot_file_test.cc apps/io/yaml_reader_test.cc apps/io/train_config_test.cc
          apps/io/config_reference_test.cc apps/io/directory_lock_test.cc
          apps/io/atomic_file_test.cc apps/io/run_files_test.cc
  DEPS serl::io)
serl_test_suite(evaluation
  SOURCES apps/evaluation/analytic_policy_test.cc apps/evaluation/comparison_test.cc
          apps/evaluation/environment_factory_test.cc apps/evaluation/statistics_test.cc
  DEPS serl::evaluation serl::cli)
serl_test_suite(training HAS_SLOW
  SOURCES apps/training/training_test.cc apps/training/goal_relabeling_test.cc
          apps/training/episodes_in_order_test.cc apps/training/episode_columns_test.cc
          apps/training/best_model_test.cc
          support/allocation_counter.cc
  DEPS serl::training serl::cli)
serl_test_suite(experiments
  SOURCES apps/experiments/sweep_test.cc
  DEPS serl::experiments serl::figures serl::io serl::cli)
serl_test_suite(cli
  SOURCES apps/cli/cli_test.cc apps/cli/calibration_cli_test.cc apps/cli/export_test.cc
          apps/cli/controller_differential_test.cc apps/cli/commission_test.cc
          apps/cli/commission_targets_test.cc
  DEPS serl::cli serl::figures serl::io)
# The export test compiles an exported header with this compiler and, where scripts/setup.sh
# installed it, runs an exported ONNX model in ONNX Runtime (npm onnxruntime-node, Node).
target_compile_definitions(cli_tests PRIVATE SERL_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
                                             SERL_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
set(SERL_NODE_MODULES "${PROJECT_SOURCE_DIR}/.deps/npm/node_modules" CACHE PATH
    "node_modules holding onnxruntime-node (scripts/setup.sh installs it there)")
find_program(SERL_NODE_EXECUTABLE NAMES node nodejs)
if(SERL_NODE_EXECUTABLE AND EXISTS "${SERL_NODE_MODULES}/onnxruntime-node/package.json")
  target_compile_definitions(cli_tests PRIVATE
    SERL_NODE_EXECUTABLE="${SERL_NODE_EXECUTABLE}"
    SERL_ONNXRUNTIME_NODE_MODULES="${SERL_NODE_MODULES}")
else()
  message(WARNING "serl: no Node or onnxruntime-node in ${SERL_NODE_MODULES}: the ONNX Runtime "
                  "check of exported models is not built (bash scripts/setup.sh installs both)")
endif()
# The resume test kills a real `serl train` process; the sweep test runs real ones.
foreach(suite training experiments)
  target_compile_definitions(${suite}_tests PRIVATE SERL_BINARY="$<TARGET_FILE:serl>"
                                                   SERL_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(${suite}_tests serl)
endforeach()
# Preloaded into those processes to kill them at a chosen write (support/kill_on_write.cc).
add_library(kill_on_write MODULE support/kill_on_write.cc)
target_link_libraries(kill_on_write PRIVATE serl_build_options)
target_compile_definitions(training_tests PRIVATE
                           SERL_KILL_ON_WRITE_LIBRARY="$<TARGET_FILE:kill_on_write>")
add_dependencies(training_tests kill_on_write)

# The Python module, with Debian's pytest, as a CTest test.
if(TARGET serl_python)
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES LABELS "python"
    ENVIRONMENT "PYTHONPATH=${SERL_PYTHON_DIR};SERL_TEST_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
endif()

# A 2-task sweep under srun --mpi=pmix on a one-node Slurm cluster the test starts and stops
# (tests/slurm/srun_sweep.sh; skipped unless root, since slurmd must be).
add_test(NAME slurm_srun_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/srun_sweep.sh $<TARGET_FILE:serl>)
set_tests_properties(slurm_srun_sweep PROPERTIES LABELS "slurm" SKIP_RETURN_CODE 77 TIMEOUT 300)

# Fuzz harnesses of every loader: bounded runs under CTest (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)

# The installed package, used by another project (tests/install/consumer).
add_test(NAME install_package
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${PROJECT_BINARY_DIR}/install_test
                 -DPOLICY=${PROJECT_SOURCE_DIR}/data/policies/ours_deploy.policy
                 -DROBOT=${PROJECT_SOURCE_DIR}/data/robots/default.yaml
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake)
set_tests_properties(install_package PROPERTIES LABELS "install")
