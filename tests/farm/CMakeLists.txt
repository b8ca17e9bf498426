# tests/farm — end-to-end farm tests of the md3render executable (shell scripts run by ctest):
#   farm.kill   SIGKILL a batch mid-frame, resume, frames identical to a clean render
#   farm.slurm  a real single-node Slurm cluster (munged + slurmctld + slurmd on loopback): job array,
#               one task failing with 75 and being requeued, frames identical to a local render
# Both exit 77 (skipped) when what they need is missing (the render command, idiff, Slurm, root).
if(TARGET md3render)
  add_test(NAME farm.kill
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_test.sh $<TARGET_FILE:md3render>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/kill)
  set_tests_properties(farm.kill PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS farm)
  add_test(NAME farm.slurm
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:md3render>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm)
  set_tests_properties(farm.slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS "farm;slurm" RUN_SERIAL TRUE)
endif()
