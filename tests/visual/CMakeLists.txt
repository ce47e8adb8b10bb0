# Visual regression: the three plots of scenes/circulation_0d.prm rendered
# afresh and compared with the baselines in baselines/ (heartloop compare,
# 1 - SSIM <= 1e-3). Refresh the baselines with scripts/refresh-baselines.sh.
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
set(BASELINES ${CMAKE_CURRENT_SOURCE_DIR}/baselines)

add_test(NAME visual.render_circulation_0d
         COMMAND heartloop run scenes/circulation_0d.prm --out ${WORK}/circulation_0d
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(visual.render_circulation_0d PROPERTIES FIXTURES_SETUP circulation_0d_frames LABELS visual)

foreach(plot pv_loop pressures volumes)
  add_test(NAME visual.${plot}
           COMMAND heartloop compare ${BASELINES}/${plot}.png
                   ${WORK}/circulation_0d/plots/${plot}.png --diff ${WORK}/diff_${plot}.png)
  set_tests_properties(visual.${plot} PROPERTIES FIXTURES_REQUIRED circulation_0d_frames LABELS visual)
endforeach()

# A deliberate change must fail: other axis range (one beat more moves the
# PV loop) and another font size.
add_test(NAME visual.render_changed
         COMMAND heartloop run scenes/circulation_0d.prm --out ${WORK}/changed
                 --set "plots/font size=26" --set "time/number of beats=8"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(visual.render_changed PROPERTIES FIXTURES_SETUP changed_frames LABELS visual)
foreach(plot pv_loop pressures volumes)
  add_test(NAME visual.changed_${plot}_fails
           COMMAND ${CMAKE_COMMAND} -DEXIT=1 -DSTDOUT=FAIL
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake
                   -- $<TARGET_FILE:heartloop> compare ${BASELINES}/${plot}.png
                   ${WORK}/changed/plots/${plot}.png)
  set_tests_properties(visual.changed_${plot}_fails PROPERTIES FIXTURES_REQUIRED changed_frames LABELS visual)
endforeach()

# Renderer-level 3D baselines on synthetic geometry (tests/visual/scene3d_images.cc):
# a tagged truncated ellipsoidal shell and fibre glyphs on it, 320 x 240.
add_executable(scene3d_images scene3d_images.cc)
heartloop_setup_plain_target(scene3d_images)
target_link_libraries(scene3d_images PRIVATE heartloop_render)

add_test(NAME visual.render_scene3d COMMAND scene3d_images ${WORK}/scene3d)
set_tests_properties(visual.render_scene3d PROPERTIES FIXTURES_SETUP scene3d_frames LABELS visual)
add_test(NAME visual.render_scene3d_changed COMMAND scene3d_images ${WORK}/scene3d_changed --changed)
set_tests_properties(visual.render_scene3d_changed PROPERTIES FIXTURES_SETUP scene3d_changed_frames LABELS visual)
foreach(image tags_shell fiber_glyphs)
  add_test(NAME visual.scene3d_${image}
           COMMAND heartloop compare ${BASELINES}/scene3d_${image}.png
                   ${WORK}/scene3d/${image}.png --diff ${WORK}/diff_scene3d_${image}.png)
  set_tests_properties(visual.scene3d_${image} PROPERTIES FIXTURES_REQUIRED scene3d_frames LABELS visual)
  # A higher camera (tags) or another glyph colormap (fibres) must fail.
  add_test(NAME visual.scene3d_changed_${image}_fails
           COMMAND ${CMAKE_COMMAND} -DEXIT=1 -DSTDOUT=FAIL
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake
                   -- $<TARGET_FILE:heartloop> compare ${BASELINES}/scene3d_${image}.png
                   ${WORK}/scene3d_changed/${image}.png)
  set_tests_properties(visual.scene3d_changed_${image}_fails PROPERTIES FIXTURES_REQUIRED scene3d_changed_frames LABELS visual)
endforeach()

# The default biventricle through the app at 320 x 240: its tagged surfaces
# (heartloop mesh) and its B-RBM epicardial fibers (heartloop fibers). A
# moved basal plane and another method must fail.
set(SMALL --set "plots/width=320" --set "plots/height=240" --set "plots/font size=12")
add_test(NAME visual.render_biventricle_mesh
         COMMAND heartloop mesh scenes/biventricle.prm --out ${WORK}/biventricle_mesh ${SMALL}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME visual.render_biventricle_fibers
         COMMAND heartloop fibers scenes/biventricle.prm --method brbm --out ${WORK}/biventricle_fibers ${SMALL}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME visual.render_biventricle_changed
         COMMAND heartloop mesh scenes/biventricle.prm --out ${WORK}/biventricle_changed ${SMALL}
                 --set "geometry/base height=-10"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME visual.render_biventricle_fibers_changed
         COMMAND heartloop fibers scenes/biventricle.prm --method rrbm --out ${WORK}/biventricle_fibers_changed ${SMALL}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(visual.render_biventricle_mesh PROPERTIES FIXTURES_SETUP biventricle_mesh LABELS visual)
set_tests_properties(visual.render_biventricle_fibers PROPERTIES FIXTURES_SETUP biventricle_fibers LABELS visual)
set_tests_properties(visual.render_biventricle_changed PROPERTIES FIXTURES_SETUP biventricle_changed LABELS visual)
set_tests_properties(visual.render_biventricle_fibers_changed PROPERTIES FIXTURES_SETUP biventricle_fibers_changed
                     LABELS visual)

add_test(NAME visual.biventricle_tags
         COMMAND heartloop compare ${BASELINES}/biventricle_tags.png
                 ${WORK}/biventricle_mesh/images/mesh_tags_anterior.png --diff ${WORK}/diff_biventricle_tags.png)
set_tests_properties(visual.biventricle_tags PROPERTIES FIXTURES_REQUIRED biventricle_mesh LABELS visual)
add_test(NAME visual.biventricle_fibers
         COMMAND heartloop compare ${BASELINES}/biventricle_fibers_brbm.png
                 ${WORK}/biventricle_fibers/images/fibers_brbm_anterior.png --diff ${WORK}/diff_biventricle_fibers.png)
set_tests_properties(visual.biventricle_fibers PROPERTIES FIXTURES_REQUIRED biventricle_fibers LABELS visual)
add_test(NAME visual.biventricle_changed_tags_fails
         COMMAND ${CMAKE_COMMAND} -DEXIT=1 -DSTDOUT=FAIL -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake
                 -- $<TARGET_FILE:heartloop> compare ${BASELINES}/biventricle_tags.png
                 ${WORK}/biventricle_changed/images/mesh_tags_anterior.png)
set_tests_properties(visual.biventricle_changed_tags_fails PROPERTIES FIXTURES_REQUIRED biventricle_changed LABELS visual)
add_test(NAME visual.biventricle_other_method_fails
         COMMAND ${CMAKE_COMMAND} -DEXIT=1 -DSTDOUT=FAIL -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake
                 -- $<TARGET_FILE:heartloop> compare ${BASELINES}/biventricle_fibers_brbm.png
                 ${WORK}/biventricle_fibers_changed/images/fibers_rrbm_anterior.png)
set_tests_properties(visual.biventricle_other_method_fails PROPERTIES FIXTURES_REQUIRED biventricle_fibers_changed
                     LABELS visual)

# On two ranks the gathered surfaces give the same picture as on one.
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec REQUIRED)
add_test(NAME visual.render_biventricle_fibers_two_ranks
         COMMAND ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:heartloop> fibers scenes/biventricle.prm
                 --method brbm --out ${WORK}/biventricle_fibers_np2 ${SMALL}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(visual.render_biventricle_fibers_two_ranks PROPERTIES FIXTURES_SETUP biventricle_fibers_np2
                     LABELS "visual;mpi" ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
add_test(NAME visual.biventricle_fibers_two_ranks
         COMMAND heartloop compare ${BASELINES}/biventricle_fibers_brbm.png
                 ${WORK}/biventricle_fibers_np2/images/fibers_brbm_anterior.png)
set_tests_properties(visual.biventricle_fibers_two_ranks PROPERTIES FIXTURES_REQUIRED biventricle_fibers_np2
                     LABELS visual)

# A frame from a saved VTU (the mesh's, written above): the outer surface
# is found although DataOut writes every cell with its own vertices.
add_test(NAME visual.render_saved_vtu
         COMMAND heartloop render ${WORK}/biventricle_mesh/mesh.vtu --field rank --slice
                 --width 320 --height 240 --out ${WORK}/saved_vtu_slice.png)
set_tests_properties(visual.render_saved_vtu PROPERTIES FIXTURES_REQUIRED biventricle_mesh
                     FIXTURES_SETUP saved_vtu_frame LABELS visual)
add_test(NAME visual.saved_vtu_slice
         COMMAND heartloop compare ${BASELINES}/saved_vtu_slice.png ${WORK}/saved_vtu_slice.png)
set_tests_properties(visual.saved_vtu_slice PROPERTIES FIXTURES_REQUIRED saved_vtu_frame LABELS visual)
add_test(NAME visual.render_saved_vtu_unknown_field
         COMMAND ${CMAKE_COMMAND} -DEXIT=2 -DONE_LINE_STDERR=ON "-DSTDERR=no point array 'nope' [(]it has rank[)]"
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake
                 -- $<TARGET_FILE:heartloop> render ${WORK}/biventricle_mesh/mesh.vtu --field nope)
set_tests_properties(visual.render_saved_vtu_unknown_field PROPERTIES FIXTURES_REQUIRED biventricle_mesh LABELS visual)

# A tiny coarse coupled run (the demo scene, three 5-ms steps, a saved state
# per step, 320 x 240 frames): its frames of calcium, displacement, S_ff,
# fibers and the PV loop at the last state against the baselines.
add_test(NAME visual.render_coupled
         COMMAND heartloop run scenes/demo.prm --out ${WORK}/coupled ${SMALL}
                 --set "coupling/duration=0.015" --set "coupling/output interval=0.005"
                 --set "ep run/prepacing beats=0" --set "coupling/limit cycle/emulator=false"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(visual.render_coupled PROPERTIES FIXTURES_SETUP coupled_frames LABELS visual)
foreach(frame calcium displacement S_ff fibers pv_loop)
  add_test(NAME visual.coupled_${frame}
           COMMAND heartloop compare ${BASELINES}/coupled_${frame}.png
                   ${WORK}/coupled/images/${frame}_0003.png --diff ${WORK}/diff_coupled_${frame}.png)
  set_tests_properties(visual.coupled_${frame} PROPERTIES FIXTURES_REQUIRED coupled_frames LABELS visual)
endforeach()

# heartloop render RUN_DIR with the run's settings draws the run's frames
# byte for byte; another camera or another colormap must fail the baselines.
add_test(NAME visual.rerender_coupled_identical
         COMMAND ${CMAKE_COMMAND} -DHEARTLOOP=$<TARGET_FILE:heartloop> -DRUN=${WORK}/coupled
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/same_frames.cmake)
set_tests_properties(visual.rerender_coupled_identical PROPERTIES FIXTURES_REQUIRED coupled_frames
                     FIXTURES_SETUP coupled_rendered LABELS visual)
# A movie of the re-rendered frames.
add_test(NAME visual.movie_of_rendered_frames
         COMMAND ${CMAKE_COMMAND} -DEXIT=0 "-DSTDOUT=S_ff_rendered.mp4\n$" -DPRESENT=${WORK}/S_ff_rendered.mp4
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake
                 -- $<TARGET_FILE:heartloop> movie ${WORK}/coupled --images rendered --field S_ff
                 --out ${WORK}/S_ff_rendered.mp4)
set_tests_properties(visual.movie_of_rendered_frames PROPERTIES FIXTURES_REQUIRED coupled_rendered LABELS visual)
add_test(NAME visual.rerender_coupled_changed
         COMMAND ${CMAKE_COMMAND} -E chdir ${PROJECT_SOURCE_DIR} sh -c
                 "$<TARGET_FILE:heartloop> render ${WORK}/coupled --frames 3 --field displacement --camera posterior --out ${WORK}/coupled_posterior && $<TARGET_FILE:heartloop> render ${WORK}/coupled --frames 3 --field calcium --colormap diverging --out ${WORK}/coupled_diverging")
set_tests_properties(visual.rerender_coupled_changed PROPERTIES FIXTURES_REQUIRED coupled_frames
                     FIXTURES_SETUP coupled_changed_frames LABELS visual)
foreach(changed "displacement;coupled_posterior" "calcium;coupled_diverging")
  list(GET changed 0 frame)
  list(GET changed 1 folder)
  add_test(NAME visual.${folder}_fails
           COMMAND ${CMAKE_COMMAND} -DEXIT=1 -DSTDOUT=FAIL -P ${PROJECT_SOURCE_DIR}/tests/cli/expect.cmake
                   -- $<TARGET_FILE:heartloop> compare ${BASELINES}/coupled_${frame}.png
                   ${WORK}/${folder}/${frame}_0003.png)
  set_tests_properties(visual.${folder}_fails PROPERTIES FIXTURES_REQUIRED coupled_changed_frames LABELS visual)
endforeach()

# The replay driven by a script of input events (replay_script.json: the
# first frame, the timeline clicked to the last state and the field switched
# to displacement, an orbit with the slice and the diverging colormap).
add_test(NAME visual.replay_script
         COMMAND heartloop replay ${WORK}/coupled --script ${CMAKE_CURRENT_SOURCE_DIR}/replay_script.json
                 --out ${WORK}/replay)
set_tests_properties(visual.replay_script PROPERTIES FIXTURES_REQUIRED coupled_frames
                     FIXTURES_SETUP replay_frames LABELS visual)
foreach(frame 0000 0001 0002)
  add_test(NAME visual.replay_${frame}
           COMMAND heartloop compare ${BASELINES}/replay_${frame}.png ${WORK}/replay/replay_${frame}.png
                   --diff ${WORK}/diff_replay_${frame}.png)
  set_tests_properties(visual.replay_${frame} PROPERTIES FIXTURES_REQUIRED replay_frames LABELS visual)
endforeach()

heartloop_count_mpi_ranks()
