# GoogleTest executables inside PETSc; verification tests also run on 2 MPI ranks.
add_library(test_support STATIC support/Scene.cpp support/main.cpp)
target_link_libraries(test_support PUBLIC holdfast_app GTest::gtest)
target_compile_definitions(test_support PUBLIC HOLDFAST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

function(holdfast_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE test_support)
endfunction()

# The same executable as a 1-rank test `name` and a 2-rank test `name_2ranks`.
function(holdfast_mpi_test name exe)
  add_test(NAME ${name} COMMAND ${exe} ${ARGN} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  add_test(NAME ${name}_2ranks COMMAND ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe $<TARGET_FILE:${exe}> ${ARGN}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endfunction()

holdfast_test(unit_closures unit/test_closures.cpp unit/test_granular_closures.cpp unit/test_rolling_frame.cpp
              unit/test_line_search.cpp unit/test_divergence.cpp unit/test_stress_velocity.cpp
              unit/test_slsc.cpp unit/test_courant.cpp unit/test_solver_defaults.cpp
              unit/test_pc_reuse.cpp unit/test_newton_step_limit.cpp unit/test_linear_stall.cpp)
add_test(NAME unit_closures COMMAND unit_closures)

holdfast_test(verify_jacobian verification/test_jacobian.cpp)
holdfast_mpi_test(jacobian verify_jacobian)

holdfast_test(verify_mms verification/test_mms.cpp)
add_test(NAME mms COMMAND verify_mms WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

holdfast_test(verify_tank verification/test_tank.cpp)
holdfast_mpi_test(tank_at_rest verify_tank)

holdfast_test(verify_dambreak verification/test_dambreak.cpp)
add_test(NAME dambreak COMMAND verify_dambreak WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME dambreak_2ranks COMMAND ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe $<TARGET_FILE:verify_dambreak>
         --gtest_filter=*TwoRanks* WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

add_test(NAME cli COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.py $<TARGET_FILE:holdfast>
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME cavity_ghia COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cavity.py
         $<TARGET_FILE:holdfast> ${CMAKE_SOURCE_DIR} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME schur_scaling COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_schur_scaling.py
         $<TARGET_FILE:holdfast> WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME dambreak_3d_2ranks COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_scene3d.py
         $<TARGET_FILE:holdfast> ${CMAKE_SOURCE_DIR} ${MPIEXEC_EXECUTABLE} dam-break-3d 0.06 --front 0.057
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

add_test(NAME restart COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_restart.py $<TARGET_FILE:holdfast>
         ${CMAKE_SOURCE_DIR} ${MPIEXEC_EXECUTABLE} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

add_test(NAME fuzz_options COMMAND ${CMAKE_SOURCE_DIR}/scripts/fuzz_options --cases 40 --seed 7 --limit 120
         --exe $<TARGET_FILE:holdfast> --out ${CMAKE_BINARY_DIR}/out/test_fuzz WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

holdfast_test(verify_simple verification/test_simple.cpp)
holdfast_mpi_test(simple_vs_newton verify_simple)
add_test(NAME partitioners_2ranks COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_partitioners.py
         $<TARGET_FILE:holdfast> ${CMAKE_SOURCE_DIR} ${MPIEXEC_EXECUTABLE} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

holdfast_test(verify_integrators verification/test_integrators.cpp)
add_test(NAME integrators COMMAND verify_integrators WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME integrators_2ranks COMMAND ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe $<TARGET_FILE:verify_integrators>
         --gtest_filter=*Ida* WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

holdfast_test(verify_displacement verification/test_displacement.cpp)
add_test(NAME displacement COMMAND verify_displacement WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

holdfast_test(verify_granular verification/test_granular.cpp)
add_test(NAME granular COMMAND verify_granular WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

holdfast_test(verify_porous verification/test_porous.cpp)
add_test(NAME porous COMMAND verify_porous WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME porous_2ranks COMMAND ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe $<TARGET_FILE:verify_porous>
         --gtest_filter=*Channel*:*Tank* WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
# thesis 2.3.5 on a coarse mesh: runs through, water volume int n c dV to 1e-3 (issue 4, case 9)
add_test(NAME porous_dambreak_3d_2ranks COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_scene3d.py
         $<TARGET_FILE:holdfast> ${CMAKE_SOURCE_DIR} ${MPIEXEC_EXECUTABLE} porous-dam-break-3d 0.05 --drift 1e-3
         -dm_plex_box_faces 12,6,6 WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME layering COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_layering.py ${CMAKE_SOURCE_DIR})

holdfast_test(verify_pressure_level verification/test_pressure_level.cpp)
holdfast_mpi_test(pressure_level verify_pressure_level)

holdfast_test(verify_bingham verification/test_bingham.cpp)
holdfast_mpi_test(bingham verify_bingham)

holdfast_test(verify_hold verification/test_hold.cpp)
add_test(NAME hold COMMAND verify_hold WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME hold_2ranks COMMAND ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe $<TARGET_FILE:verify_hold>
         --gtest_filter=-*Sliding* WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

# Benchmarks (not tests): the Jacobian's cost in residuals, for issue 13's target.
add_executable(jacobian_cost bench/jacobian_cost.cpp)
target_link_libraries(jacobian_cost PRIVATE holdfast_app)

# `ctest -j2` runs two 1-rank tests side by side; a test that starts two ranks (or spawns mpiexec) takes both
# slots, so no test runs oversubscribed beside another. The costs start the longest tests first.
set_tests_properties(jacobian_2ranks tank_at_rest_2ranks dambreak_2ranks dambreak_3d_2ranks restart
                     simple_vs_newton_2ranks partitioners_2ranks integrators_2ranks porous_2ranks
                     porous_dambreak_3d_2ranks pressure_level_2ranks bingham_2ranks hold_2ranks PROPERTIES PROCESSORS 2)
set_tests_properties(restart granular PROPERTIES COST 250)
set_tests_properties(cavity_ghia hold hold_2ranks PROPERTIES COST 150)
