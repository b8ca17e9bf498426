# tests/farm — end-to-end farm tests of the md3render executable (shell scripts run by ctest):
#   farm.kill   SIGKILL a batch mid-frame, resume, frames identical to a clean render
#   farm.slurm  a real single-node Slurm cluster (munged + slurmctld + slurmd on loopback): job array,
#               one task failing with 75 and being requeued, frames identical to a local render
#   farm.disk_full   render into a small tmpfs: ENOSPC names the file, exit 75, no temp file; resume completes
#   farm.concurrent  two batches write the same frames into one folder at once: never a partial frame
#   farm.slurm_faults  a task requeued and a task cancelled mid-frame; farm-status lists the missing frames; resubmit
#   farm.crowd_memory  a 64-character crowd's peak RSS against the bound docs/limits.md states
#   farm.soak        a 200-frame batch killed 20 times (seeded SIGKILL/SIGTERM) and resumed (scripts/soak.sh: 200 frames)
# All exit 77 (skipped) when what they need is missing (the render command, idiff, Slurm, root).
if(TARGET md3render)
  # Bit-exact EXR pixel comparison for the scripts (idiff takes most of a second per call).
  add_executable(exr_compare exr_compare.cpp)
  target_link_libraries(exr_compare PRIVATE md3r_output)
  set(_cmp "MD3R_EXR_COMPARE=$<TARGET_FILE:exr_compare>")
  add_test(NAME farm.kill
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_test.sh $<TARGET_FILE:md3render>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/kill)
  set_tests_properties(farm.kill PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS farm)
  add_test(NAME farm.slurm
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:md3render>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm)
  set_tests_properties(farm.slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 400 LABELS "farm;slurm" RUN_SERIAL TRUE)
  add_test(NAME farm.disk_full
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/disk_full_test.sh $<TARGET_FILE:md3render>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/disk_full)
  set_tests_properties(farm.disk_full PROPERTIES ENVIRONMENT "${_cmp}" SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS farm)
  add_test(NAME farm.concurrent
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/concurrent_test.sh $<TARGET_FILE:md3render>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/concurrent)
  set_tests_properties(farm.concurrent PROPERTIES ENVIRONMENT "${_cmp}" SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS farm)
  add_test(NAME farm.slurm_faults
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_faults_test.sh $<TARGET_FILE:md3render>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/slurm_faults)
  set_tests_properties(farm.slurm_faults PROPERTIES ENVIRONMENT "${_cmp}" SKIP_RETURN_CODE 77 TIMEOUT 400
                       LABELS "farm;slurm" RUN_SERIAL TRUE)
  add_test(NAME farm.crowd_memory
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/crowd_memory_test.sh $<TARGET_FILE:md3render>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/crowd)
  set_tests_properties(farm.crowd_memory PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS farm
                       ENVIRONMENT "$<$<BOOL:${MD3R_SANITIZE}>:MD3R_SANITIZED=1>")
  add_test(NAME farm.soak
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/soak_test.sh $<TARGET_FILE:md3render>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/soak 200 20 17)
  # Under the sanitizers every start of md3render costs seconds (the soak starts it ~25 times).
  if(MD3R_SANITIZE)
    set(_soak_timeout 900)
  else()
    set(_soak_timeout 300)
  endif()
  set_tests_properties(farm.soak PROPERTIES ENVIRONMENT "${_cmp}" SKIP_RETURN_CODE 77 TIMEOUT ${_soak_timeout} LABELS farm)
endif()
