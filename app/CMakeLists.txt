# The heartloop executable in rooms, each its own target; links go one way:
#   commands -> run -> outputs -> scene -> solver
#   commands -> replay -> outputs;      outputs -> render
configure_file(version.h.in ${PROJECT_BINARY_DIR}/app/version.h @ONLY)
# The replay page, compiled in: the server reads no file to serve it.
file(READ ${PROJECT_SOURCE_DIR}/assets/replay/index.html HEARTLOOP_REPLAY_PAGE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/assets/replay/index.html)
configure_file(replay/replay_page.h.in ${PROJECT_BINARY_DIR}/app/replay/replay_page.h @ONLY)

# scene/: every module's parameters of a scene, the first steps of a 3D command.
add_library(heartloop_app_scene STATIC
  scene/heartloop_parameters.cc
  scene/mechanics_run_parameters.cc
  scene/scene_loading.cc)
heartloop_setup_dealii_target(heartloop_app_scene)
target_link_libraries(heartloop_app_scene heartloop_coupling heartloop_geometry heartloop_core)

# outputs/: what runs write and read back (traces, plots, frames, saved states).
add_library(heartloop_app_outputs STATIC
  outputs/circulation_outputs.cc
  outputs/circulation_plots.cc
  outputs/field_frames.cc
  outputs/run_folder.cc
  outputs/saved_state.cc
  outputs/size_option.cc
  outputs/surface_figures.cc
  outputs/wall_outputs.cc)
heartloop_setup_dealii_target(heartloop_app_outputs)
target_link_libraries(heartloop_app_outputs heartloop_app_scene heartloop_wall_analysis
  heartloop_analysis heartloop_ep heartloop_mechanics heartloop_circulation heartloop_render
  nlohmann_json::nlohmann_json)

# run/: the coupled 3D-0D run with its checkpoints.
add_library(heartloop_app_run STATIC
  run/checkpoint_record.cc
  run/coupled_checkpoint.cc
  run/coupled_run.cc
  run/trace_sink.cc
  run/vtu_series_sink.cc
  run/saved_state_sink.cc
  run/frame_sink.cc
  run/checkpoint_sink.cc
  run/limit_cycle_report.cc
  run/signal_flag.cc)
heartloop_setup_dealii_target(heartloop_app_run)
target_link_libraries(heartloop_app_run heartloop_app_outputs heartloop_coupling)

# replay/: the interactive replay (server, scripted mode, ImGui session).
# The HTTP server alone, free of deal.II (a fuzz target reads its requests).
add_library(heartloop_app_http STATIC replay/http_server.cc)
heartloop_setup_plain_target(heartloop_app_http)
add_library(heartloop_app_replay STATIC
  replay/replay_events.cc
  replay/replay_script.cc
  replay/replay_server.cc
  replay/replay_session.cc)
heartloop_setup_dealii_target(heartloop_app_replay)
target_include_directories(heartloop_app_replay PRIVATE /usr/include/imgui)
target_link_libraries(heartloop_app_replay heartloop_app_outputs heartloop_app_http)

# commands/: one file per command, option parsing.
add_library(heartloop_app_commands STATIC
  commands/arostica2025_command.cc
  commands/compare_command.cc
  commands/ep_command.cc
  commands/fibers_command.cc
  commands/land2015_command.cc
  commands/mechanics_command.cc
  commands/mesh_command.cc
  commands/movie_command.cc
  commands/niederer_command.cc
  commands/tune_cv_command.cc
  commands/params_command.cc
  commands/render_command.cc
  commands/replay_command.cc
  commands/run_command.cc
  commands/study_command.cc)
heartloop_setup_dealii_target(heartloop_app_commands)
target_link_libraries(heartloop_app_commands heartloop_app_run heartloop_app_replay
  heartloop_app_outputs heartloop_verification CLI11::CLI11)

add_executable(heartloop main.cc)
heartloop_setup_dealii_target(heartloop)
# build/heartloop, where the README and scripts/ find it.
set_target_properties(heartloop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(heartloop heartloop_app_commands heartloop_coarse_cell_ordering_override)
