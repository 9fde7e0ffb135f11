# The planar walker family (hopper, walker, cheetah) on Box2D, and the udil-walker program.
find_package(box2d CONFIG REQUIRED)

# The environment headers: anyone can link this to include "walker/environment.hpp".
add_library(udil_walker INTERFACE)
target_include_directories(udil_walker INTERFACE ${PROJECT_SOURCE_DIR}/examples)
target_link_libraries(udil_walker INTERFACE udil::udil box2d::box2d)

add_executable(udil-walker udil_walker.cpp)
target_link_libraries(udil-walker PRIVATE udil_walker udil_examples_common)

# udil-walker-imitate: one body learns from another's demonstrations (UDIL, ablations, GWIL).
add_executable(udil-walker-imitate udil_walker_imitate.cpp)
target_link_libraries(udil-walker-imitate PRIVATE udil_walker udil_examples_common)
target_compile_definitions(udil-walker-imitate
                           PRIVATE UDIL_WALKER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
if(UDIL_BUILD_TESTS)
  # End to end: the cheetah's embedding from its shipped demonstrations drives a short hopper run.
  add_test(NAME walker_imitate_smoke
           COMMAND udil-walker-imitate --expert cheetah --learner hopper --steps 1000
                   --eval-interval 1000 --eval-episodes 1 --hidden 16)
  set_tests_properties(walker_imitate_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "embedding \\(elbow\\) of 2 dimensions: torso_x fthigh_angle\n.*steps +1000 +distance")
  # The embedding-size and single-trajectory ablations, and a bad choice of embedding.
  add_test(NAME walker_imitate_ablation_smoke
           COMMAND udil-walker-imitate --expert hopper --learner cheetah --method udil-states
                   --embedding 2 --demo-count 1 --steps 1000 --eval-interval 1000
                   --eval-episodes 1 --hidden 16)
  set_tests_properties(walker_imitate_ablation_smoke PROPERTIES
    PASS_REGULAR_EXPRESSION "1 demonstrations.*embedding \\(2\\) of 2 dimensions: torso_x .*steps +1000 +distance")
  # Stopped at a checkpoint and continued = uninterrupted, with the non-default D input and g loss.
  add_test(NAME walker_imitate_resume
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker-imitate>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/resume_test
                   "-DARGS=--expert;hopper;--learner;hopper;--hidden;16;--eval-interval;1000;--eval-episodes;1;--discriminator-input;standardized-difference;--encoder-loss;non-saturating;--encoder-every;5"
                   -P ${PROJECT_SOURCE_DIR}/tests/run_resume.cmake)
  # Continued under another price on g, or another support of g: refused, or allowed and listed.
  set(changed_settings_args "--expert;hopper;--learner;hopper;--embedding;1;--hidden;16;--random-steps;500;--eval-interval;1000;--eval-episodes;1")
  add_test(NAME walker_imitate_changed_settings
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker-imitate>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/changed_settings_test
                   "-DARGS=${changed_settings_args}"
                   "-DCHANGE=--encoder-weight-decay;0.05" -DCHANGED=encoder_weight_decay
                   -P ${PROJECT_SOURCE_DIR}/tests/changed_settings.cmake)
  add_test(NAME walker_imitate_changed_encoder_support
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker-imitate>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/changed_support_test
                   "-DARGS=${changed_settings_args}"
                   "-DCHANGE=--encoder-support;counterpart" -DCHANGED=encoder_support
                   -P ${PROJECT_SOURCE_DIR}/tests/changed_settings.cmake)
  # g's support: a position entry on the positions and angles only (same-kind) or on its namesake
  # alone (counterpart); other methods refuse the option.
  foreach(support same-kind counterpart)
    add_test(NAME walker_imitate_encoder_support_${support}
             COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker-imitate>
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/encoder_support_${support}_test
                     -DSUPPORT=${support} -P ${PROJECT_SOURCE_DIR}/tests/walker_encoder_support.cmake)
  endforeach()
  add_test(NAME walker_imitate_encoder_support_needs_learned_g
           COMMAND udil-walker-imitate --method udil-oracle --encoder-support same-kind --steps 10)
  set_tests_properties(walker_imitate_encoder_support_needs_learned_g PROPERTIES
    PASS_REGULAR_EXPRESSION "--encoder-support: needs a learned g")
  # The best of several starts: the chosen candidate continued = the single run of its seed, and
  # stopped after the choice and continued = uninterrupted.
  add_test(NAME walker_imitate_candidates
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker-imitate>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/candidates_test -DCANDIDATES=2
                   -DCANDIDATE_STEPS=1000 -DSTEPS=2000 -DSEED=1
                   "-DARGS=--expert;hopper;--learner;hopper;--embedding;1;--hidden;16;--random-steps;500;--eval-interval;1000;--eval-episodes;1"
                   -P ${PROJECT_SOURCE_DIR}/tests/candidates.cmake)
  add_test(NAME walker_imitate_candidates_resume
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker-imitate>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/candidates_resume_test
                   "-DARGS=--expert;hopper;--learner;hopper;--embedding;1;--hidden;16;--random-steps;500;--eval-interval;1000;--eval-episodes;1;--candidates;2;--candidate-steps;1000"
                   -P ${PROJECT_SOURCE_DIR}/tests/run_resume.cmake)
  # g's prune pooled over two starts: the other start is the run of its seed without the prune,
  # and a run stopped before the prune continues with the same pool.
  set(prune_pool_args "--expert;hopper;--learner;hopper;--embedding;1;--hidden;16;--random-steps;500;--eval-interval;1000;--eval-episodes;1;--encoder-range;simplex;--encoder-every;5")
  add_test(NAME walker_imitate_prune_pool
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker-imitate>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/prune_pool_test "-DARGS=${prune_pool_args}"
                   -DPRUNE_STEP=1000 -P ${PROJECT_SOURCE_DIR}/tests/prune_pool.cmake)
  add_test(NAME walker_imitate_prune_pool_resume
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker-imitate>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/prune_pool_resume_test
                   "-DARGS=${prune_pool_args};--encoder-prune-step;1500;--prune-pool;2"
                   -P ${PROJECT_SOURCE_DIR}/tests/run_resume.cmake)
  add_test(NAME walker_imitate_candidates_not_gwil
           COMMAND udil-walker-imitate --method gwil --candidates 2 --steps 10)
  set_tests_properties(walker_imitate_candidates_not_gwil PROPERTIES
    PASS_REGULAR_EXPRESSION "--candidates: for the adversarial methods only")
  add_test(NAME walker_imitate_prune_pool_not_gwil
           COMMAND udil-walker-imitate --method gwil --prune-pool 2 --steps 10)
  set_tests_properties(walker_imitate_prune_pool_not_gwil PROPERTIES
    PASS_REGULAR_EXPRESSION "--prune-pool: for the adversarial methods only")
  # The same for GWIL (checkpoints at episode ends, as DAC's).
  add_test(NAME walker_imitate_gwil_resume
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker-imitate>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/resume_gwil_test
                   "-DARGS=--expert;cheetah;--learner;hopper;--method;gwil;--hidden;16;--eval-interval;1000;--eval-episodes;1"
                   -P ${PROJECT_SOURCE_DIR}/tests/run_resume.cmake)
  # A 1001 x 1001 coupling per episode: long under the sanitizers.
  set_tests_properties(walker_imitate_gwil_resume PROPERTIES LABELS long)
  # And for train-expert's TD3 (its per-episode log): the first part stops at 1500 env steps, after
  # its checkpoint at the episode end at 1000 (the run's last step is no checkpoint).
  add_test(NAME walker_train_expert_resume
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/resume_expert_test
                   "-DARGS=train-expert;--body;hopper;--hidden;16;16;--batch;32;--random-steps;500;--eval-episodes;1"
                   -DCSV_OPTION=--log -DPART_STEPS=1500 -DINTERVAL=500
                   -P ${PROJECT_SOURCE_DIR}/tests/run_resume.cmake)
  # train-expert continued under another TD3 batch: refused, or allowed and listed.
  add_test(NAME walker_train_expert_changed_settings
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/changed_settings_expert_test
                   "-DARGS=train-expert;--body;hopper;--hidden;16;16;--random-steps;500;--eval-episodes;1"
                   "-DCHANGE=--batch;16" -DCHANGED=batch_size -DCSV_OPTION=--log -DPART_STEPS=1500
                   -DINTERVAL=500 -P ${PROJECT_SOURCE_DIR}/tests/changed_settings.cmake)
  # Training episodes that end at a fall, into D's absorbing state: resumed = uninterrupted too
  # (the checkpoint falls at the first episode end after 1000 env steps).
  add_test(NAME walker_imitate_end_when_fallen_resume
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:udil-walker-imitate>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/resume_fallen_test -DRESUMED_AT=10[0-9][0-9]
                   "-DARGS=--expert;cheetah;--learner;hopper;--end-when-fallen;--hidden;16;--eval-interval;1000;--eval-episodes;1;--discriminator-input;standardized-difference;--time-in-embedding"
                   -P ${PROJECT_SOURCE_DIR}/tests/run_resume.cmake)
  add_test(NAME walker_imitate_end_when_fallen_not_gwil
           COMMAND udil-walker-imitate --method gwil --end-when-fallen --steps 10)
  set_tests_properties(walker_imitate_end_when_fallen_not_gwil PROPERTIES
    PASS_REGULAR_EXPRESSION "--end-when-fallen: gwil has no absorbing state")
  add_test(NAME walker_imitate_bad_embedding
           COMMAND udil-walker-imitate --embedding 2x --steps 10)
  set_tests_properties(walker_imitate_bad_embedding PROPERTIES
    PASS_REGULAR_EXPRESSION "--embedding: '2x' is not elbow, all or a positive number")
endif()
