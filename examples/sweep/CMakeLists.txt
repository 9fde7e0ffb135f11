# The sweep arena (X-Magical-style SweepToTop on Box2D) and the udil-sweep program.
find_package(box2d CONFIG REQUIRED)

# The environment headers: link this to include "sweep/environment.hpp" and friends.
add_library(udil_sweep INTERFACE)
target_include_directories(udil_sweep INTERFACE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(udil_sweep INTERFACE udil::udil box2d::box2d)

add_executable(udil-sweep udil_sweep.cpp)
target_link_libraries(udil-sweep PRIVATE udil_sweep udil_examples_common)

# udil-sweep-imitate: one body learns from another's demonstrations (UDIL, ablations, baselines).
add_executable(udil-sweep-imitate udil_sweep_imitate.cpp)
target_link_libraries(udil-sweep-imitate PRIVATE udil_sweep udil_examples_common)
target_compile_definitions(udil-sweep-imitate PRIVATE UDIL_SWEEP_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
if(UDIL_BUILD_TESTS)
  # End to end: the Gripper's embedding (the 9 block dimensions) drives a short Longstick run.
  add_test(NAME sweep_imitate_smoke
           COMMAND udil-sweep-imitate --expert gripper --learner longstick --method goal --steps 1500
                   --eval-interval 500 --eval-episodes 2 --hidden 32)
  # The adversarial UDIL with the shared D and g options (common/adversarial_options.hpp).
  add_test(NAME sweep_imitate_udil_smoke
           COMMAND udil-sweep-imitate --expert gripper --learner longstick --method udil --steps 1500
                   --eval-interval 500 --eval-episodes 2 --hidden 16
                   --discriminator-input standardized-difference --time-in-embedding
                   --encoder-every 1 --decorrelation 1 --expert-subsampling 1)
  set_tests_properties(sweep_imitate_udil_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "method udil.*steps +1500 +score")
  # g started at the oracle's map: before its first update (the warm-up is 1000 env steps) W is the
  # 9 x 16 selection, |W| = 3; with standardised g inputs the start is refused.
  add_test(NAME sweep_imitate_encoder_from_oracle
           COMMAND udil-sweep-imitate --method udil --encoder-from-oracle --steps 300
                   --eval-interval 300 --eval-episodes 1 --hidden 16 --discriminator-hidden 16)
  set_tests_properties(sweep_imitate_encoder_from_oracle PROPERTIES
    PASS_REGULAR_EXPRESSION "\\|W\\| of g 3\\.000")
  # Several starts are for the adversarial methods; a goal distance refuses them.
  add_test(NAME sweep_imitate_goal_refuses_prune_pool
           COMMAND udil-sweep-imitate --method goal --prune-pool 2 --steps 10)
  set_tests_properties(sweep_imitate_goal_refuses_prune_pool PROPERTIES
    PASS_REGULAR_EXPRESSION "--prune-pool: for the adversarial methods only")
  add_test(NAME sweep_imitate_encoder_from_oracle_needs_raw_inputs
           COMMAND udil-sweep-imitate --encoder-from-oracle --standardize-encoder-inputs --steps 10)
  set_tests_properties(sweep_imitate_encoder_from_oracle_needs_raw_inputs PROPERTIES
    PASS_REGULAR_EXPRESSION "--encoder-from-oracle: only with --method udil and raw g inputs")
  # g limited to each entry's counterpart in the shared layout: started at the oracle's map it is
  # the same 9 x 16 selection; other methods refuse the option.
  add_test(NAME sweep_imitate_encoder_support
           COMMAND udil-sweep-imitate --method udil --encoder-support counterpart --encoder-from-oracle
                   --steps 300 --eval-interval 300 --eval-episodes 1 --hidden 16
                   --discriminator-hidden 16)
  set_tests_properties(sweep_imitate_encoder_support PROPERTIES
    PASS_REGULAR_EXPRESSION "\\|W\\| of g 3\\.000")
  # The states-only ablation trains g too, so it takes the support.
  add_test(NAME sweep_imitate_encoder_support_states
           COMMAND udil-sweep-imitate --method udil-states --encoder-support counterpart
                   --steps 300 --eval-interval 300 --eval-episodes 1 --hidden 16
                   --discriminator-hidden 16)
  set_tests_properties(sweep_imitate_encoder_support_states PROPERTIES
    PASS_REGULAR_EXPRESSION "method udil-states.*steps +300 +score")
  add_test(NAME sweep_imitate_encoder_support_needs_udil
           COMMAND udil-sweep-imitate --method udil-oracle --encoder-support embedded --steps 10)
  set_tests_properties(sweep_imitate_encoder_support_needs_udil PROPERTIES
    PASS_REGULAR_EXPRESSION "--encoder-support: only with --method udil")
  add_test(NAME sweep_imitate_gwil_smoke
           COMMAND udil-sweep-imitate --expert gripper --learner longstick --method gwil --steps 600
                   --eval-interval 300 --eval-episodes 2 --hidden 16)
  add_test(NAME sweep_imitate_reward_smoke
           COMMAND udil-sweep-imitate --learner gripper --method reward-dense --steps 600
                   --eval-interval 300 --eval-episodes 2 --hidden 16)
  # TD3 on the arena's reward (as the goal methods) stopped and continued from its checkpoint
  # writes the uninterrupted run's CSV; the first part stops at 1500, after its checkpoint at 1000.
  add_test(NAME sweep_imitate_reward_resume
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-sweep-imitate>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/resume_reward_test
                   "-DARGS=--learner;longstick;--method;reward;--hidden;16;--eval-interval;1000;--eval-episodes;2"
                   -DPART_STEPS=1500
                   -P ${PROJECT_SOURCE_DIR}/tests/run_resume.cmake)
  set_tests_properties(sweep_imitate_reward_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "method reward-dense.*steps +600 +score")
  set_tests_properties(sweep_imitate_gwil_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "method gwil.*steps +600 +score")
  set_tests_properties(sweep_imitate_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "embedding of 9 dimensions: 2 3 4 5 6 7 13 14 15\n.*steps +1500 +score")
endif()
