# Fuzz harnesses for every loader (docs/robustness.md). Built by the fuzz preset
# (SERL_FUZZ=ON: clang, libFuzzer, ASan and UBSan) for campaigns; in every other build they link
# the replay driver, and CTest runs each on its seed corpus plus a bounded number of mutants.
set(serl_fuzz_seed_dir ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_executable(fuzz_write_seeds write_seeds.cc)
target_link_libraries(fuzz_write_seeds PRIVATE serl::agents serl::io serl_build_options)
add_custom_command(OUTPUT ${serl_fuzz_seed_dir}/checkpoint/seed.ckpt
                          ${serl_fuzz_seed_dir}/policy/seed.policy
                   COMMAND fuzz_write_seeds ${serl_fuzz_seed_dir}
                   DEPENDS fuzz_write_seeds)
add_custom_target(fuzz_seeds ALL DEPENDS ${serl_fuzz_seed_dir}/checkpoint/seed.ckpt)

# harness → its seed corpus (directories; libFuzzer adds what it finds to the first one given,
# so campaigns put a scratch directory first: docs/robustness.md).
set(serl_data ${PROJECT_SOURCE_DIR}/data)
set(serl_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
set(serl_fuzz_corpus_robot ${serl_data}/robots)
set(serl_fuzz_corpus_mismatch ${serl_corpus}/mismatch)
set(serl_fuzz_corpus_gains ${serl_data}/controllers)
set(serl_fuzz_corpus_train_config ${serl_data}/configs)
set(serl_fuzz_corpus_sweep ${serl_data}/sweeps)
set(serl_fuzz_corpus_goals ${serl_data}/goals)
set(serl_fuzz_corpus_calibration_log ${serl_corpus}/calibration_log)
set(serl_fuzz_corpus_policy ${serl_fuzz_seed_dir}/policy)
set(serl_fuzz_corpus_checkpoint ${serl_fuzz_seed_dir}/checkpoint)
set(serl_fuzz_corpus_controller ${serl_fuzz_seed_dir}/policy ${serl_data}/policies)
set(serl_fuzz_deps_robot serl::io serl::dynamics)
set(serl_fuzz_deps_sweep serl::experiments)

# Mutants per harness under CTest: a few seconds each on the development machine.
set(SERL_FUZZ_RUNS 3000 CACHE STRING "mutants per fuzz harness in a CTest run")
foreach(harness robot mismatch gains train_config sweep goals calibration_log policy checkpoint
                controller)
  set(target fuzz_${harness})
  add_executable(${target} fuzz_${harness}.cc)
  target_link_libraries(${target} PRIVATE serl::io ${serl_fuzz_deps_${harness}} serl_build_options)
  target_compile_definitions(${target} PRIVATE SERL_SOURCE_DATA_DIR="${serl_data}")
  if(SERL_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    set(runs -runs=${SERL_FUZZ_RUNS} -rss_limit_mb=2048 -timeout=10)
  else()
    target_sources(${target} PRIVATE replay_driver.cc)
    set(runs -runs=${SERL_FUZZ_RUNS})
  endif()
  add_dependencies(${target} fuzz_seeds)
  add_test(NAME fuzz_${harness} COMMAND ${target} ${runs} ${serl_fuzz_corpus_${harness}})
  set_tests_properties(fuzz_${harness} PROPERTIES LABELS "fuzz" TIMEOUT 300)
endforeach()

# The text loaders' harnesses once more, on the sanitized copy of serl::io (label "sanitize";
# the libraries below it stay uninstrumented): every run of the README's test command checks
# the loaders that read users' files under ASan and UBSan. The binary formats (policy,
# checkpoint) are parsed in serl::agents and the sweep file in serl::experiments, which only
# the sanitize and fuzz presets instrument.
if(SERL_SANITIZED_LOADERS)
  foreach(harness robot mismatch gains train_config goals calibration_log)
    set(target fuzz_${harness}_sanitized)
    set(deps ${serl_fuzz_deps_${harness}})
    list(REMOVE_ITEM deps serl::io)
    add_executable(${target} fuzz_${harness}.cc replay_driver.cc)
    target_link_libraries(${target} PRIVATE serl_io_sanitized ${deps} serl_build_options)
    target_compile_definitions(${target} PRIVATE SERL_SOURCE_DATA_DIR="${serl_data}")
    add_test(NAME sanitized_fuzz_${harness}
             COMMAND ${target} -runs=${SERL_FUZZ_RUNS} ${serl_fuzz_corpus_${harness}})
    set_tests_properties(sanitized_fuzz_${harness} PROPERTIES LABELS "fuzz;sanitize" TIMEOUT 300)
  endforeach()
endif()
