# libFuzzer targets (HEARTLOOP_FUZZ=ON; scripts/fuzz.sh builds and runs them).
# Each is built from the few sources it needs, not from the whole libraries
# behind them, to keep the build in CI's budget.
# scripts/fuzz.sh --list names the same targets.
set(targets scene_prm scene_json state_file png vtu_surface gmsh_mesh checkpoint_record
            replay_events http_request)

function(heartloop_fuzz_target name)
  cmake_parse_arguments(ARG "DEALII" "" "SOURCES;LIBRARIES" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cc ${ARG_SOURCES})
  if(ARG_DEALII)
    heartloop_setup_dealii_target(fuzz_${name})
  else()
    heartloop_setup_plain_target(fuzz_${name})
  endif()
  target_link_libraries(fuzz_${name} ${ARG_LIBRARIES})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE HEARTLOOP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

# Every subsection's declare() and parse(), without the modules behind them.
set(HEARTLOOP_SCENE_SOURCES
  ${PROJECT_SOURCE_DIR}/app/scene/heartloop_parameters.cc
  ${PROJECT_SOURCE_DIR}/app/scene/mechanics_run_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/coupling/model_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/coupling/coupling_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/coupling/reference_configuration_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/geometry/biventricle_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/fibers/fiber_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/ep/monodomain_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/ep/ep_run_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/mechanics/mechanics_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/mechanics/material_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/activation/activation_parameters.cc
  ${PROJECT_SOURCE_DIR}/solver/activation/calcium_transient.cc)
add_library(heartloop_fuzz_scene STATIC ${HEARTLOOP_SCENE_SOURCES})
heartloop_setup_dealii_target(heartloop_fuzz_scene)
target_link_libraries(heartloop_fuzz_scene heartloop_circulation heartloop_core)
target_compile_definitions(heartloop_fuzz_scene PRIVATE
  HEARTLOOP_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

heartloop_fuzz_target(scene_prm DEALII LIBRARIES heartloop_fuzz_scene)
heartloop_fuzz_target(scene_json DEALII LIBRARIES heartloop_fuzz_scene)
heartloop_fuzz_target(state_file DEALII LIBRARIES heartloop_circulation)
heartloop_fuzz_target(png
  SOURCES ${PROJECT_SOURCE_DIR}/render/backends/png_file.cc
  LIBRARIES PNG::PNG)
heartloop_fuzz_target(vtu_surface LIBRARIES heartloop_io)
heartloop_fuzz_target(gmsh_mesh DEALII
  SOURCES ${PROJECT_SOURCE_DIR}/solver/geometry/biventricle_mesh.cc
          ${PROJECT_SOURCE_DIR}/solver/geometry/biventricle_parameters.cc
          ${PROJECT_SOURCE_DIR}/solver/geometry/boundary_ids.cc
          ${PROJECT_SOURCE_DIR}/solver/geometry/heart_frame.cc
          ${PROJECT_SOURCE_DIR}/solver/geometry/surface_tagging.cc
          ${PROJECT_SOURCE_DIR}/solver/geometry/tetrahedral_import.cc
          ${PROJECT_SOURCE_DIR}/solver/geometry/tetrahedral_mesh.cc
  LIBRARIES heartloop_core heartloop_io ${GMSH_LIBRARY})
heartloop_fuzz_target(checkpoint_record DEALII
  SOURCES ${PROJECT_SOURCE_DIR}/app/run/checkpoint_record.cc
  LIBRARIES heartloop_core)
heartloop_fuzz_target(replay_events DEALII
  SOURCES ${PROJECT_SOURCE_DIR}/app/replay/replay_events.cc
  LIBRARIES nlohmann_json::nlohmann_json)
heartloop_fuzz_target(http_request
  SOURCES ${PROJECT_SOURCE_DIR}/app/replay/http_server.cc)
add_custom_target(fuzz_targets)
foreach(target ${targets})
  add_dependencies(fuzz_targets fuzz_${target})
endforeach()
