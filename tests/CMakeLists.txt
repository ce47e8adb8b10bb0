# Unit tests (GoogleTest), command-line tests (tests/cli/expect.cmake) and
# visual regression (tests/visual). Run with: ctest --test-dir build
find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest executable per module.
# MPI: the test uses distributed objects; its main initializes MPI.
function(heartloop_unit_test name)
  cmake_parse_arguments(ARG "MPI" "" "SOURCES;LIBRARIES;DEALII" ${ARGN})
  if(ARG_MPI)
    add_executable(${name} ${ARG_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/support/mpi_test_main.cc)
    heartloop_setup_dealii_target(${name})
    target_link_libraries(${name} ${ARG_LIBRARIES} GTest::gtest)
  elseif(ARG_DEALII)
    add_executable(${name} ${ARG_SOURCES})
    heartloop_setup_dealii_target(${name})
    target_link_libraries(${name} ${ARG_LIBRARIES} GTest::gtest_main)
  else()
    add_executable(${name} ${ARG_SOURCES})
    heartloop_setup_plain_target(${name})
    target_link_libraries(${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest_main)
  endif()
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                       PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endfunction()

heartloop_unit_test(circulation_tests DEALII ON
  SOURCES circulation/chamber_elastance_test.cc
          circulation/valve_test.cc
          circulation/closed_loop_circulation_test.cc
          circulation/state_file_test.cc
          circulation/trace_csv_test.cc
          circulation/ventricle_biomarkers_test.cc
          circulation/ventricle_emulator_test.cc
  LIBRARIES heartloop_circulation heartloop_analysis)

heartloop_unit_test(numerics_tests DEALII ON
  SOURCES numerics/newton_solver_test.cc numerics/anderson_acceleration_test.cc
  LIBRARIES heartloop_numerics)
heartloop_unit_test(numerics_mpi_tests MPI
  SOURCES numerics/cell_scatter_test.cc numerics/ghost_import_test.cc
  LIBRARIES heartloop_numerics)
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec REQUIRED)
add_test(NAME numerics_mpi.two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:numerics_mpi_tests>)
set_tests_properties(numerics_mpi.two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

heartloop_unit_test(core_tests DEALII ON
  SOURCES core/scene_test.cc core/progress_reporter_test.cc core/binary_archive_test.cc
  LIBRARIES heartloop_core)

heartloop_unit_test(geometry_tests MPI
  SOURCES geometry/geometry_test.cc geometry/tetrahedral_import_test.cc
          geometry/coarse_cell_ordering_test.cc
  LIBRARIES heartloop_fibers heartloop_geometry heartloop_coarse_cell_ordering_override ${CMAKE_DL_LIBS})
# The same tests on two ranks (the finest mesh only on one, for time).
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec REQUIRED)
add_test(NAME geometry.two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:geometry_tests>
                 --gtest_filter=-*HalfEllipsoid*)
set_tests_properties(geometry.two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

heartloop_unit_test(ep_tests
  SOURCES ep/ttp06_test.cc ep/ttp06_kernel_test.cc
  LIBRARIES heartloop_ionic)

heartloop_unit_test(mechanics_material_tests DEALII ON
  SOURCES mechanics/material_test.cc mechanics/holzapfel_ogden_test.cc
          mechanics/viscous_stress_test.cc
  LIBRARIES heartloop_mechanics)
heartloop_unit_test(generalized_alpha_tests
  SOURCES numerics/generalized_alpha_test.cc)
heartloop_unit_test(arostica2025_tests
  SOURCES verification/bestel_inputs_test.cc
  LIBRARIES heartloop_arostica2025)
heartloop_unit_test(cell_tangent_tests DEALII ON
  SOURCES mechanics/cell_tangent_test.cc
  LIBRARIES heartloop_mechanics)

heartloop_unit_test(activation_tests DEALII ON
  SOURCES activation/activation_test.cc
  LIBRARIES heartloop_activation)

heartloop_unit_test(render_tests
  SOURCES render/axis_ticks_test.cc render/image_comparison_test.cc
          render/figure_renderer_test.cc render/colormap_test.cc
          render/surface_renderer_test.cc
  LIBRARIES heartloop_render)

# Under sanitizers (scripts/sanitize.sh), render_tests' part without OSMesa.
if(HEARTLOOP_SANITIZE OR HEARTLOOP_FUZZ)
  heartloop_unit_test(render_core_tests
    SOURCES render/axis_ticks_test.cc render/image_comparison_test.cc render/colormap_test.cc
    LIBRARIES heartloop_render_core)
endif()

heartloop_unit_test(fibers_tests DEALII ON
  SOURCES fibers/fibers_test_main.cc
          fibers/frame_rotation_test.cc
          fibers/fiber_parameters_test.cc
          fibers/laplace_solver_test.cc
          fibers/fiber_generator_test.cc
  LIBRARIES heartloop_fibers)

# The fiber field on two MPI ranks against each rank alone (MPI_COMM_SELF).
add_executable(fibers_mpi_tests fibers/fibers_test_main.cc fibers/fibers_mpi_test.cc)
heartloop_setup_dealii_target(fibers_mpi_tests)
target_link_libraries(fibers_mpi_tests heartloop_fibers GTest::gtest)
find_program(MPIEXEC_FOR_TESTS mpirun REQUIRED)
add_test(NAME fibers.mpi_two_ranks
         COMMAND ${MPIEXEC_FOR_TESTS} -np 2 --oversubscribe $<TARGET_FILE:fibers_mpi_tests>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(fibers.mpi_two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

heartloop_unit_test(monodomain_tests MPI
  SOURCES ep/monodomain_test.cc ep/fast_layer_test.cc ep/conduction_velocity_test.cc
          ep/diffusion_assembler_test.cc
  LIBRARIES heartloop_verification)

# The coarsest Niederer slab on two MPI ranks against each rank alone.
add_executable(monodomain_mpi_tests ep/monodomain_mpi_test.cc support/mpi_test_main.cc)
heartloop_setup_dealii_target(monodomain_mpi_tests)
target_link_libraries(monodomain_mpi_tests heartloop_verification GTest::gtest)
add_test(NAME monodomain.two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:monodomain_mpi_tests>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(monodomain.two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Land 2015 benchmark geometry, fibers and probes; the same on two ranks.
heartloop_unit_test(land2015_geometry_tests MPI
  SOURCES mechanics/land2015_test.cc
  LIBRARIES heartloop_verification)
add_test(NAME land2015_geometry.two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:land2015_geometry_tests>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(land2015_geometry.two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

heartloop_unit_test(arostica2025_benchmark_tests MPI
  SOURCES verification/arostica2025_test.cc
  LIBRARIES heartloop_verification)
add_test(NAME arostica2025_benchmark.two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:arostica2025_benchmark_tests>
                 --gtest_filter=Arostica2025Run.*)
set_tests_properties(arostica2025_benchmark.two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

heartloop_unit_test(elastodynamics_tests MPI
  SOURCES mechanics/elastodynamics_test.cc
  LIBRARIES heartloop_mechanics heartloop_io)
add_test(NAME elastodynamics.two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:elastodynamics_tests>)
set_tests_properties(elastodynamics.two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

heartloop_unit_test(mechanics_solver_tests MPI
  SOURCES mechanics/mechanics_solver_test.cc
  LIBRARIES heartloop_mechanics)
add_test(NAME mechanics_solver.two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:mechanics_solver_tests>)
set_tests_properties(mechanics_solver.two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

heartloop_unit_test(coupling_tests MPI
  SOURCES coupling/volume_constraint_test.cc coupling/deformation_recovery_test.cc
          coupling/point_transfer_test.cc
  LIBRARIES heartloop_coupling heartloop_verification)
add_test(NAME coupling.two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:coupling_tests>)
set_tests_properties(coupling.two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
heartloop_unit_test(electromechanics_tests MPI
  SOURCES coupling/electromechanics_test.cc coupling/reference_configuration_test.cc
  LIBRARIES heartloop_coupling heartloop_wall_analysis heartloop_app_scene)
add_test(NAME electromechanics.two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:electromechanics_tests>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(electromechanics.two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
# The coupled model's integration test on 4 ranks too (oversubscribed here:
# correctness, not speed): blood conserved, constraints met, the replicated
# 0D state the same on every rank.
add_test(NAME electromechanics.four_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 4 --oversubscribe $<TARGET_FILE:electromechanics_tests>
                 --gtest_filter=Electromechanics.ShortCoupledRunMeetsConstraintsAndConservesBlood
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(electromechanics.four_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The sawtooth test: 40 coupled steps of the demo, on two ranks only.
add_executable(sawtooth_tests coupling/sawtooth_test.cc ${CMAKE_CURRENT_SOURCE_DIR}/support/mpi_test_main.cc)
heartloop_setup_dealii_target(sawtooth_tests)
target_link_libraries(sawtooth_tests heartloop_coupling heartloop_analysis heartloop_app_scene GTest::gtest)
add_test(NAME coupling.sawtooth_two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:sawtooth_tests>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(coupling.sawtooth_two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Land 2015 Problem 1 on a coarse Q2 beam (regression band, scenes); the
# same on two ranks, where it also compares all ranks against one.
heartloop_unit_test(land2015_benchmark_tests MPI
  SOURCES mechanics/land2015_benchmark_test.cc
  LIBRARIES heartloop_verification heartloop_mechanics)
add_test(NAME land2015_benchmark.two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:land2015_benchmark_tests>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(land2015_benchmark.two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The surface VTU writer and reader (solver/io), no deal.II.
heartloop_unit_test(io_tests
  SOURCES io/surface_vtu_test.cc
  LIBRARIES heartloop_io)
# The nodal VTU of distributed fields against deal.II's DataOut, 1 and 2 ranks.
heartloop_unit_test(io_mpi_tests MPI
  SOURCES io/nodal_vtu_test.cc
  LIBRARIES heartloop_io_parallel heartloop_io)
add_test(NAME io_mpi.two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:io_mpi_tests>)
set_tests_properties(io_mpi.two_ranks PROPERTIES LABELS "unit;mpi"
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# Saved states and run folders written and read back (app/outputs).
heartloop_unit_test(outputs_tests DEALII ON
  SOURCES outputs/saved_state_test.cc outputs/report_test.cc
  LIBRARIES heartloop_app_outputs)

# The replay's script and event parsing (app/replay); no OpenGL context.
heartloop_unit_test(replay_tests DEALII ON
  SOURCES replay/replay_script_test.cc
  LIBRARIES heartloop_app_replay)
heartloop_unit_test(http_tests
  SOURCES replay/http_request_reader_test.cc
  LIBRARIES heartloop_app_http)

# ctest counts the ranks of a directory's MPI tests (label mpi; four for
# *four_ranks and *np4, one for *np1): with -j 2, a two-rank test then runs
# alone instead of beside another, where four ranks would spin in OpenMPI's
# busy waits on two cores (side by side, electromechanics.two_ranks and
# coupling.sawtooth_two_ranks took 610 and 520 s, against 336 and 302 s).
function(heartloop_count_mpi_ranks)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(test ${tests})
    get_test_property(${test} LABELS labels)
    if(labels MATCHES "mpi")
      set(ranks 2)
      if(test MATCHES "four_ranks|np4$")
        set(ranks 4)
      elseif(test MATCHES "np1$")
        set(ranks 1)
      endif()
      set_tests_properties(${test} PROPERTIES PROCESSORS ${ranks})
    endif()
  endforeach()
endfunction()
heartloop_count_mpi_ranks()

add_subdirectory(cli)
add_subdirectory(visual)
add_subdirectory(browser)
if(HEARTLOOP_FUZZ)
  add_subdirectory(fuzz)
endif()

# Formatting is checked, never done by hand: `cmake --build build --target indent`.
if(CLANG_FORMAT)
  add_test(NAME format.clang_format
           COMMAND ${CLANG_FORMAT} --dry-run -Werror ${HEARTLOOP_SOURCES})
  set_tests_properties(format.clang_format PROPERTIES LABELS format)
endif()

# Layering: no #include across a forbidden boundary (rules table at the top of
# tests/layering.cmake); and the check itself fails on a fixture of violations.
add_test(NAME layering
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake)
set_tests_properties(layering PROPERTIES LABELS unit)
add_test(NAME layering.fails_on_violation
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_BINARY_DIR}/layering_fixture
                 -DWRITE_FIXTURE=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/layering.cmake)
set_tests_properties(layering.fails_on_violation PROPERTIES LABELS unit
  PASS_REGULAR_EXPRESSION [=[app/commands/c[.]cc:2: includes app/main[.]cc [(].*app/scene/s[.]h:2: includes app/run/r[.]h [(].*render/core/x[.]h:1: includes solver/core/units[.]h [(]render/[*][*] never.*render/core/x[.]h:2: includes render/backends/png_file[.]h [(]render/core/.*render/core/x[.]h:3: includes <GL/gl[.]h> [(].*render/core/x[.]h:4: includes [.][.]/[.][.]/solver/core/units[.]h [(]render/[*][*] never.*solver/ep/e[.]h:1: includes solver/coupling/c[.]h [(].*solver/io/i[.]h:1: includes solver/core/units[.]h [(].*layering: 8 include[(]s[)]]=]
  FAIL_REGULAR_EXPRESSION [=[render/core/ok[.]h:|solver/verification/v[.]h:|app/main[.]cc:|app/commands/c[.]cc:1:|app/scene/s[.]h:1:]=])
