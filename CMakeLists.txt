# heartloop: one executable, modules as libraries with one-way dependencies
#   app -> solver, render;  render never sees solver.
cmake_minimum_required(VERSION 3.13)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
deal_ii_initialize_cached_variables()

project(heartloop VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEARTLOOP_BUILD_TESTS "Build the tests" ON)
option(HEARTLOOP_BUILD_BENCHMARKS "Build the Google Benchmark kernels" ON)
option(HEARTLOOP_WERROR "Treat warnings as errors" OFF)
# The safety net (scripts/sanitize.sh, scripts/fuzz.sh; docs/verification.md):
# every target below built with AddressSanitizer and UndefinedBehaviorSanitizer,
# UB fatal; HEARTLOOP_FUZZ adds libFuzzer's coverage and the tests/fuzz targets.
# clang only, in a build folder of its own (build-sanitize).
option(HEARTLOOP_SANITIZE "Build with ASan + UBSan (clang)" OFF)
option(HEARTLOOP_FUZZ "Build the libFuzzer targets of tests/fuzz (clang, implies sanitizers)" OFF)
if(HEARTLOOP_SANITIZE OR HEARTLOOP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HEARTLOOP_SANITIZE/HEARTLOOP_FUZZ need clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Line tables only: symbolized reports at a fraction of -g's compile time.
  # deal.II's flags are gcc's: clang is told not to list the ones it lacks.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -gline-tables-only -Wno-unknown-warning-option)
  add_link_options(-fsanitize=address,undefined)
  if(HEARTLOOP_FUZZ)
    # Coverage for libFuzzer in every library; only tests/fuzz links its main.
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# VTK writes surface data (VTU); gmsh (the C++ API) builds the biventricular
# mesh; Eigen is installed by scripts/setup.sh for the mechanics to come.

set(HEARTLOOP_WARNINGS -Wall -Wextra -Wpedantic -Wshadow)
if(HEARTLOOP_WERROR)
  list(APPEND HEARTLOOP_WARNINGS -Werror)
endif()

# A target that includes deal.II headers: deal.II's flags (C++17), MPI.
function(heartloop_setup_dealii_target target)
  deal_ii_setup_target(${target})
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  target_compile_options(${target} PRIVATE ${HEARTLOOP_WARNINGS})
endfunction()

# A target free of deal.II. (deal_ii_initialize_cached_variables() empties
# CMAKE_CXX_FLAGS_RELEASE, so the optimization flags are set here.)
function(heartloop_setup_plain_target target)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
                                             POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  target_compile_options(${target} PRIVATE ${HEARTLOOP_WARNINGS}
    $<$<CONFIG:Release>:-O2 -DNDEBUG> $<$<CONFIG:Debug>:-O0 -g>)
endfunction()


# ---- solver -----------------------------------------------------------------
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOLegacy IOXML IOXMLParser)
add_library(heartloop_io STATIC solver/io/atomic_file.cc solver/io/binary_archive.cc solver/io/surface_vtu.cc solver/io/text_file.cc
                               solver/io/tetrahedral_grid.cc solver/io/vtk_array_types.cc solver/io/vtk_messages.cc solver/io/vtu_surface_reader.cc)
heartloop_setup_plain_target(heartloop_io)
target_link_libraries(heartloop_io PUBLIC VTK::CommonCore VTK::CommonDataModel VTK::IOLegacy VTK::IOXML VTK::IOXMLParser)
# The VTUs of distributed fields written by all ranks (MPI-IO, deal.II).
add_library(heartloop_io_parallel STATIC solver/io/nodal_vtu.cc)
heartloop_setup_dealii_target(heartloop_io_parallel)

# TTP06 ionic model (no deal.II). The many-cell kernel alone is built for the
# host's SIMD width; -fno-math-errno lets it call libmvec's vector exp/log.
add_library(heartloop_ionic STATIC
  solver/ep/ttp06_cell.cc
  solver/ep/ttp06_initializer.cc
  solver/ep/ttp06_kernel.cc
  solver/ep/ttp06_parameters.cc)
heartloop_setup_plain_target(heartloop_ionic)
target_link_libraries(heartloop_ionic PUBLIC heartloop_io nlohmann_json::nlohmann_json)
set_source_files_properties(solver/ep/ttp06_kernel.cc PROPERTIES
  COMPILE_OPTIONS "-O3;-march=native;-fno-math-errno")
# The monodomain matrices are rebuilt every mechanics step (MEF).
set_source_files_properties(solver/ep/diffusion_assembler.cc PROPERTIES
  COMPILE_OPTIONS "-O3;-march=native")

# RDQ18-ANN active force (paper Sec. 2.2.2); the weights ship in assets/.
add_library(heartloop_activation STATIC
  solver/activation/active_force_model.cc
  solver/activation/activation_parameters.cc
  solver/activation/calcium_transient.cc
  solver/activation/rdq18_ann.cc)
heartloop_setup_dealii_target(heartloop_activation)
target_link_libraries(heartloop_activation heartloop_core)
target_compile_definitions(heartloop_activation PRIVATE
  HEARTLOOP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
set_source_files_properties(solver/activation/active_force_model.cc PROPERTIES
  COMPILE_OPTIONS "-O3;-march=native;-fno-math-errno")

add_library(heartloop_analysis STATIC solver/analysis/ventricle_biomarkers.cc)
heartloop_setup_plain_target(heartloop_analysis)

add_library(heartloop_core STATIC
  solver/core/input_error.cc
  solver/core/memory.cc
  solver/core/progress_reporter.cc
  solver/core/scene.cc
  solver/core/time_parameters.cc)
heartloop_setup_dealii_target(heartloop_core)
target_link_libraries(heartloop_core heartloop_io nlohmann_json::nlohmann_json)

# Shared numerics: Newton's method, AMG set-ups, preconditioner reuse, load
# continuation, Anderson acceleration, the cells' scatter into the system.
add_library(heartloop_numerics STATIC solver/numerics/amg.cc solver/numerics/anderson_acceleration.cc
            solver/numerics/cell_scatter.cc solver/numerics/ghost_import.cc solver/numerics/newton_solver.cc)
heartloop_setup_dealii_target(heartloop_numerics)

add_library(heartloop_circulation STATIC
  solver/circulation/chamber_elastance.cc
  solver/circulation/circulation_parameters.cc
  solver/circulation/circulation_simulation.cc
  solver/circulation/circulation_state.cc
  solver/circulation/closed_loop_circulation.cc
  solver/circulation/limit_cycle.cc
  solver/circulation/state_file.cc
  solver/circulation/valve.cc
  solver/circulation/ventricle_emulator.cc)
heartloop_setup_dealii_target(heartloop_circulation)
target_link_libraries(heartloop_circulation heartloop_core heartloop_io)

find_library(GMSH_LIBRARY gmsh REQUIRED)
add_library(heartloop_geometry STATIC
  solver/geometry/biventricle_mesh.cc
  solver/geometry/biventricle_parameters.cc
  solver/geometry/boundary_ids.cc
  solver/geometry/boundary_surface.cc
  solver/geometry/cavity_volume.cc
  solver/geometry/coarse_cell_ordering.cc
  solver/geometry/heart_frame.cc
  solver/geometry/mesh_quality.cc
  solver/geometry/surface_tagging.cc
  solver/geometry/tetrahedral_import.cc
  solver/geometry/tetrahedral_mesh.cc)
heartloop_setup_dealii_target(heartloop_geometry)
target_link_libraries(heartloop_geometry heartloop_core ${GMSH_LIBRARY})
# deal.II 9.4's coarse-cell ordering replaced by the same, fast one in the
# executables that link this object (solver/geometry/coarse_cell_ordering.h).
add_library(heartloop_coarse_cell_ordering_override OBJECT
  solver/geometry/coarse_cell_ordering_override.cc)
heartloop_setup_dealii_target(heartloop_coarse_cell_ordering_override)
target_link_libraries(heartloop_coarse_cell_ordering_override heartloop_geometry)

add_library(heartloop_fibers STATIC
  solver/fibers/bayer_method.cc
  solver/fibers/doste_method.cc
  solver/fibers/fiber_field.cc
  solver/fibers/fiber_generator.cc
  solver/fibers/fiber_parameters.cc
  solver/fibers/frame_rotation.cc
  solver/fibers/laplace_solver.cc
  solver/fibers/rossi_method.cc
  solver/fibers/rule_based_method.cc)
heartloop_setup_dealii_target(heartloop_fibers)
target_link_libraries(heartloop_fibers heartloop_numerics heartloop_geometry heartloop_core)

add_library(heartloop_ep STATIC
  solver/ep/conduction_velocity.cc
  solver/ep/ep_run_parameters.cc
  solver/ep/fast_layer.cc
  solver/ep/monodomain_parameters.cc
  solver/ep/diffusion_assembler.cc
  solver/ep/monodomain_solver.cc
  solver/ep/prepaced_cell.cc)
heartloop_setup_dealii_target(heartloop_ep)
target_link_libraries(heartloop_ep heartloop_ionic heartloop_io_parallel heartloop_numerics heartloop_fibers heartloop_geometry heartloop_core)

# Land et al. 2015 mechanics benchmark: beam and ellipsoid meshes, fibers, probes.
# The benchmark driver (land2015_benchmark.cc) runs the mechanics solver.
add_library(heartloop_land2015 STATIC
  solver/verification/hemispherical_shell.cc
  solver/verification/land2015_problems.cc
  solver/verification/land2015_benchmark.cc)
heartloop_setup_dealii_target(heartloop_land2015)
target_link_libraries(heartloop_land2015 heartloop_mechanics heartloop_core)

# The cardiac elastodynamics benchmark of Arostica et al. 2025: its
# prescribed Bestel-type inputs.
add_library(heartloop_arostica2025 STATIC
  solver/verification/bestel_inputs.cc)
heartloop_setup_plain_target(heartloop_arostica2025)

# Point-wise constitutive laws of the mechanics (Guccione, Holzapfel-Ogden,
# active stress).
add_library(heartloop_mechanics_material STATIC
  solver/mechanics/material_parameters.cc
  solver/mechanics/guccione_material.cc
  solver/mechanics/holzapfel_ogden_material.cc
  solver/mechanics/viscous_stress.cc
  solver/mechanics/active_stress.cc
  solver/mechanics/stress_indicators.cc)
heartloop_setup_dealii_target(heartloop_mechanics_material)
target_link_libraries(heartloop_mechanics_material heartloop_core)
set_source_files_properties(solver/mechanics/guccione_material.cc
  solver/mechanics/holzapfel_ogden_material.cc solver/mechanics/active_stress.cc
  PROPERTIES COMPILE_OPTIONS "-O3;-march=native")

# The tissue mechanics solver (paper Sec. 2.2.3, eq. (8), Appendix B).
add_library(heartloop_mechanics STATIC
  solver/mechanics/mechanics_parameters.cc
  solver/mechanics/mechanics_solver.cc
  solver/mechanics/mechanics_assembly.cc
  solver/mechanics/cell_tangent.cc
  solver/mechanics/mechanics_output.cc
  solver/mechanics/mechanics_checkpoint.cc
  solver/mechanics/nodal_fields.cc)
heartloop_setup_dealii_target(heartloop_mechanics)
target_link_libraries(heartloop_mechanics heartloop_mechanics_material heartloop_numerics heartloop_fibers heartloop_core)
# The cell tangent's node-block loops are what the vector units run.
set_source_files_properties(solver/mechanics/cell_tangent.cc PROPERTIES
  COMPILE_OPTIONS "-O3;-march=native")

# Shape and stress biomarkers of the deformed wall (paper Sec. 4.2-4.3).
add_library(heartloop_wall_analysis STATIC solver/analysis/wall_motion.cc)
heartloop_setup_dealii_target(heartloop_wall_analysis)
target_link_libraries(heartloop_wall_analysis heartloop_mechanics heartloop_geometry)

# The 3D-0D coupling: volume constraints with the pressures as Lagrange
# multipliers (paper Sec. 3.2, Appendix C).
add_library(heartloop_coupling STATIC
  solver/coupling/coupled_model.cc
  solver/coupling/coupling_parameters.cc
  solver/coupling/deformation_recovery.cc
  solver/coupling/electromechanics.cc
  solver/coupling/limit_cycle_procedure.cc
  solver/coupling/model_parameters.cc
  solver/coupling/point_transfer.cc
  solver/coupling/reference_configuration.cc
  solver/coupling/reference_configuration_parameters.cc
  solver/coupling/volume_constrained_mechanics.cc)
heartloop_setup_dealii_target(heartloop_coupling)
target_link_libraries(heartloop_coupling heartloop_mechanics heartloop_ep heartloop_activation
  heartloop_circulation heartloop_analysis heartloop_fibers heartloop_geometry heartloop_core)

# The community benchmarks, driven from outside the physics modules: Niederer
# et al. 2011 (EP), Land et al. 2015 (mechanics: beam and ellipsoid meshes,
# fibers, probes, driver) and Arostica et al. 2025 (elastodynamics).
add_library(heartloop_verification STATIC
  solver/verification/niederer_benchmark.cc
  solver/verification/hemispherical_shell.cc
  solver/verification/land2015_problems.cc
  solver/verification/land2015_benchmark.cc
  solver/verification/mapped_shell_manifold.cc
  solver/verification/arostica2025_problem.cc
  solver/verification/arostica2025_benchmark.cc)
heartloop_setup_dealii_target(heartloop_verification)
target_link_libraries(heartloop_verification heartloop_arostica2025 heartloop_mechanics heartloop_geometry heartloop_ep heartloop_core)

# ---- render (no solver, no deal.II) -----------------------------------------
# core: figures, colormaps, cameras, surfaces as plain data; no OpenGL.
add_library(heartloop_render_core STATIC
  render/core/axis_ticks.cc
  render/core/colormap.cc
  render/core/scene3d.cc
  render/compare/image_comparison.cc)
heartloop_setup_plain_target(heartloop_render_core)

# backends: OSMesa, Dear ImGui's OpenGL2 backend, PNG files.
add_library(heartloop_render STATIC
  render/backends/figure_painter.cc
  render/backends/figure_renderer.cc
  render/backends/imgui_overlay.cc
  render/backends/osmesa_context.cc
  render/backends/png_file.cc
  render/backends/surface_renderer.cc
  render/backends/ui_canvas.cc)
heartloop_setup_plain_target(heartloop_render)
target_link_libraries(heartloop_render PUBLIC heartloop_render_core PkgConfig::OSMESA
  PkgConfig::IMGUI PNG::PNG)
target_include_directories(heartloop_render PRIVATE /usr/include/imgui)

# ---- app: rooms with one-way links (app/CMakeLists.txt) ----------------------
add_subdirectory(app)

# clang-format over the sources: `cmake --build build --target indent`.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE HEARTLOOP_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/app/*.cc ${PROJECT_SOURCE_DIR}/app/*.h
    ${PROJECT_SOURCE_DIR}/solver/*.cc ${PROJECT_SOURCE_DIR}/solver/*.h
    ${PROJECT_SOURCE_DIR}/render/*.cc ${PROJECT_SOURCE_DIR}/render/*.h
    ${PROJECT_SOURCE_DIR}/tests/*.cc ${PROJECT_SOURCE_DIR}/bench/*.cc)
  add_custom_target(indent COMMAND ${CLANG_FORMAT} -i ${HEARTLOOP_SOURCES}
    COMMENT "clang-format on all sources")
endif()

# ---- tests and benchmarks ---------------------------------------------------
if(HEARTLOOP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEARTLOOP_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
