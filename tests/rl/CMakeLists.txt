# Reinforcement learning: buffer, wrappers, checkpoints, evaluation, logs, TD3, SAC, DacLearner.
udil_add_test(NAME rl_tests
  SOURCES replay_buffer_test.cpp wrappers_test.cpp checkpoint_test.cpp evaluation_test.cpp
          training_log_test.cpp td3_test.cpp sac_test.cpp dac_learner_test.cpp schedule_test.cpp)
target_include_directories(rl_tests PRIVATE ${PROJECT_SOURCE_DIR}/examples)

# End-to-end: TD3 solves point-mass reaching.
udil_add_test(NAME rl_td3_learns SOURCES td3_learning_test.cpp LABELS long TIMEOUT 120)
target_include_directories(rl_td3_learns PRIVATE ${PROJECT_SOURCE_DIR}/examples)
udil_add_test(NAME rl_sac_learns SOURCES sac_learning_test.cpp LABELS long TIMEOUT 120)
target_include_directories(rl_sac_learns PRIVATE ${PROJECT_SOURCE_DIR}/examples)

udil_add_compile_fail_test(NAME rl_wrapper_needs_environment SOURCE wrapper_of_non_environment.cpp
  REGEX "udil::Environment: the type must have `Observation reset")
udil_add_compile_fail_test(NAME rl_evaluate_needs_environment SOURCE evaluate_non_environment.cpp
  REGEX "udil::Environment: the type must have `Observation reset")
udil_add_compile_fail_test(NAME rl_run_agent_needs_environment SOURCE run_agent_non_environment.cpp
  REGEX "udil::Environment: the type must have `Observation reset")
udil_add_compile_fail_test(NAME rl_train_agent_needs_environment SOURCE train_agent_non_environment.cpp
  REGEX "udil::Environment: the type must have `Observation reset")
udil_add_compile_fail_test(NAME rl_dac_learner_needs_environment SOURCE dac_learner_non_environment.cpp
  REGEX "udil::Environment: the type must have `Observation reset")

# End-to-end imitation on the point-mass toys (same domain; cross domain with learned vs frozen g).
# One executable, two CTest entries so each stays well under two minutes.
udil_add_test(NAME rl_dac_learns SOURCES dac_learning_test.cpp LABELS long TIMEOUT 200)
target_include_directories(rl_dac_learns PRIVATE ${PROJECT_SOURCE_DIR}/examples)
set_tests_properties(rl_dac_learns PROPERTIES ENVIRONMENT GTEST_FILTER=DacLearning.SameDomain*)
add_test(NAME rl_dac_cross_domain COMMAND rl_dac_learns WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(rl_dac_cross_domain PROPERTIES LABELS long TIMEOUT 200
                     ENVIRONMENT GTEST_FILTER=DacLearning.CrossDomainReaches*)
add_test(NAME rl_dac_mixing_map COMMAND rl_dac_learns WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(rl_dac_mixing_map PROPERTIES LABELS long TIMEOUT 300
                     ENVIRONMENT GTEST_FILTER=DacLearning.CrossDomainLearns*)
