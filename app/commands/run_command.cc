// The run command, as numbered steps: scene, state, output folder, time
// loop, traces, biomarkers, plots.
#include "app/commands/run_command.h"

#include "app/exit_codes.h"
#include "app/outputs/circulation_outputs.h"
#include "app/outputs/circulation_plots.h"
#include "app/run/coupled_run.h"
#include "app/scene/heartloop_parameters.h"
#include "app/scene/scene_loading.h"

#include "render/backends/figure_renderer.h"
#include "render/backends/png_file.h"
#include "solver/analysis/ventricle_biomarkers.h"
#include "solver/circulation/circulation_simulation.h"
#include "solver/circulation/limit_cycle.h"
#include "solver/circulation/state_file.h"
#include "solver/core/input_error.h"
#include "solver/core/progress_reporter.h"
#include "solver/core/scene.h"
#include "solver/io/atomic_file.h"

#include <deal.II/base/mpi.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace app
{
  namespace
  {
    using solver::circulation::CirculationState;
    using solver::circulation::CirculationTrace;
    namespace fs = std::filesystem;
  } // namespace

  CLI::App *
  add_run_command(CLI::App &app, RunOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "run",
      "Run a scene: 0D circulation or the coupled 3D-0D model\n\n"
      "Run a scene: the closed-loop circulation with 0D ventricles, or with "
      "coupling/enabled = true the 3D-0D electromechanics (EP, activation, "
      "mechanics with the cavity volumes as constraints); writes "
      "scene.resolved.prm, traces.csv, biomarkers.json, final_state.json and "
      "plots/ (3D-0D: also vtu/, images/, coupled_report.json and "
      "checkpoints/) into the output folder, whose path is printed last. "
      "SIGINT/SIGTERM stop a 3D-0D run after the current step with a "
      "checkpoint (exit 3); --resume continues it.");
    command
      ->add_option("SCENE", options.scene_file, "scene file (.prm or .json)")
      ->required();
    command->add_option("--out",
                        options.output_directory,
                        "output folder (default: out/<scene name>)");
    command->add_option("--set",
                        options.overrides,
                        "override an entry: section/entry=value (repeatable)");
    command->add_option("--resume",
                        options.resume_directory,
                        "continue the 3D-0D run in this folder from its "
                        "latest checkpoint (the same scene, only its length "
                        "and checkpoint entries may change; the same number "
                        "of ranks); outputs go on in that folder");
    return command;
  }

  int
  run(const RunOptions &options)
  {
    const bool is_root =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

    // 1. Scene: read, override, parse; every error before any output.
    solver::core::Scene scene(HeartloopParameters::declare);
    HeartloopParameters parameters;
    CirculationState    initial_state;
    try
      {
        scene.read(options.scene_file);
        for (const auto &assignment : options.overrides)
          scene.override_entry(assignment);
        parameters.parse(scene);

        // 2. Initial state: the scene's entries or a state file.
        initial_state = parameters.circulation.initial_state;
        if (!parameters.circulation.initial_state_file.empty())
          initial_state = solver::circulation::read_state_file(
            scene.resolve_path("circulation/initial state/state file",
                               parameters.circulation.initial_state_file));
      }
    catch (const std::exception &error)
      {
        // InputError names file, line and entry; anything else thrown while
        // reading (a deal.II pattern, say) is still the input's fault.
        if (is_root)
          std::cerr << "heartloop: error: " << error.what() << '\n';
        return bad_input;
      }

    // The circulation's own limit cycle as the initial state: the 0D model
    // alone, milliseconds; the same on every rank.
    if (parameters.circulation.start_at_limit_cycle)
      try
        {
          const auto settled = solver::circulation::settle_circulation(
            parameters.circulation,
            parameters.time.heartbeat_period,
            initial_state);
          initial_state = settled.state;
          using S       = CirculationState;
          if (is_root)
            std::cout << "circulation: the 0D limit cycle (1e-4) in "
                      << settled.beats.size() << " beats; starting from V_LV "
                      << initial_state[S::V_LV] << ", V_RV "
                      << initial_state[S::V_RV] << " mL, V_LA "
                      << initial_state[S::V_LA] << ", V_RA "
                      << initial_state[S::V_RA] << " mL, p_VEN_PUL "
                      << initial_state[S::p_VEN_PUL] << ", p_VEN_SYS "
                      << initial_state[S::p_VEN_SYS] << " mmHg\n";
        }
      catch (const std::exception &error)
        {
          if (is_root)
            std::cerr << "heartloop: run failed: " << error.what() << '\n';
          return run_failure;
        }

    // 3. Output folder, and exactly what runs: a state file is recorded by
    // its absolute path, so that the resolved scene reruns from anywhere.
    const bool     resume = !options.resume_directory.empty();
    const fs::path out =
      resume ? fs::path(options.resume_directory)
      : options.output_directory.empty()
        ? fs::path("out") / fs::path(options.scene_file).stem()
        : fs::path(options.output_directory);
    std::error_code ignored;
    const auto      refuse = [&](const std::string &why) {
      if (is_root)
        std::cerr << "heartloop: error: --resume " << out.string() << ": "
                  << why << '\n';
      return bad_input;
    };
    if (resume && !options.output_directory.empty() &&
        fs::weakly_canonical(options.output_directory) !=
          fs::weakly_canonical(out))
      return refuse("a resumed run writes into its own folder; drop --out");
    if (resume && !parameters.coupling.enabled)
      return refuse("checkpoints are written by 3D-0D runs "
                    "(coupling/enabled = true); a 0D run takes seconds, "
                    "rerun it");
    if (resume && !fs::is_directory(out, ignored))
      return refuse("no such folder");
    if (const std::string refusal = output_refusal("--out", out, true);
        !refusal.empty())
      {
        if (is_root)
          std::cerr << "heartloop: error: " << refusal << '\n';
        return bad_input;
      }
    if (!parameters.circulation.initial_state_file.empty())
      scene.override_entry(
        "circulation/initial state/state file=" +
        fs::absolute(
          scene.resolve_path("circulation/initial state/state file",
                             parameters.circulation.initial_state_file))
          .lexically_normal()
          .string());
    if (parameters.coupling.enabled)
      try
        {
          return run_coupled(scene,
                             parameters,
                             initial_state,
                             options.scene_file,
                             options.overrides,
                             out,
                             resume);
        }
      catch (const std::exception &error)
        {
          if (is_root)
            std::cerr << "heartloop: run failed: " << error.what() << '\n';
          return run_failure;
        }
    try
      {
        if (is_root)
          {
            fs::create_directories(out);
            std::ostringstream resolved;
            scene.print(resolved);
            solver::io::AtomicFile::write(out / "scene.resolved.prm",
                                          resolved.str());
          }

        // 4. Time loop.
        solver::circulation::CirculationSimulation simulation(
          parameters.circulation, parameters.time);
        solver::core::ProgressReporter progress(
          parameters.time.n_beats * parameters.time.heartbeat_period,
          parameters.time.heartbeat_period);
        const CirculationTrace trace =
          simulation.run(initial_state, [&](const double t) {
            if (is_root)
              progress.update(t);
          });
        if (is_root && trace.failure.empty())
          progress.finish();
        else if (is_root)
          progress.interrupt();

        // 5. Traces, state, biomarkers, plots (what exists, even on failure).
        if (is_root)
          {
            solver::io::AtomicFile traces(out / "traces.csv");
            trace.write_csv(traces.stream(), parameters.time.trace_interval);
            traces.commit();
            solver::circulation::write_state_file(out / "final_state.json",
                                                  trace.states.back(),
                                                  trace.time.back());
            solver::io::AtomicFile::write(out / "biomarkers.json",
                                          biomarkers_json(trace,
                                                          parameters.time,
                                                          options.scene_file)
                                              .dump(2) +
                                            "\n");
            if (parameters.plots.enabled && trace.size() > 1)
              write_plots(trace, parameters, out / "plots");
            else
              remove_plots(out / "plots");
          }
        if (!trace.failure.empty())
          {
            if (is_root)
              std::cerr << "heartloop: run failed: " << trace.failure
                        << "; outputs so far in " << out.string() << '\n';
            return run_failure;
          }
      }
    catch (const std::exception &error)
      {
        if (is_root)
          std::cerr << "heartloop: run failed: " << error.what() << '\n';
        return run_failure;
      }

    if (is_root)
      std::cout << fs::absolute(out).lexically_normal().string() << '\n';
    return success;
  }
} // namespace app
