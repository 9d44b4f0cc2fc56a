find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests (GoogleTest), one executable for the module tests.
file(GLOB SPALL_UNIT_TESTS CONFIGURE_DEPENDS unit/*.cc)
add_executable(unit_tests ${SPALL_UNIT_TESTS} test_main.cc)
target_link_libraries(unit_tests spall_lib GTest::gtest)
deal_ii_setup_target(unit_tests)
target_compile_definitions(unit_tests PRIVATE
  SPALL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPALL_UNIT_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/unit_output")
gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Scene tests: the GoogleTest files of FOLDER, which run scenes of FOLDER through the
# library and assert numbers, as FOLDER_tests with label LABEL (further test properties
# after it).
function(add_scene_tests folder label)
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.cc)
  add_executable(${folder}_tests ${sources} test_main.cc)
  target_link_libraries(${folder}_tests spall_lib GTest::gtest)
  target_compile_definitions(${folder}_tests PRIVATE
    SPALL_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/${folder}"
    SPALL_TEST_OUTPUT="${CMAKE_CURRENT_BINARY_DIR}/${folder}_output")
  deal_ii_setup_target(${folder}_tests)
  gtest_discover_tests(${folder}_tests PROPERTIES LABELS ${label} ${ARGN} DISCOVERY_TIMEOUT 60)
endfunction()

# Verification tests: small scenes, seconds each.
add_scene_tests(verification verification)

# Every shipped scene must parse and build.
file(GLOB_RECURSE SPALL_SCENES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/prm/*.prm ${PROJECT_SOURCE_DIR}/examples/*.prm)
# Calibration inputs and results are not scenes (the calibration test reads the input;
# examples/calibration includes the result).
list(FILTER SPALL_SCENES EXCLUDE REGEX "/prm/calibration/")
foreach(scene ${SPALL_SCENES})
  file(RELATIVE_PATH name ${PROJECT_SOURCE_DIR} ${scene})
  add_test(NAME "parses/${name}" COMMAND spall check ${scene})
  set_tests_properties("parses/${name}" PROPERTIES LABELS unit)
  # ... and `spall study sweep` runs it ([study]).
  add_test(NAME "study/${name}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_scene.sh $<TARGET_FILE:spall> ${scene}
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_output/study_scene/${name})
  set_tests_properties("study/${name}" PROPERTIES LABELS verification)
endforeach()

# Long validation runs (label validation, in the CI command: the RC beam 8 minutes and
# the crushed tube 5 minutes, each on one core).
# The high COST makes ctest start them first, so that they run beside the short tests
# rather than after them.
add_scene_tests(validation validation TIMEOUT 3600 COST 10000)

# The distribution layer on two ranks (label mpi).
file(GLOB SPALL_MPI_TESTS CONFIGURE_DEPENDS mpi/*.cc)
add_executable(mpi_tests ${SPALL_MPI_TESTS} test_main.cc)
target_link_libraries(mpi_tests spall_lib GTest::gtest)
deal_ii_setup_target(mpi_tests)
add_test(NAME mpi/distribution
         COMMAND mpirun -np 2 --oversubscribe $<TARGET_FILE:mpi_tests>)
set_tests_properties(mpi/distribution PROPERTIES LABELS mpi TIMEOUT 120
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# np = 2 and np = 3 (or the --ranks given first) against np = 1 (label mpi): same history
# to 1e-10, same counts (compare_runs.py). Three ranks see the sums whose result depends
# on the order of the ranks, which two cannot.
function(add_mpi_comparison name scene)
  add_test(NAME "mpi/same_result/${name}"
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/same_history.sh $<TARGET_FILE:spall>
                   ${PROJECT_SOURCE_DIR}/${scene} ${CMAKE_CURRENT_BINARY_DIR}/mpi_output/${name} ${ARGN})
  set_tests_properties("mpi/same_result/${name}" PROPERTIES LABELS mpi)
endfunction()
add_mpi_comparison(quickstart prm/quickstart.prm)
add_mpi_comparison(chain tests/verification/chain.prm)
add_mpi_comparison(oscillator tests/verification/oscillator.prm)
add_mpi_comparison(bonded_block tests/verification/bonded_block.prm)
add_mpi_comparison(spinning_block tests/mpi/spinning_block.prm --min-redistributions 50 --min-migrations 500)
add_mpi_comparison(cylinder tests/mpi/cylinder.prm)
add_mpi_comparison(l_block examples/packing/l_block.prm)
add_mpi_comparison(repartition tests/mpi/repartition.prm --min-repartitions 3)
add_mpi_comparison(tension tests/verification/tension.prm)
add_mpi_comparison(held_shear tests/mpi/held_shear.prm)
add_mpi_comparison(bar_wave tests/verification/bar_wave.prm)
add_mpi_comparison(cantilever_pulse tests/mpi/cantilever_pulse.prm)
add_mpi_comparison(wall_impact tests/verification/wall_impact.prm)
add_mpi_comparison(bar_vibration tests/verification/bar_clamped_vibration.prm)
add_mpi_comparison(rc_cube tests/mpi/rc_cube_spin.prm)
# Its axial columns are second order (1e-3 of the load): a node coordinate one ulp apart
# moves an element's axial force by E A ulp / l = 1e-7 N, and the axial waves it starts
# reach 1e-6 of the load. The solid's sums in the cells' global order
# (fem/global_cell_order.h) make them agree to 1e-15 at np = 2, 3 and 4 ([mpi]).
add_mpi_comparison(bar_weld tests/verification/bar_welded_cantilever.prm --ranks 2,3,4)
# DEs and an FE solid on one partition, repartitioned by their summed weights mid-run
# ([design]): np = 2 and np = 3 against np = 1, and the load of both parts balanced.
add_mpi_comparison(dem_and_solid tests/mpi/dem_and_solid.prm --min-repartitions 3 --max-imbalance 1.1)
# Bars and bond in a cracking slab: the bond's shares on the bars summed exactly ([mpi]);
# big enough (4934 DEs) for np = 4 too.
add_mpi_comparison(rc_slab_impact tests/mpi/rc_slab_impact.prm --ranks 2,3,4)
# The same slab repartitioned at every check: the bar nodes change owners and their new
# owners take their states over (BarPart::take_over), the bond links follow their DEs.
add_mpi_comparison(rc_slab_repartition tests/mpi/rc_slab_repartition.prm --ranks 2,3,4 --min-repartitions 3)
# A dense packing generated by the ranks together, layer by layer ([mpi]): the run, and
# the packing file byte for byte, the same at np = 2, 3 and 4 as at np = 1.
add_mpi_comparison(layered_packing tests/mpi/layered_packing.prm --ranks 2,3,4)
# A bar of FE, a coupling band, DEs and a band again, its partition cut through both
# bands and repartitioned ([coupling]): the band's system, gathered and solved on every
# rank, gives the same history at np = 2 and 3.
add_mpi_comparison(coupled_bar tests/mpi/coupled_bar.prm --min-repartitions 1)
# A bar bonded to the DEs and welded to the solid past the band, every part mass-damped:
# the bond, the tie's masses in the band's system and the DEs' damping on 2 and 3 ranks.
add_mpi_comparison(coupled_tie tests/verification/coupled_tie.prm)
# Rigid bodies in contact with the DEs ([impact]): the bodies' totals as exact sums.
add_mpi_comparison(sphere_on_block tests/verification/sphere_on_block.prm)
add_mpi_comparison(projectile_on_block tests/mpi/projectile_on_block.prm)
add_mpi_comparison(riera_block tests/verification/riera_block.prm)
add_mpi_comparison(box_on_fe_slab tests/mpi/box_on_fe_slab.prm)
add_mpi_comparison(de_block_on_fe_slab tests/verification/de_block_on_fe_slab.prm)
add_mpi_comparison(block_on_fe_slab tests/mpi/block_on_fe_slab.prm)
add_mpi_comparison(spheres_on_supported_block tests/mpi/spheres_on_supported_block.prm)
add_mpi_comparison(pad_block tests/verification/pad_block.prm)
# Shells ([shell]): owned and ghost cells computed in one order on every rank.
add_mpi_comparison(shell_roof tests/mpi/shell_roof.prm)
# The shell in contact: the DEs on a plate's cells, a platen and the folds on each other.
add_mpi_comparison(de_block_on_shell tests/mpi/de_block_on_shell.prm)
add_mpi_comparison(shell_tube_fold tests/mpi/shell_tube_fold.prm)
add_test(NAME mpi/same_packing/layered_packing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/same_packing.sh $<TARGET_FILE:spall>
                 ${PROJECT_SOURCE_DIR}/tests/mpi/layered_packing.prm ${CMAKE_CURRENT_BINARY_DIR}/mpi_output/same_packing 2,3,4)
set_tests_properties(mpi/same_packing/layered_packing PROPERTIES LABELS mpi TIMEOUT 300)

# The command line (label unit): every command's --help on standard output, status 0;
# defaults in their shortest exact form ([ux]).
add_test(NAME cli/help COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/help.sh $<TARGET_FILE:spall>)
set_tests_properties(cli/help PROPERTIES LABELS unit)

# A script of tests/cli/ run on the spall executable, with its label and time limit.
function(add_cli_test name script label timeout)
  add_test(NAME cli/${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${script} $<TARGET_FILE:spall> ${ARGN})
  set_tests_properties(cli/${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout})
endfunction()
# A run of more than a million steps is warned about ([ux]).
add_cli_test(long_run_warning long_run_warning.sh unit 180 ${CMAKE_CURRENT_BINARY_DIR}/cli_output/long_run)
# `spall check` prints the run's plan, its time step the run's ([ux]).
add_cli_test(check_plan check_plan.sh unit 120 ${PROJECT_SOURCE_DIR}/prm/quickstart.prm
             ${CMAKE_CURRENT_BINARY_DIR}/cli_output/check_plan)
# Under mpirun: too few DEs a rank for the ranks to pay are warned about ([ux]).
add_cli_test(few_des_per_rank few_des_per_rank.sh mpi 120 ${PROJECT_SOURCE_DIR})
# `spall report` draws a run's history and damage ([ux]).
add_cli_test(report report.sh unit 120 ${PROJECT_SOURCE_DIR}/prm/quickstart.prm ${CMAKE_CURRENT_BINARY_DIR}/cli_output/report)

# No run overwrites an earlier one without --force. Each cli test has a directory of
# its own: one that removed cli_output/ removed the others' while they ran.
add_cli_test(refuses_to_overwrite no_overwrite.sh unit 120 ${CMAKE_CURRENT_SOURCE_DIR}/verification/bar_wave.prm
             ${CMAKE_CURRENT_BINARY_DIR}/cli_output/no_overwrite)

# Checkpoint and restart (labels verification, mpi): a run stopped by SIGTERM and
# resumed with --restart ends with the same history.csv and VTU bytes as one that was
# never stopped (cli/restart_same.sh).
function(add_restart_test name scene np label)
  add_test(NAME "restart/${name}/np${np}"
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart_same.sh $<TARGET_FILE:spall>
                   ${PROJECT_SOURCE_DIR}/${scene} ${CMAKE_CURRENT_BINARY_DIR}/restart_output/${name}_np${np} ${np})
  set_tests_properties("restart/${name}/np${np}" PROPERTIES LABELS ${label} TIMEOUT 300)
endfunction()
add_restart_test(held_shear tests/mpi/held_shear.prm 1 verification)
add_restart_test(held_shear tests/mpi/held_shear.prm 2 mpi)
add_restart_test(wall_impact tests/verification/wall_impact.prm 1 verification)
add_restart_test(repartition tests/mpi/repartition.prm 2 mpi)
add_restart_test(cantilever_pulse tests/mpi/cantilever_pulse.prm 2 mpi)
# The partition the DEs and the solid share, and the solid's state moved with it.
add_restart_test(dem_and_solid tests/mpi/dem_and_solid.prm 3 mpi)
# Bars and bond links: fibres, orientations, bond states (and on 2 ranks their owners).
add_restart_test(pull_out examples/rebar/pull_out.prm 1 verification)
add_restart_test(pull_out examples/rebar/pull_out.prm 2 mpi)
# A weld: the bar nodes that follow the FE block.
add_restart_test(bar_weld tests/verification/bar_welded_cantilever.prm 2 mpi)
# Bars, bond and DEs on three ranks whose cells are repartitioned at every check: each
# rank's file holds its share, and the restart finds the same owners ([mpi]).
add_restart_test(rc_slab_repartition tests/mpi/rc_slab_repartition.prm 3 mpi)
add_restart_test(layered_packing tests/mpi/layered_packing.prm 3 mpi)
# The coupling's forces of the step before (its trapezoidal work) and accounts ([coupling]).
add_restart_test(coupled_bar tests/mpi/coupled_bar.prm 1 verification)
add_restart_test(coupled_bar tests/mpi/coupled_bar.prm 3 mpi)
# The CG's warm start (the last correction) and the DEs' damped energy.
add_restart_test(coupled_tie tests/verification/coupled_tie.prm 2 mpi)
# A rigid body's state and the friction forces of its contacts with the DEs ([impact]).
add_restart_test(projectile_on_block tests/mpi/projectile_on_block.prm 1 verification)
add_restart_test(projectile_on_block tests/mpi/projectile_on_block.prm 3 mpi)
add_restart_test(riera_block tests/verification/riera_block.prm 2 mpi)
add_restart_test(box_on_fe_slab tests/mpi/box_on_fe_slab.prm 3 mpi)
add_restart_test(block_on_fe_slab tests/mpi/block_on_fe_slab.prm 3 mpi)
add_restart_test(spheres_on_supported_block tests/mpi/spheres_on_supported_block.prm 2 mpi)
add_restart_test(de_block_on_fe_slab tests/verification/de_block_on_fe_slab.prm 1 verification)
add_restart_test(pad_block tests/verification/pad_block.prm 2 mpi)
# The shell's cell states (stresses through the thickness, hourglass and drilling springs).
add_restart_test(shell_roof tests/mpi/shell_roof.prm 1 verification)
add_restart_test(shell_roof tests/mpi/shell_roof.prm 3 mpi)
# The friction forces of the self-contact (by mesh vertex) and of the DEs on the shell.
add_restart_test(shell_tube_fold tests/mpi/shell_tube_fold.prm 2 mpi)
add_restart_test(de_block_on_shell tests/verification/de_block_on_shell.prm 1 verification)
# spall study stability on the one-link oscillator: its limit is c_stab = 1 (label unit).
add_test(NAME cli/study_stability
         COMMAND spall study stability ${CMAKE_CURRENT_SOURCE_DIR}/verification/oscillator.prm
                 --output ${CMAKE_CURRENT_BINARY_DIR}/cli_output/study_stability --tolerance 0.005)
set_tests_properties(cli/study_stability PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "measured stability limit: c_stab = 1\\.00[0-4]")
# The shell's element step bounds the assembly's ([shell]): the measured limit lies in
# [1, 1.04) (1.016 when it was written).
add_test(NAME cli/shell_stability
         COMMAND spall study stability ${CMAKE_CURRENT_SOURCE_DIR}/mpi/shell_roof.prm
                 --output ${CMAKE_CURRENT_BINARY_DIR}/cli_output/shell_stability --tolerance 0.01 --largest-factor 2)
set_tests_properties(cli/shell_stability PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION "measured stability limit: c_stab = 1\\.0[0-3]")
# spall study sweep: table, plots, reuse, refusal, runs on two ranks (label mpi).
add_test(NAME cli/study_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_sweep.sh $<TARGET_FILE:spall>
                 ${CMAKE_CURRENT_SOURCE_DIR}/verification/oscillator.prm ${CMAKE_CURRENT_BINARY_DIR}/cli_output/study_sweep)
set_tests_properties(cli/study_sweep PROPERTIES LABELS mpi TIMEOUT 300)
add_test(NAME restart/options
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/restart_options.sh $<TARGET_FILE:spall>
                 ${CMAKE_CURRENT_SOURCE_DIR}/verification/bar_wave.prm ${CMAKE_CURRENT_BINARY_DIR}/restart_output/options)
set_tests_properties(restart/options PROPERTIES LABELS mpi TIMEOUT 300)
