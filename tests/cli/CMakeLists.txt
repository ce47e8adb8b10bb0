# Command-line behaviour: exit codes, one-line errors naming file, line and
# entry, no output folder on bad input, reproducible runs (resolved scene,
# two MPI ranks).
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)

function(heartloop_cli_test name)
  cmake_parse_arguments(ARG "ONE_LINE" "EXIT;STDOUT;NOT_STDOUT;STDERR;ABSENT;PRESENT;PRESENT_MATCHES;FRESH" "ARGS" ${ARGN})
  set(defines -DEXIT=${ARG_EXIT})
  foreach(key STDOUT NOT_STDOUT STDERR ABSENT PRESENT PRESENT_MATCHES FRESH)
    if(DEFINED ARG_${key})
      list(APPEND defines "-D${key}=${ARG_${key}}")
    endif()
  endforeach()
  if(ARG_ONE_LINE)
    list(APPEND defines -DONE_LINE_STDERR=ON)
  endif()
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} ${defines} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake
                   -- $<TARGET_FILE:heartloop> ${ARG_ARGS}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

heartloop_cli_test(version EXIT 0 ARGS --version STDOUT "^heartloop [0-9]+\\.[0-9]+\\.[0-9]+\n$")
heartloop_cli_test(help EXIT 0 ARGS --help STDOUT "Exit codes: 0 success, 1 run failure, 2 bad input")
foreach(command run params compare mesh fibers render ep niederer mechanics land2015 arostica2025 study movie replay tune-cv)
  heartloop_cli_test(help_${command} EXIT 0 ARGS ${command} --help STDOUT "Usage:.*${command}")
endforeach()
# heartloop --help lists the commands (in app/main.cc's order) with one
# line each, a short summary; no line of the list 100 characters or longer
# (the paragraph is the command's own --help, above its options).
set(listing "\nSubcommands:\n")
foreach(command run params compare mesh fibers ep niederer land2015 arostica2025 render mechanics study movie replay tune-cv)
  string(APPEND listing "  ${command} +[A-Z][^\n]*\n")
endforeach()
string(REPEAT "[^\n]" 97 long_line)
heartloop_cli_test(help_one_line_per_command EXIT 0 ARGS --help
  STDOUT "${listing}\n$" NOT_STDOUT "\n  [a-z]${long_line}")
heartloop_cli_test(arostica2025_unknown_step EXIT 2
  ARGS arostica2025 --steps 1,3 --out ${WORK}/arostica_bad --report ${WORK}/arostica_bad/report.md
  STDERR "^heartloop: error: entry '--steps': unknown step '3' \\(0A, 0B, 1, 2A, 2B or 2C\\)\n$" ABSENT ${WORK}/arostica_bad)
heartloop_cli_test(arostica2025_mapping_degree_out_of_range EXIT 2
  ARGS arostica2025 --mapping-degree 5 --out ${WORK}/arostica_mapping --report ${WORK}/arostica_mapping/report.md
  STDERR "^heartloop: error: --mapping-degree: Value 5 not in range 1 to 4 \\(see heartloop --help\\)\n$" ABSENT ${WORK}/arostica_mapping)
heartloop_cli_test(arostica2025_end_between_steps EXIT 2
  ARGS arostica2025 --steps 1 --end 0.03 --time-step 0.02 --out ${WORK}/arostica_end --report ${WORK}/arostica_end/report.md
  STDERR "^heartloop: error: entry '--end': must be a whole number of time steps \\(--time-step\\)\n$" ABSENT ${WORK}/arostica_end)
heartloop_cli_test(help_run_paragraph EXIT 0 ARGS run --help
  STDOUT "^Run a scene: [^\n]+\n\nRun a scene: the closed-loop circulation with 0D ventricles, [^\n]*--resume continues it[.]\nUsage:.*run.*\nOptions:\n")
heartloop_cli_test(no_command EXIT 2 ARGS STDERR "heartloop: error:")
heartloop_cli_test(unknown_command EXIT 2 ARGS frobnicate STDERR "heartloop: error:")
heartloop_cli_test(run_without_scene EXIT 2 ARGS run STDERR "SCENE is required")

heartloop_cli_test(run_missing_scene EXIT 2 ONE_LINE
  ARGS run nope.prm --out ${WORK}/missing
  STDERR "^heartloop: error: nope.prm: scene file not found\n$" ABSENT ${WORK}/missing)
heartloop_cli_test(run_unknown_entry EXIT 2 ONE_LINE
  ARGS run ${DATA}/unknown_entry.prm --out ${WORK}/unknown_entry
  STDERR "unknown_entry.prm:6: entry 'circulation/valves/lawz': unknown entry; did you mean 'circulation/valves/law'\\?"
  ABSENT ${WORK}/unknown_entry)
heartloop_cli_test(run_unknown_subsection EXIT 2 ONE_LINE
  ARGS run ${DATA}/unknown_subsection.prm --out ${WORK}/unknown_subsection
  STDERR "unknown_subsection.prm:2: entry 'circulation/left atrum': unknown subsection; did you mean 'circulation/left atrium'\\?"
  ABSENT ${WORK}/unknown_subsection)
heartloop_cli_test(run_out_of_range EXIT 2 ONE_LINE
  ARGS run ${DATA}/out_of_range.prm --out ${WORK}/out_of_range
  STDERR "out_of_range.prm:4: entry 'circulation/systemic arterial/capacitance': value '-1.2' is not allowed"
  ABSENT ${WORK}/out_of_range)
heartloop_cli_test(run_malformed_value EXIT 2 ONE_LINE
  ARGS run ${DATA}/malformed_value.prm --out ${WORK}/malformed_value
  STDERR "malformed_value.prm:2: entry 'time/number of beats': value 'ten' is not allowed, expected .Integer range"
  ABSENT ${WORK}/malformed_value)
heartloop_cli_test(run_malformed_line EXIT 2 ONE_LINE
  ARGS run ${DATA}/malformed_line.prm --out ${WORK}/malformed_line
  STDERR "malformed_line.prm:3: cannot read 'sett time step = 0.001'"
  ABSENT ${WORK}/malformed_line)
heartloop_cli_test(run_inconsistent_time_step EXIT 2 ONE_LINE
  ARGS run ${DATA}/time_step.prm --out ${WORK}/time_step
  STDERR "time_step.prm:3: entry 'time/time step': time step 0.0007 s must divide the heartbeat period 0.8 s"
  ABSENT ${WORK}/time_step)
heartloop_cli_test(run_bad_json EXIT 2 ONE_LINE
  ARGS run ${DATA}/bad.json --out ${WORK}/bad_json
  STDERR "bad.json:4: malformed JSON" ABSENT ${WORK}/bad_json)
heartloop_cli_test(run_unknown_json_entry EXIT 2 ONE_LINE
  ARGS run ${DATA}/unknown_entry.json --out ${WORK}/unknown_json
  STDERR "unknown_entry.json:4: entry 'time/beats': unknown entry" ABSENT ${WORK}/unknown_json)
heartloop_cli_test(run_bad_set EXIT 2 ONE_LINE
  ARGS run scenes/circulation_0d.prm --out ${WORK}/bad_set --set "time/number of beats=0"
  STDERR "--set: entry 'time/number of beats': value '0' is not allowed" ABSENT ${WORK}/bad_set)
heartloop_cli_test(run_missing_state_file EXIT 2 ONE_LINE
  ARGS run ${DATA}/missing_state.prm --out ${WORK}/missing_state
  STDERR "data/no_such_state.json: state file not found" ABSENT ${WORK}/missing_state)
heartloop_cli_test(run_bad_state_file EXIT 2 ONE_LINE
  ARGS run scenes/circulation_0d.prm --out ${WORK}/bad_state
       --set "circulation/initial state/state file=${DATA}/bad_state.json"
  STDERR "bad_state.json:3: entry 'V_LV': must be >= 0" ABSENT ${WORK}/bad_state)

heartloop_cli_test(run_duplicate_json_key EXIT 2 ONE_LINE
  ARGS run ${DATA}/duplicate_key.json --out ${WORK}/duplicate_key
  STDERR "duplicate_key.json:3: entry 'number of beats': key given twice" ABSENT ${WORK}/duplicate_key)
heartloop_cli_test(run_set_with_empty_section EXIT 2 ONE_LINE
  ARGS run scenes/circulation_0d.prm --out ${WORK}/empty_section --set "/time/number of beats=2"
  STDERR "--set: entry 'time/number of beats': empty or '/' in a subsection name" ABSENT ${WORK}/empty_section)
heartloop_cli_test(run_too_many_steps EXIT 2 ONE_LINE
  ARGS run scenes/circulation_0d.prm --out ${WORK}/too_many --set "time/number of beats=100000"
  STDERR "entry 'time/number of beats': 100000 beats of 1600 steps exceed" ABSENT ${WORK}/too_many)
file(MAKE_DIRECTORY ${WORK})
file(WRITE ${WORK}/a_file "not a folder")
heartloop_cli_test(run_out_is_a_file EXIT 2 ONE_LINE
  ARGS run scenes/circulation_0d.prm --out ${WORK}/a_file
  STDERR "--out .*a_file: exists and is not a folder")

# A --set value with a newline: one line, the newline escaped.
heartloop_cli_test(run_set_value_with_control_bytes EXIT 2 ONE_LINE
  ARGS run scenes/circulation_0d.prm --out ${WORK}/control_bytes --set "time/number of beats=1\n2"
  STDERR "value '1\\\\x0a2'" ABSENT ${WORK}/control_bytes)
# An output under a file: refused before anything is computed, naming the
# option (run, mesh, compare --diff, render, niederer: one helper).
heartloop_cli_test(run_out_under_a_file EXIT 2 ONE_LINE
  ARGS run scenes/circulation_0d.prm --out ${WORK}/a_file/run
  STDERR "--out .*a_file/run: .*a_file is not a folder")
heartloop_cli_test(compare_diff_under_a_file EXIT 2 ONE_LINE
  ARGS compare tests/visual/baselines/pv_loop.png tests/visual/baselines/pv_loop.png --diff ${WORK}/a_file/d.png
  STDERR "--diff .*a_file/d.png: no folder .*a_file")
heartloop_cli_test(niederer_out_under_a_file EXIT 2 ONE_LINE
  ARGS niederer --out ${WORK}/a_file/n --dx 0.5 --dt 0.05
  STDERR "--out .*a_file/n: .*a_file is not a folder")
heartloop_cli_test(run_json_scene EXIT 0
  ARGS run ${DATA}/short.json --out ${WORK}/json_scene
  STDOUT "json_scene\n$" PRESENT ${WORK}/json_scene/biomarkers.json)
heartloop_cli_test(run_divergence EXIT 1 ONE_LINE
  ARGS run scenes/circulation_0d.prm --out ${WORK}/diverged --set "time/time step=0.04"
  STDERR "run failed: circulation diverged: [A-Za-z_]+ (is not finite|exceeds 1e7 in magnitude|is a negative volume) at t = [0-9.]+ s \\(beat [0-9]+"
  PRESENT ${WORK}/diverged/traces.csv)

heartloop_cli_test(mesh_missing_group EXIT 2 ONE_LINE
  ARGS mesh ${DATA}/mesh_file.prm --out ${WORK}/mesh_missing_group
  STDERR "entry 'geometry/base group': the mesh has no physical surface group 'base'" ABSENT ${WORK}/mesh_missing_group)
heartloop_cli_test(mesh_inverted EXIT 2 ONE_LINE
  ARGS mesh ${DATA}/mesh_file.prm --out ${WORK}/mesh_inverted --set "geometry/mesh file=${DATA}/inverted.msh"
  STDERR "--set: entry 'geometry/mesh file': 1 inverted or tangled hexahedra" ABSENT ${WORK}/mesh_inverted)
heartloop_cli_test(mesh_missing_file EXIT 2 ONE_LINE
  ARGS mesh ${DATA}/mesh_file.prm --out ${WORK}/mesh_missing_file --set "geometry/mesh file=nope.msh"
  STDERR "entry 'geometry/mesh file': 'nope.msh' not found" ABSENT ${WORK}/mesh_missing_file)
heartloop_cli_test(mesh_non_finite_node EXIT 2 ONE_LINE
  ARGS mesh ${DATA}/mesh_file.prm --out ${WORK}/mesh_nan --set "geometry/mesh file=${DATA}/nan_node.msh"
  STDERR "entry 'geometry/mesh file': node 3 has a non-finite coordinate" ABSENT ${WORK}/mesh_nan)
heartloop_cli_test(mesh_garbled_file EXIT 2 ONE_LINE
  ARGS mesh ${DATA}/mesh_file.prm --out ${WORK}/mesh_garbled --set "geometry/mesh file=${DATA}/garbled.msh"
  STDERR "entry 'geometry/mesh file': '.*garbled.msh': gmsh cannot read it" ABSENT ${WORK}/mesh_garbled)
# A file on which libgmsh 4.8's reader crashes (found by tests/fuzz's
# gmsh_mesh): read in a child process, the crash is a refusal.
heartloop_cli_test(mesh_crashing_gmsh EXIT 2 ONE_LINE
  ARGS mesh ${DATA}/mesh_file.prm --out ${WORK}/mesh_crashing --set "geometry/mesh file=${DATA}/crashes_gmsh.msh"
  STDERR "entry 'geometry/mesh file': '.*crashes_gmsh.msh': gmsh crashed reading it \\(Segmentation fault\\): a malformed file"
  ABSENT ${WORK}/mesh_crashing)
# A user's own tetrahedral heart: the idealized one's tetrahedra written,
# imported untagged (docs/geometry.md); in the wrong units, refused.
set(OWN_HEART ${CMAKE_CURRENT_BINARY_DIR}/own_heart.vtu)
heartloop_cli_test(mesh_write_tetrahedra EXIT 0
  ARGS mesh scenes/demo.prm --write-tetrahedra ${OWN_HEART} FRESH ${OWN_HEART}
  STDOUT "own_heart.vtu\n$" PRESENT ${OWN_HEART})
set_tests_properties(cli.mesh_write_tetrahedra PROPERTIES FIXTURES_SETUP own_heart)
heartloop_cli_test(mesh_own_heart EXIT 0
  ARGS mesh ${DATA}/own_heart.prm --out ${WORK}/own_heart --set "geometry/mesh file=${OWN_HEART}"
  PRESENT ${WORK}/own_heart/mesh_report.json
  PRESENT_MATCHES "\"import\": {\n +\"format\": \"vtu\",\n +\"points\": [0-9]+,\n +\"tetrahedra\": 2224,.*\"surface_tags\": \"automatic\".*\"long_axis_length_mm\": (86|85[.]99)")
heartloop_cli_test(mesh_own_heart_in_wrong_units EXIT 2 ONE_LINE
  ARGS mesh ${DATA}/own_heart.prm --out ${WORK}/own_heart_units --set "geometry/mesh file=${OWN_HEART}" --set "geometry/mesh file scale=0.001"
  STDERR "--set: entry 'geometry/mesh file scale': '[^']*own_heart.vtu': the heart is 0.086 mm from base to apex at 0.001 mm per file unit; a heart is 50 to 150 mm long: set 'mesh file scale' to 1\n"
  ABSENT ${WORK}/own_heart_units)
heartloop_cli_test(mesh_write_tetrahedra_of_a_file EXIT 2 ONE_LINE
  ARGS mesh ${DATA}/own_heart.prm --set "geometry/mesh file=${OWN_HEART}" --write-tetrahedra ${WORK}/copy.vtu
  STDERR "--write-tetrahedra: the scene's geometry/source is not 'idealized'" ABSENT ${WORK}/copy.vtu)
set_tests_properties(cli.mesh_own_heart cli.mesh_own_heart_in_wrong_units cli.mesh_write_tetrahedra_of_a_file
                     PROPERTIES FIXTURES_REQUIRED own_heart)
heartloop_cli_test(mesh_too_coarse EXIT 2 ONE_LINE
  ARGS mesh scenes/biventricle.prm --out ${WORK}/mesh_coarse --set "geometry/mesh size=12"
  STDERR "entry 'geometry/mesh size': must be at most the LV wall thickness" ABSENT ${WORK}/mesh_coarse)
heartloop_cli_test(mesh_bad_lid EXIT 2 ONE_LINE
  ARGS mesh scenes/biventricle.prm --out ${WORK}/mesh_bad_lid --set "geometry/cavity lids/rv lid=1, 2"
  STDERR "--set: entry 'geometry/cavity lids/rv lid': expected 'auto' or six numbers" ABSENT ${WORK}/mesh_bad_lid)
heartloop_cli_test(fibers_unknown_method EXIT 2 ONE_LINE
  ARGS fibers scenes/biventricle.prm --method frobnicate --out ${WORK}/fibers_unknown
  STDERR "--method: frobnicate not in" ABSENT ${WORK}/fibers_unknown)
heartloop_cli_test(fibers_unknown_method_in_scene EXIT 2 ONE_LINE
  ARGS fibers scenes/biventricle.prm --set "fibers/method=frobnicate" --out ${WORK}/fibers_unknown_scene
  STDERR "--set: entry 'fibers/method': value 'frobnicate' is not allowed" ABSENT ${WORK}/fibers_unknown_scene)

heartloop_cli_test(ep_short_run EXIT 0
  ARGS ep scenes/ep_biventricle.prm --out ${WORK}/ep_short --set "ep run/duration=3"
       --set "ep run/prepacing beats=0" --set "ep run/frames=false" --set "geometry/mesh size=5"
  STDOUT "ep_short\n$" PRESENT ${WORK}/ep_short/ep_report.json)
heartloop_cli_test(ep_negative_conductivity EXIT 2 ONE_LINE
  ARGS ep scenes/ep_biventricle.prm --out ${WORK}/ep_bad
       --set "electrophysiology/myocardium conductivity/longitudinal=-1"
  STDERR "--set: entry 'electrophysiology/myocardium conductivity/longitudinal'" ABSENT ${WORK}/ep_bad)
# Conductivity calibration (electrophysiology/conduction velocity): bad
# targets are refused before anything is written, an unreachable one names
# its entry; tune-cv writes its table.
heartloop_cli_test(ep_zero_target_velocity EXIT 2 ONE_LINE
  ARGS ep scenes/ep_biventricle.prm --out ${WORK}/ep_zero_cv
       --set "electrophysiology/conduction velocity/calibrate=true"
       --set "electrophysiology/conduction velocity/targets=given"
       --set "electrophysiology/conduction velocity/myocardium velocities=0, 0.4, 0.2"
  STDERR "entry 'electrophysiology/conduction velocity/myocardium velocities'.*positive"
  ABSENT ${WORK}/ep_zero_cv)
heartloop_cli_test(ep_negative_target_velocity EXIT 2 ONE_LINE
  ARGS ep scenes/ep_biventricle.prm --out ${WORK}/ep_negative_cv
       --set "electrophysiology/conduction velocity/fast layer velocities=1, -0.5, 0.4"
  STDERR "entry 'electrophysiology/conduction velocity/fast layer velocities'.*positive"
  ABSENT ${WORK}/ep_negative_cv)
heartloop_cli_test(ep_unreachable_target_velocity EXIT 2 ONE_LINE
  ARGS ep scenes/ep_biventricle.prm --out ${WORK}/ep_unreachable_cv
       --set "geometry/mesh size=10" --set "ep run/prepacing beats=0"
       --set "electrophysiology/conduction velocity/calibrate=true"
       --set "electrophysiology/conduction velocity/targets=given"
       --set "electrophysiology/conduction velocity/myocardium velocities=30, 0.4, 0.2"
       --set "ep run/cell cache folder=${WORK}/cv_cache"
  STDERR "myocardium velocities.*cannot be reached at an EP element size"
  ABSENT ${WORK}/ep_unreachable_cv)
heartloop_cli_test(tune_cv_two_sizes EXIT 0
  ARGS tune-cv scenes/ep_biventricle.prm --sizes 0.5,1 --out ${WORK}/tune_cv
       --set "electrophysiology/conduction velocity/targets=given"
       --set "ep run/cell cache folder=${WORK}/cv_cache"
  STDOUT "[|] 0.5 [|].*[|] 1 [|]" PRESENT ${WORK}/tune_cv/cv_calibration.json)

heartloop_cli_test(niederer_coarsest EXIT 0
  ARGS niederer scenes/niederer_slab.prm --dx 0.5 --dt 0.05 --out ${WORK}/niederer
  FRESH ${WORK}/niederer
  STDOUT "niederer.md\n$" PRESENT ${WORK}/niederer/niederer_diagonal.png)
heartloop_cli_test(niederer_report_in_a_new_folder EXIT 0
  ARGS niederer scenes/niederer_slab.prm --dx 0.5 --dt 0.05 --out ${WORK}/niederer_report
  --report ${WORK}/niederer_report_folder/new/report.md FRESH ${WORK}/niederer_report_folder
  STDOUT "new/report.md\n$" PRESENT ${WORK}/niederer_report_folder/new/report_diagonal.png)
heartloop_cli_test(niederer_report_is_a_folder EXIT 2 ONE_LINE
  ARGS niederer scenes/niederer_slab.prm --dx 0.5 --dt 0.05 --report ${WORK}
  STDERR "--report .*: is a folder")
heartloop_cli_test(niederer_bad_dx EXIT 2 ONE_LINE
  ARGS niederer scenes/niederer_slab.prm --dx 0.4 --out ${WORK}/niederer_bad
  STDERR "entry 'niederer/dx': 0.4 mm must divide" ABSENT ${WORK}/niederer_bad)

# Mechanics: bad material constants and active-stress proportions are bad
# input; a Newton that cannot converge is a run failure that says where and
# keeps the last converged state; one small inflation step succeeds.
heartloop_cli_test(mechanics_bad_material EXIT 2 ONE_LINE
  ARGS mechanics scenes/biv_passive_inflation.prm --out ${WORK}/mech_bad_a
       --set "mechanics/material/a=0"
  STDERR "entry 'mechanics/material/a': must be positive" ABSENT ${WORK}/mech_bad_a)
heartloop_cli_test(mechanics_bad_proportions EXIT 2 ONE_LINE
  ARGS mechanics scenes/biv_passive_inflation.prm --out ${WORK}/mech_bad_n
       --set "mechanics/active stress/n_f=1.5" --set "mechanics/active stress/n_n=0.6"
  STDERR "entry 'mechanics/active stress/n_f': n_f . n_s . n_n must lie in .0, 2"
  ABSENT ${WORK}/mech_bad_n)
heartloop_cli_test(mechanics_newton_diverges EXIT 1
  ARGS mechanics scenes/biv_passive_inflation.prm --out ${WORK}/mech_diverge
       --set "mechanics run/load steps=1" --set "mechanics/newton/max iterations=1"
  STDERR "run failed: mechanics: Newton did not converge at t = 0 s after 1 iterations.*inflation ramp"
  PRESENT ${WORK}/mech_diverge/vtu/mechanics_failed.vtu)
heartloop_cli_test(mechanics_one_inflation_step EXIT 0
  ARGS mechanics scenes/biv_passive_inflation.prm --out ${WORK}/mech_inflate
       --set "mechanics run/load steps=1" --set "mechanics run/lv pressure=2"
       --set "mechanics run/rv pressure=1"
  STDOUT "mech_inflate\n$" PRESENT ${WORK}/mech_inflate/plots/edpvr.png)

# The coupled 3D-0D run: one 1-ms SIS step of scenes/electromechanics.prm
# with AMG on the 10 mm mesh (EP on the same mesh, no prepacing, no
# frames), an unreachable end-diastolic volume, EP levels out of range.
heartloop_cli_test(run_coupled_one_step EXIT 0
  ARGS run scenes/electromechanics.prm --out ${WORK}/coupled
       --set "coupling/duration=0.001" --set "coupling/ep refinements=0"
       --set "ep run/prepacing beats=0" --set "coupling/frames=false"
       --set "coupling/inflation steps=1" --set "geometry/mesh size=10"
       --set "mechanics/newton/linear solver=amg"
       --set "coupling/reference configuration/recover=false"
  STDOUT "coupled\n$" PRESENT ${WORK}/coupled/vtu/mechanics_0001.vtu)
# The README's demo scene for one 5-ms step with every output: frames,
# wall traces, biomarkers and report.md.
heartloop_cli_test(run_demo_one_step EXIT 0
  ARGS run scenes/demo.prm --out ${WORK}/demo
       --set "coupling/duration=0.005" --set "ep run/prepacing beats=0"
       --set "coupling/limit cycle/emulator=false"
  STDOUT "demo\n$" PRESENT ${WORK}/demo/report.md)
heartloop_cli_test(run_coupled_unreachable_volume EXIT 2 ONE_LINE
  ARGS run scenes/demo.prm --out ${WORK}/coupled_unreachable
       --set "circulation/initial state/V_LV=400" --set "ep run/prepacing beats=0"
       --set "circulation/initial state/start at the 0D limit cycle=false"
       --set "coupling/reference configuration/recover=false"
       --set "electrophysiology/conduction velocity/calibrate=false"
  STDERR "--set: entry .circulation/initial state/V_LV.: the end-diastolic inflation does not reach V_LV = 400 mL.*passed 50 mmHg" ABSENT ${WORK}/coupled_unreachable)
# A Newton that cannot converge (T_a^max = 1 GPa: the first step's resting
# tension crushes the wall): where and when, what exists written (the last
# state, traces, the report), exit 1.
heartloop_cli_test(run_coupled_diverging_newton EXIT 1
  ARGS run scenes/demo.prm --out ${WORK}/coupled_diverging
       --set "coupling/duration=0.01" --set "ep run/prepacing beats=0"
       --set "coupling/limit cycle/emulator=false"
       --set "coupling/reference configuration/recover=false"
       --set "activation/maximum tension=1e9"
  STDERR "run failed: coupling: .*t = 0.* s.*outputs so far in"
  PRESENT ${WORK}/coupled_diverging/coupled_report.json)
heartloop_cli_test(run_coupled_reference_on_refined_mesh EXIT 2 ONE_LINE
  ARGS run scenes/demo.prm --out ${WORK}/coupled_refined
       --set "geometry/global refinements=1"
  STDERR "entry 'coupling/reference configuration/recover': needs geometry/global refinements = 0"
  ABSENT ${WORK}/coupled_refined)
heartloop_cli_test(study_without_its_scenes EXIT 2 ONE_LINE
  ARGS study cross-fibers --scenes ${WORK}/no_scenes --out ${WORK}/study
  STDERR "no cross_fibers_i.prm" ABSENT ${WORK}/study)
# The fiber-methods study end to end, each case cut to one 5-ms step: three
# runs, the Table 4 layout with the paper's values, the overlaid PV loops.
heartloop_cli_test(study_fiber_methods_one_step EXIT 0
  ARGS study fiber-methods --out ${WORK}/study_fibers
       --set "coupling/duration=0.005" --set "ep run/prepacing beats=0"
       --set "coupling/limit cycle/emulator=false"
       --set "coupling/reference configuration/recover=false"
  STDOUT "study_fibers\n$"
  PRESENT ${WORK}/study_fibers/study.md
  PRESENT_MATCHES "EDV_LV .mL.*[|] D-RBM [|] - / 137 [|].*[|] B-RBM [|].*[|] R-RBM [|].*pv_loops_lv.png")
# The tables of a study run in parts: --tables-only reads the case folders
# already in --out (one here, D-RBM, with a beat-to-beat change of 4 %: the
# largest of |0.01|, |-0.04|, |0.02|, a null skipped) and runs nothing.
add_test(NAME cli.study_tables_only_parts
         COMMAND ${CMAKE_COMMAND} -E copy_directory ${DATA}/study_parts ${WORK}/study_parts)
set_tests_properties(cli.study_tables_only_parts PROPERTIES LABELS cli FIXTURES_SETUP study_parts)
heartloop_cli_test(study_tables_only EXIT 0
  ARGS study fiber-methods --tables-only --out ${WORK}/study_parts
  STDOUT "study_parts\n$" ABSENT ${WORK}/study_parts/brbm
  PRESENT ${WORK}/study_parts/study.md
  PRESENT_MATCHES "beat-to-beat .%. [|]\n.*[|] D-RBM [|] 137.0 / 137 [|].* 21.0 / 21 [|] 41.0 / 41 [|] 4.0 / - [|]\n[|] B-RBM [|] - / 145 [|]")
set_tests_properties(cli.study_tables_only PROPERTIES FIXTURES_REQUIRED study_parts)
heartloop_cli_test(params_of_baseline EXIT 0 ARGS params scenes/cross_fibers_i.prm
  STDOUT "set n_s += 0.3.*set emulator += true")
heartloop_cli_test(run_coupled_bad_ep_levels EXIT 2 ONE_LINE
  ARGS run scenes/electromechanics.prm --out ${WORK}/coupled_levels
       --set "coupling/ep refinements=5"
  STDERR "entry 'coupling/ep refinements'" ABSENT ${WORK}/coupled_levels)

heartloop_cli_test(params EXIT 0 ARGS params
  STDOUT "set heartbeat period = 0.8\n.*# unit: mmHg s/mL; default: 0.0075")
heartloop_cli_test(params_of_scene EXIT 0 ARGS params scenes/circulation_0d_jcp2022.prm
  STDOUT "set maximum resistance = 75006.2")
heartloop_cli_test(params_bad_scene EXIT 2 ONE_LINE ARGS params ${DATA}/unknown_entry.prm
  STDERR "unknown_entry.prm:6")

heartloop_cli_test(compare_missing_file EXIT 2 ONE_LINE
  ARGS compare nope.png tests/visual/baselines/pv_loop.png
  STDERR "nope.png: file not found")
heartloop_cli_test(compare_not_png EXIT 2 ONE_LINE
  ARGS compare scenes/circulation_0d.prm tests/visual/baselines/pv_loop.png
  STDERR "not a readable PNG")
# Numbers on the command line are finite (CLI11's ranges let NaN through),
# spacings and steps above zero, a colour range ordered: refused with exit 2
# before anything is written.
heartloop_cli_test(compare_threshold_nan EXIT 2 ONE_LINE
  ARGS compare tests/visual/baselines/pv_loop.png tests/visual/baselines/pv_loop.png --threshold nan
  STDERR "--threshold.*not a finite number")
heartloop_cli_test(niederer_zero_spacing EXIT 2 ONE_LINE
  ARGS niederer --dx 0.1,0 --out ${WORK}/niederer_zero
  STDERR "--dx.*not a finite number above zero" ABSENT ${WORK}/niederer_zero)
heartloop_cli_test(render_range_reversed EXIT 2 ONE_LINE
  ARGS render ${DATA} --range 5,1 --out ${WORK}/range_reversed
  STDERR "--range 5,1: MIN must be below MAX" ABSENT ${WORK}/range_reversed)
heartloop_cli_test(render_range_infinite EXIT 2 ONE_LINE
  ARGS render ${DATA} --range 0,inf --out ${WORK}/range_infinite
  STDERR "--range.*not a finite number" ABSENT ${WORK}/range_infinite)
# A 65-byte PNG that declares 100000 x 100000 px: refused from its header,
# not allocated (40 GB) and aborted on.
heartloop_cli_test(compare_png_declaring_gigapixels EXIT 2 ONE_LINE
  ARGS compare ${DATA}/declares_gigapixels.png tests/visual/baselines/pv_loop.png
  STDERR "declares_gigapixels.png: declares 100000 x 100000 px, above the 16384 x 16384 heartloop reads")
heartloop_cli_test(compare_same EXIT 0
  ARGS compare tests/visual/baselines/pv_loop.png tests/visual/baselines/pv_loop.png
  STDOUT "score \\(1 - SSIM\\) = 0 .*PASS")
heartloop_cli_test(compare_different EXIT 1
  ARGS compare tests/visual/baselines/pv_loop.png tests/visual/baselines/volumes.png
       --diff ${WORK}/pv_vs_volumes.png
  STDOUT "FAIL" PRESENT ${WORK}/pv_vs_volumes.png)

add_test(NAME cli.resolved_scene_reproduces_the_run
         COMMAND ${CMAKE_COMMAND} -DHEARTLOOP=$<TARGET_FILE:heartloop>
                 -DSCENE=${PROJECT_SOURCE_DIR}/scenes/circulation_0d_jcp2022.prm
                 -DOUT=${WORK}/resolved -DMODE=resolved
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_traces.cmake)
add_test(NAME cli.resolved_scene_keeps_the_state_file
         COMMAND ${CMAKE_COMMAND} -DHEARTLOOP=$<TARGET_FILE:heartloop>
                 -DSCENE=${DATA}/with_state.prm
                 -DOUT=${WORK}/resolved_state -DMODE=resolved
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_traces.cmake)
# The settled initial state: the run says where it starts, and starts there
# (the traces' first row is the 0D limit cycle's, V_LV 131.36 mL).
heartloop_cli_test(run_starts_at_the_0d_limit_cycle EXIT 0
  ARGS run scenes/circulation_0d.prm --out ${WORK}/settled
       --set "time/number of beats=1"
       --set "circulation/initial state/start at the 0D limit cycle=true"
  STDOUT "circulation: the 0D limit cycle \\(1e-4\\) in [0-9]+ beats; starting from V_LV 131\\.36"
  PRESENT ${WORK}/settled/traces.csv PRESENT_MATCHES "\n0,[0-9.]+,131\\.36")
add_test(NAME cli.two_mpi_ranks_give_the_same_run
         COMMAND ${CMAKE_COMMAND} -DHEARTLOOP=$<TARGET_FILE:heartloop>
                 -DSCENE=${PROJECT_SOURCE_DIR}/scenes/circulation_0d.prm
                 -DOUT=${WORK}/mpi -DMODE=mpi
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_traces.cmake)
set_tests_properties(cli.resolved_scene_reproduces_the_run cli.resolved_scene_keeps_the_state_file
                     cli.two_mpi_ranks_give_the_same_run
                     PROPERTIES LABELS cli)

# The ep command on two ranks (every collective call in step with the other rank).
find_program(MPIEXEC_EXECUTABLE NAMES mpirun mpiexec REQUIRED)
add_test(NAME cli.ep_two_ranks
         COMMAND ${CMAKE_COMMAND} -DEXIT=0 "-DSTDOUT=ep_np2\n$" -DPRESENT=${WORK}/ep_np2/ep_report.json
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake
                 -- ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:heartloop> ep scenes/ep_biventricle.prm
                 --out ${WORK}/ep_np2 --set "ep run/duration=3" --set "ep run/prepacing beats=0"
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.ep_two_ranks PROPERTIES LABELS "cli;mpi" TIMEOUT 300
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The Newton log on two ranks: its norms are collectives that every rank
# must call (computed on the printing rank alone they desynchronized the
# ranks: the Land r = 3 run hung). The beam's tip as on one rank.
add_test(NAME cli.newton_log_two_ranks
         COMMAND ${CMAKE_COMMAND} -DEXIT=0 "-DSTDERR=newton 1:"
                 -DPRESENT=${WORK}/land_np2/land2015.md
                 "-DPRESENT_MATCHES=[|] 0 [|] 1 [|] 2000 [|] 132 [|] 9.860 [|] 1.960 [|]"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect.cmake
                 -- ${MPIEXEC_EXECUTABLE} -np 2 --oversubscribe $<TARGET_FILE:heartloop> land2015
                 --problems 1 --refinements 0 --degrees 1 --bulk-moduli 2e6
                 --report ${WORK}/land_np2/land2015.md --out ${WORK}/land_np2/vtu
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.newton_log_two_ranks PROPERTIES LABELS "cli;mpi" TIMEOUT 120
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;HEARTLOOP_NEWTON_LOG=1")

# Checkpoints and --resume: a run resumed after a crash repeats the
# uninterrupted one byte for byte (1, 2 and 4 ranks; 4 oversubscribed, for
# correctness), and on 2 and 4 ranks the run is the 1-rank run; SIGTERM
# stops a run with a checkpoint and exit 3, and it resumes to the end.
foreach(ranks 1 2 4)
  add_test(NAME cli.checkpoint_resume_np${ranks}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/checkpoint_resume.sh
                   $<TARGET_FILE:heartloop> ${WORK}/checkpoint_np${ranks} ${ranks}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.checkpoint_resume_np${ranks} PROPERTIES LABELS "cli;mpi" TIMEOUT 900)
endforeach()
set_tests_properties(cli.checkpoint_resume_np1 PROPERTIES FIXTURES_SETUP one_rank_checkpoints)
set_tests_properties(cli.checkpoint_resume_np2 cli.checkpoint_resume_np4
                     PROPERTIES FIXTURES_REQUIRED one_rank_checkpoints)
# Bad --resume: no checkpoint, another scene, a 0D scene.
heartloop_cli_test(resume_without_checkpoint EXIT 2 ONE_LINE
  ARGS run scenes/demo.prm --resume ${DATA}
  STDERR "--resume.*no checkpoint in")
heartloop_cli_test(resume_zero_d EXIT 2 ONE_LINE
  ARGS run scenes/circulation_0d.prm --resume ${DATA}
  STDERR "--resume .*: checkpoints are written by 3D-0D runs")
heartloop_cli_test(study_unknown_case EXIT 2 ONE_LINE
  ARGS study fiber-methods --cases drbm,xyz --out ${WORK}/study_unknown_case
  STDERR "--cases: no case 'xyz' in the fiber-methods study" ABSENT ${WORK}/study_unknown_case)

# Movies of the demo step's frames (frames 0000 and 0001): the paper's
# multi-panel layout through ffmpeg, an unknown series, no images, no ffmpeg.
set_tests_properties(cli.run_demo_one_step PROPERTIES FIXTURES_SETUP demo_frames)
heartloop_cli_test(movie_baseline_layout EXIT 0
  ARGS movie ${WORK}/demo --layout baseline --fps 2
  STDOUT "movies/baseline.mp4\n$" PRESENT ${WORK}/demo/movies/baseline_frames/panel_0001.png)
heartloop_cli_test(movie_one_series EXIT 0
  ARGS movie ${WORK}/demo --field S_ff --out ${WORK}/demo_S_ff.mp4
  STDOUT "demo_S_ff.mp4\n$" PRESENT ${WORK}/demo_S_ff.mp4)
heartloop_cli_test(movie_unknown_series EXIT 2 ONE_LINE
  ARGS movie ${WORK}/demo --field nope
  STDERR "--field nope: no nope_NNNN.png in .*images .there: S_ff, S_nn, S_ss, calcium")
heartloop_cli_test(movie_without_images EXIT 2 ONE_LINE
  ARGS movie ${DATA} --field calcium STDERR "no images/ folder")
heartloop_cli_test(movie_without_ffmpeg EXIT 1 ONE_LINE
  ARGS movie ${WORK}/demo --field calcium --out ${WORK}/no_ffmpeg.mp4
  STDERR "ffmpeg not found on PATH" ABSENT ${WORK}/no_ffmpeg.mp4)
set_tests_properties(cli.movie_without_ffmpeg PROPERTIES ENVIRONMENT "PATH=/nonexistent")
# --out checked before anything is written; a truncated frame refused
# (ffmpeg would drop it and write a shorter movie).
heartloop_cli_test(movie_out_is_a_folder EXIT 2 ONE_LINE
  ARGS movie ${WORK}/demo --field calcium --out ${WORK}
  STDERR "--out .*: is a folder .name the movie file, NAME.mp4.")
heartloop_cli_test(movie_out_in_a_missing_folder EXIT 2 ONE_LINE
  ARGS movie ${WORK}/demo --field calcium --out ${WORK}/no_such_folder/m.mp4
  STDERR "--out .*m.mp4: no folder .*no_such_folder\n$" ABSENT ${WORK}/no_such_folder)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME cli.movie_truncated_frame_folder
         COMMAND Python3::Interpreter -c
                 "import glob, os, shutil, sys; src, dst = sys.argv[1:3]; shutil.rmtree(dst, True); os.makedirs(dst + '/images'); frames = sorted(glob.glob(src + '/images/calcium_*.png')); [shutil.copy(f, dst + '/images') for f in frames]; last = dst + '/images/' + os.path.basename(frames[-1]); data = open(last, 'rb').read(); open(last, 'wb').write(data[:len(data) // 2])"
                 ${WORK}/demo ${WORK}/movie_truncated)
set_tests_properties(cli.movie_truncated_frame_folder PROPERTIES LABELS cli
                     FIXTURES_REQUIRED demo_frames FIXTURES_SETUP truncated_frame)
heartloop_cli_test(movie_truncated_frame EXIT 2 ONE_LINE
  ARGS movie ${WORK}/movie_truncated --field calcium
  STDERR "calcium_[0-9]+[.]png: " ABSENT ${WORK}/movie_truncated/movies)
set_tests_properties(cli.movie_truncated_frame PROPERTIES FIXTURES_REQUIRED truncated_frame)
set_tests_properties(cli.movie_baseline_layout cli.movie_one_series cli.movie_unknown_series
                     cli.movie_without_ffmpeg cli.movie_out_is_a_folder
                     cli.movie_out_in_a_missing_folder PROPERTIES FIXTURES_REQUIRED demo_frames)

# heartloop render RUN_DIR (identity with the run's frames: tests/visual):
# other settings; bad input.
heartloop_cli_test(render_run_other_settings EXIT 0
  ARGS render ${WORK}/demo --field S_ff --frames 1 --camera posterior --slice
       --size 320x240 --colormap sequential --out ${WORK}/demo_rendered
  STDOUT "demo_rendered\n$" PRESENT ${WORK}/demo_rendered/S_ff_0001.png)
heartloop_cli_test(render_run_unknown_field EXIT 2 ONE_LINE
  ARGS render ${WORK}/demo --field nope
  STDERR "--field nope: not a frame of a run .potential, calcium, displacement, S_ff, S_ss, S_nn, fibers, pv_loop.")
heartloop_cli_test(render_run_frames_out_of_range EXIT 2 ONE_LINE
  ARGS render ${WORK}/demo --frames 1-7
  STDERR "--frames 1-7: expected N or A-B within the run's 2 saved states .0-1.")
heartloop_cli_test(render_run_bad_size EXIT 2 ONE_LINE
  ARGS render ${WORK}/demo --size 800by600
  STDERR "--size 800by600: expected WxH, width 64 to 8000 and height 64 to 8000 px")
heartloop_cli_test(render_not_a_run EXIT 2 ONE_LINE
  ARGS render ${DATA} STDERR "scene.resolved.prm: entry 'RUN_DIR': missing: not the folder of a heartloop run")
set_tests_properties(cli.render_run_other_settings
                     cli.render_run_unknown_field cli.render_run_frames_out_of_range
                     cli.render_run_bad_size PROPERTIES FIXTURES_REQUIRED demo_frames)

# heartloop replay: the server's protocol and safety (no browser), bad input.
add_test(NAME cli.replay_server
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/replay_server.py
                 $<TARGET_FILE:heartloop> ${WORK}/demo)
# Slow clients: header, request and idle timeouts, the connection bound and
# SIGTERM whatever the clients do (about 20 s, local).
add_test(NAME cli.replay_slow_clients
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/replay_slow_clients.py
                 $<TARGET_FILE:heartloop> ${WORK}/demo)
heartloop_cli_test(replay_not_a_run EXIT 2 ONE_LINE
  ARGS replay ${DATA} STDERR "scene.resolved.prm: entry 'RUN_DIR': missing: not the folder of a heartloop run")
heartloop_cli_test(replay_bad_size EXIT 2 ONE_LINE
  ARGS replay ${WORK}/demo --size 100x100 STDERR "--size 100x100: expected WxH, width 400 to 4000 and height 300 to 4000 px")
heartloop_cli_test(replay_script_without_out EXIT 2 ONE_LINE
  ARGS replay ${WORK}/demo --script ${DATA}/replay_bad_event.json STDERR "--script and --out go together")
heartloop_cli_test(replay_script_unknown_event EXIT 2 ONE_LINE
  ARGS replay ${WORK}/demo --script ${DATA}/replay_bad_event.json --out ${WORK}/replay_bad
  STDERR "replay_bad_event.json: entry 'frames.1..events.0..type': expected mouse_move, mouse_down"
  ABSENT ${WORK}/replay_bad)
heartloop_cli_test(replay_script_syntax_error EXIT 2 ONE_LINE
  ARGS replay ${WORK}/demo --script ${DATA}/replay_syntax.json --out ${WORK}/replay_syntax
  STDERR "replay_syntax.json:3: entry '--script': not valid JSON" ABSENT ${WORK}/replay_syntax)
# A damaged saved state (not the first, which is read before anything else)
# is said in the frame and in the state, and the replay goes on.
add_test(NAME cli.replay_damaged_state_folder
         COMMAND Python3::Interpreter -c
                 "import shutil, sys; src, dst = sys.argv[1:3]; shutil.rmtree(dst, True); shutil.copytree(src, dst); f = dst + '/vtu/mechanics_surface_0001.vtu'; data = open(f, 'rb').read(); open(f, 'wb').write(data[:300])"
                 ${WORK}/demo ${WORK}/replay_damaged_run)
set_tests_properties(cli.replay_damaged_state_folder PROPERTIES LABELS cli
                     FIXTURES_REQUIRED demo_frames FIXTURES_SETUP damaged_state)
heartloop_cli_test(replay_damaged_state EXIT 0
  ARGS replay ${WORK}/replay_damaged_run --script ${DATA}/replay_last_state.json
  --out ${WORK}/replay_damaged FRESH ${WORK}/replay_damaged
  PRESENT ${WORK}/replay_damaged/state.json
  PRESENT_MATCHES "\"error\": \"cannot draw this view: [^\"]*mechanics_surface_0001.vtu: not a readable VTU")
set_tests_properties(cli.replay_damaged_state PROPERTIES FIXTURES_REQUIRED damaged_state)
set_tests_properties(cli.replay_server cli.replay_slow_clients cli.replay_bad_size cli.replay_script_without_out
                     cli.replay_script_unknown_event cli.replay_script_syntax_error
                     PROPERTIES FIXTURES_REQUIRED demo_frames)

heartloop_count_mpi_ranks()
