# The experiment grid on a real single-node Slurm (tests/slurm/slurm_grid_test.sh): a job array of
# tiny runs with requeues mid-run and the dependent figures job. The set-up test installs Slurm and
# MUNGE when they are missing (as root; a skip otherwise). Both are labelled slurm; they need the
# Release programs and real daemons, so CI's sanitizer pass leaves them out.
add_test(NAME slurm_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_slurm.sh)
set_tests_properties(slurm_install PROPERTIES
  FIXTURES_SETUP slurm LABELS slurm TIMEOUT 900 SKIP_RETURN_CODE 77)
add_test(NAME slurm_grid
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_grid_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR})
# Its two cluster CPUs are this machine's: nothing else runs beside it.
set_tests_properties(slurm_grid PROPERTIES
  FIXTURES_REQUIRED slurm LABELS slurm TIMEOUT 180 SKIP_RETURN_CODE 77 PROCESSORS 2)
