// The 3D-0D run: set-up, end-diastolic inflation, SIS loop, outputs.
#include "app/run/coupled_run.h"

#include "app/exit_codes.h"
#include "app/outputs/circulation_outputs.h"
#include "app/outputs/circulation_plots.h"
#include "app/outputs/field_frames.h"
#include "app/outputs/saved_state.h"
#include "app/outputs/wall_outputs.h"
#include "app/run/coupled_checkpoint.h"
#include "app/run/limit_cycle_report.h"
#include "app/run/signal_flag.h"
#include "app/scene/scene_loading.h"
#include "render/backends/figure_renderer.h"
#include "render/backends/png_file.h"
#include "solver/circulation/state_file.h"
#include "solver/core/input_error.h"
#include "solver/core/progress_reporter.h"
#include "solver/core/units.h"
#include "solver/coupling/coupled_model.h"
#include "solver/io/atomic_file.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

namespace app
{
  namespace
  {
    namespace fs = std::filesystem;
    using solver::circulation::CirculationState;
    using solver::circulation::CirculationTrace;
    using solver::coupling::CoupledModel;
    using solver::coupling::Electromechanics;
    using solver::mechanics::NewtonDivergence;

    /// Omega_0's record in coupled_report.json.
    nlohmann::ordered_json
    reference_json(const solver::coupling::ReferenceRecovery &recovery)
    {
      nlohmann::ordered_json json;
      json["resting_permissivity"] = recovery.resting_permissivity;
      json["residual_tension_Pa"]  = recovery.residual_tension;
      json["wall_s"]               = recovery.wall_time;
      for (const auto &it : recovery.iterations)
        {
          json["mismatch_mm"].push_back(solver::core::millimetre_per_metre *
                                        it.mismatch);
          json["newton_iterations"].push_back(it.newton_iterations);
        }
      json["imaged_lv_volume_mL"] =
        solver::core::millilitre_per_cubic_metre * recovery.imaged_lv_volume;
      json["reference_lv_volume_mL"] =
        solver::core::millilitre_per_cubic_metre * recovery.reference_lv_volume;
      return json;
    }
  } // namespace

  int
  run_coupled(solver::core::Scene       &scene,
              const HeartloopParameters &parameters,
              const CirculationState    &initial_state,
              const std::string         &scene_file,
              const fs::path            &out,
              const bool                 resume)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool is_root  = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    const auto start    = std::chrono::steady_clock::now();
    const auto say      = [&](const std::string &what) {
      if (is_root)
        std::cerr << "heartloop: " << what << '\n';
    };
    const solver::coupling::CouplingParameters &coupling = parameters.coupling;

    // 1. Meshes, the force model's weights: bad input before output.
    std::optional<CoupledModel> coupled;
    try
      {
        coupled.emplace(parameters, comm);
      }
    catch (const solver::core::InputError &error)
      {
        say("error: " + std::string(scene.locate(error).what()));
        return bad_input;
      }
    if (parameters.electrophysiology.ionic_model ==
          solver::ep::MonodomainParameters::IonicModel::ttp06 &&
        parameters.ep_run.prepacing_beats > 0)
      coupled->set_cell_state(prepaced_cell(parameters, comm));
    const auto &mechanics_mesh = coupled->mechanics_mesh();

    // 1b. Resuming: the records of the latest checkpoint, checked against
    // the scene before anything is computed.
    std::string resolved_scene;
    {
      std::ostringstream resolved;
      scene.print(resolved);
      resolved_scene = resolved.str();
    }
    const CoupledCheckpoints        checkpoints(out, comm);
    std::optional<fs::path>         checkpoint;
    std::optional<CoupledRunRecord> record;
    if (resume)
      try
        {
          checkpoint = checkpoints.latest();
          record     = checkpoints.read_record(*checkpoint, resolved_scene);
          if (record->coarse_vertices.size() != mechanics_mesh.n_vertices())
            throw solver::core::InputError(
              "--resume",
              checkpoint->string() + " holds " +
                std::to_string(record->coarse_vertices.size()) +
                " mesh vertices, the scene's mesh has " +
                std::to_string(mechanics_mesh.n_vertices()));
          say("resuming from " + checkpoint->string() +
              " at t = " + std::to_string(record->trace.time.back()) + " s");
        }
      catch (const solver::core::InputError &error)
        {
          say("error: " + std::string(scene.locate(error).what()));
          return bad_input;
        }

    // 2. The stress-free reference configuration (paper Sec. 2.3); the EP
    // mesh, nested in it, is refined from Omega_0. A resumed run takes it
    // from the checkpoint.
    nlohmann::ordered_json report;
    const auto            &reference = coupling.reference_configuration;
    if (record)
      {
        report = record->report;
        if (reference.recover)
          coupled->move_to_reference(record->coarse_vertices);
      }
    else if (reference.recover)
      {
        say("recovering the stress-free reference configuration (p~ = " +
            std::to_string(reference.lv_pressure) + " / " +
            std::to_string(reference.rv_pressure) + " Pa, T~_a P_0 = " +
            std::to_string(coupled->residual_tension().first) + " Pa) ...");
        try
          {
            report["reference_configuration"] =
              reference_json(coupled->recover_reference_configuration());
            const auto        &json = report["reference_configuration"];
            std::ostringstream line;
            line << "Omega_0 in " << json["mismatch_mm"].size()
                 << " iterations (vertex mismatch "
                 << json["mismatch_mm"].back().get<double>() << " mm), LV "
                 << json["imaged_lv_volume_mL"].get<double>() << " -> "
                 << json["reference_lv_volume_mL"].get<double>() << " mL";
            say(line.str());
          }
        catch (const std::exception &failure)
          {
            say("error: " + std::string(failure.what()));
            return run_failure;
          }
      }
    coupled->refine_and_generate_fibers();
    const solver::fibers::FiberField &fibers = coupled->fibers();

    // 3. The model at the circulation's state, inflated to its V_LV, V_RV
    // (Sec. 2.3); again for the restart of the limit-cycle procedure.
    Electromechanics *model = nullptr;
    // The inflation's (V [mL], p [mmHg]) per step: a simulated EDPVR.
    std::array<std::vector<solver::circulation::PressureVolumeSample>, 2> edpvr;
    const auto start_model = [&](const CirculationState &state) -> int {
      try
        {
          model = &coupled->start(state);
        }
      catch (const solver::core::InputError &error)
        {
          say("error: " + std::string(scene.locate(error).what()));
          return bad_input;
        }
      const std::array<double, 2> unloaded = model->volumes_mL();
      try
        {
          const solver::coupling::Inflation inflation  = coupled->inflate();
          unsigned                          iterations = 0;
          for (const auto &step : inflation.steps)
            iterations += step.newton.iterations;
          for (unsigned k = 0; k < 2; ++k)
            edpvr[k].insert(edpvr[k].end(),
                            inflation.edpvr[k].begin(),
                            inflation.edpvr[k].end());
          report["inflation"] = {
            {"steps", inflation.steps.size()},
            {"newton_iterations", iterations},
            {"lv_pressure_mmHg", model->pressures_mmHg()[0]},
            {"rv_pressure_mmHg", model->pressures_mmHg()[1]}};
        }
      catch (const NewtonDivergence &failure)
        {
          std::ostringstream message;
          message << "the end-diastolic inflation does not reach V_LV = "
                  << state[CirculationState::V_LV]
                  << " mL, V_RV = " << state[CirculationState::V_RV]
                  << " mL from the unloaded geometry (LV " << unloaded[0]
                  << " mL, RV " << unloaded[1] << " mL): " << failure.what()
                  << "; choose volumes this geometry can hold";
          // Located at the scene line that set V_LV (or --set).
          say("error: " +
              std::string(scene
                            .locate(solver::core::InputError(
                              "circulation/initial state/V_LV", message.str()))
                            .what()));
          return bad_input;
        }
      return success;
    };
    if (record)
      {
        // Resumed: the state of the checkpoint replaces the inflation and
        // the limit-cycle procedure (both done before it was written).
        try
          {
            model = &coupled->start(initial_state);
            checkpoints.read_model(*checkpoint, *model);
          }
        catch (const solver::core::InputError &error)
          {
            say("error: " + std::string(scene.locate(error).what()));
            return bad_input;
          }
      }
    else if (const int code = start_model(initial_state); code != success)
      return code;

    // 3b. The limit cycle by the 3D-0D-3D procedure (Sec. 3.3).
    if (coupling.limit_cycle.emulator && !record)
      {
        const solver::coupling::LimitCycleApproach approach =
          approach_limit_cycle(*model, parameters, edpvr, is_root);
        report["limit_cycle"] = limit_cycle_report(approach);
        if (!approach.failure.empty())
          {
            // What exists: the procedure's report.
            if (is_root)
              {
                fs::create_directories(out);
                report["failure"] = approach.failure;
                solver::io::AtomicFile::write(out / "coupled_report.json",
                                              report.dump(2) + "\n");
              }
            say("run failed: " + approach.failure +
                "; coupled_report.json in " + out.string());
            return run_failure;
          }
        const CirculationState restart = approach.restart;
        say("restarting the 3D-0D model from the emulator's limit cycle");
        if (const int code = start_model(restart); code != success)
          return code;
      }

    // 4. Output folder.
    if (is_root)
      {
        fs::create_directories(out / "vtu");
        if (coupling.frames)
          fs::create_directories(out / "images");
        solver::io::AtomicFile::write(out / "scene.resolved.prm",
                                      resolved_scene);
      }

    // 5. The SIS loop; the trace holds the 0D state with the multipliers,
    // the wall trace LFS/WT/stress samples at the same times.
    CirculationTrace                   trace;
    WallTrace                          wall;
    const solver::analysis::WallMotion wall_motion(model->mechanics());
    double                             output_wall_s = 0;
    const auto                         sample        = [&]() {
      const auto started = std::chrono::steady_clock::now();
      wall.push_back(wall_motion.measure());
      trace.time.push_back(model->time());
      trace.states.push_back(model->circulation_state());
      trace.pressures.push_back(model->chamber_pressures());
      trace.flows.push_back(
        model->circulation().valve_flows(trace.pressures.back(),
                                         trace.states.back()));
      trace.blood_volume.push_back(model->total_blood_volume());
      output_wall_s += std::chrono::duration<double>(
                         std::chrono::steady_clock::now() - started)
                         .count();
    };
    const double dt = model->time_step();
    const double duration =
      coupling.duration > 0
        ? coupling.duration
        : parameters.time.n_beats * parameters.time.heartbeat_period;
    const unsigned n_steps = static_cast<unsigned>(std::lround(duration / dt));
    const unsigned every   = std::max(
      1u, static_cast<unsigned>(std::lround(coupling.output_interval / dt)));
    std::unique_ptr<render::SurfaceRenderer> renderer;
    std::unique_ptr<render::FigureRenderer>  plotter;
    if (is_root && coupling.frames)
      {
        renderer =
          std::make_unique<render::SurfaceRenderer>(parameters.plots.font_size);
        plotter =
          std::make_unique<render::FigureRenderer>(parameters.plots.font_size);
      }
    solver::core::TimeParameters coupled_time = parameters.time;
    coupled_time.time_step                    = dt;
    // The PV loops so far with a marker at the current state.
    const auto write_pv_frame = [&](const std::string &tag,
                                    const std::string &when) {
      render::write_png(
        out / "images" / ("pv_loop_" + tag + ".png"),
        plotter->render(pv_loop_frame_figure(
          trace, trace.size() - 1, coupled_time, parameters.plots, when)));
    };
    std::vector<std::pair<double, std::string>> series;
    unsigned                                    frame  = 0;
    const auto                                  output = [&]() {
      const auto started = std::chrono::steady_clock::now();
      char       name[48];
      std::snprintf(name, sizeof name, "vtu/mechanics_%04u.vtu", frame);
      model->mechanics().write_vtu((out / name).string(), &fibers);
      series.emplace_back(model->time(), name);
      std::snprintf(name, sizeof name, "vtu/ep_%04u.vtu", frame);
      model->electrophysiology().write_vtu((out / name).string());
      // The saved state's surfaces (what heartloop render and replay draw),
      // and the frames drawn from exactly those numbers.
      const auto mechanics_surface =
        gather_mechanics_surface(mechanics_mesh, model->mechanics(), &fibers);
      const auto ep_surface =
        gather_ep_surface(coupled->ep_mesh(), model->electrophysiology());
      if (is_root)
        {
          const SavedState state{frame,
                                 model->time(),
                                 solver::core::second_per_millisecond *
                                   model->electrophysiology().time(),
                                 mechanics_surface,
                                 ep_surface};
          state.write(out);
          if (coupling.frames)
            {
              state.write_frames(run_style(parameters),
                                 *renderer,
                                 out / "images");
              write_pv_frame(state.tag(), state.when());
            }
        }
      ++frame;
      output_wall_s += std::chrono::duration<double>(
                         std::chrono::steady_clock::now() - started)
                         .count();
    };
    nlohmann::ordered_json         steps = nlohmann::ordered_json::array();
    std::string                    failure;
    solver::core::ProgressReporter progress(duration,
                                            parameters.time.heartbeat_period);
    // Checkpoints every coupling/checkpoint interval, at the end and on
    // SIGINT/SIGTERM (the step in progress is finished first).
    const unsigned checkpoint_every =
      coupling.checkpoint_interval > 0
        ? std::max(1u,
                   static_cast<unsigned>(
                     std::lround(coupling.checkpoint_interval / dt)))
        : 0;
    double     previous_wall_s  = 0;
    unsigned   first_step       = 1;
    const auto write_checkpoint = [&](const unsigned n) {
      const auto       started = std::chrono::steady_clock::now();
      CoupledRunRecord now;
      now.step   = n;
      now.frame  = frame;
      now.wall_s = previous_wall_s + std::chrono::duration<double>(
                                       std::chrono::steady_clock::now() - start)
                                       .count();
      now.output_wall_s = output_wall_s;
      if (is_root) // only rank 0 writes the records
        {
          now.trace           = trace;
          now.wall            = wall;
          now.series          = series;
          now.steps           = steps;
          now.report          = report;
          now.coarse_vertices = mechanics_mesh.get_vertices();
        }
      checkpoints.write(*model, now, resolved_scene, coupling.checkpoints_kept);
      output_wall_s += std::chrono::duration<double>(
                         std::chrono::steady_clock::now() - started)
                         .count();
    };
    if (record)
      {
        trace           = record->trace;
        wall            = record->wall;
        series          = record->series;
        steps           = record->steps;
        frame           = record->frame;
        previous_wall_s = record->wall_s;
        output_wall_s   = record->output_wall_s;
        first_step      = record->step + 1;
        progress.set_start_time(model->time());
      }
    else
      {
        sample();
        output();
      }
    const SignalFlag signals;
    bool             stopped = false;
    for (unsigned n = first_step; n <= n_steps; ++n)
      {
        try
          {
            const auto step = model->step();
            steps.push_back({{"t_s", model->time()},
                             {"newton", step.newton.iterations},
                             {"gmres", step.newton.linear_iterations}});
          }
        catch (const std::exception &error)
          {
            failure = error.what();
            break;
          }
        sample();
        if (n % every == 0 || n == n_steps)
          output();
        if (is_root)
          progress.update(model->time());
        stopped = signals.raised(comm);
        if (stopped || n == n_steps ||
            (checkpoint_every > 0 && n % checkpoint_every == 0))
          write_checkpoint(n);
        if (stopped)
          break;
      }
    if (is_root && failure.empty() && !stopped)
      progress.finish();
    else if (is_root)
      progress.interrupt();
    if (!failure.empty())
      output(); // the last accepted mechanics state, the EP state reached

    // 6. Records (also after a failure: what exists).
    const std::pair<double, double> activation =
      total_activation_time(model->electrophysiology());
    if (is_root)
      {
        std::ostringstream pvd;
        dealii::DataOutBase::write_pvd_record(pvd, series);
        solver::io::AtomicFile::write(out / "electromechanics.pvd", pvd.str());
        solver::io::AtomicFile traces(out / "traces.csv");
        trace.write_csv(traces.stream(), 1);
        traces.commit();
        solver::circulation::write_state_file(out / "final_state.json",
                                              trace.states.back(),
                                              trace.time.back());
        nlohmann::ordered_json biomarkers =
          biomarkers_json(trace, coupled_time, scene_file);
        biomarkers["tissue"] = wall_biomarkers_json(
          trace, wall, coupled_time.n_steps_per_beat(), activation);
        solver::io::AtomicFile::write(out / "biomarkers.json",
                                      biomarkers.dump(2) + "\n");
        write_wall_csv(trace, wall, out / "wall_traces.csv");
        // The output frame closest to end systole, for report.md.
        std::string end_systole_frame;
        if (coupling.frames && !series.empty())
          {
            const double end_systole =
              biomarkers["tissue"]["end_systole_s"].get<double>();
            std::size_t closest = 0;
            for (std::size_t k = 0; k < series.size(); ++k)
              if (std::abs(series[k].first - end_systole) <
                  std::abs(series[closest].first - end_systole))
                closest = k;
            char tag[16];
            std::snprintf(tag, sizeof tag, "%04zu", closest);
            end_systole_frame = tag;
          }
        write_report(biomarkers, out, end_systole_frame);
        if (parameters.plots.enabled && trace.size() > 1)
          {
            HeartloopParameters plotted = parameters;
            plotted.time                = coupled_time;
            write_plots(trace, plotted, out / "plots");
          }
        const auto &split = model->time_split();
        report["dofs"]    = {
             {"mechanics", model->mechanics().dof_handler().n_dofs()},
             {"ep", model->electrophysiology().dof_handler().n_dofs()}};
        report["ranks"]       = dealii::Utilities::MPI::n_mpi_processes(comm);
        report["time_step_s"] = dt;
        report["substeps"]    = coupling.substeps;
        report["wall_time_s"] = {{"total",
                                  previous_wall_s +
                                    std::chrono::duration<double>(
                                      std::chrono::steady_clock::now() - start)
                                      .count()},
                                 {"electrophysiology", split.electrophysiology},
                                 {"activation", split.activation},
                                 {"mechanics", split.mechanics},
                                 {"circulation", split.circulation},
                                 {"output", output_wall_s}};
        if (record)
          report["resumed_from"] = checkpoint->string();
        report["steps"]   = steps;
        report["failure"] = failure;
        solver::io::AtomicFile::write(out / "coupled_report.json",
                                      report.dump(2) + "\n");
      }
    // mpirun aborts the job when the first rank exits with a non-zero code:
    // no rank leaves before rank 0's records are complete.
    MPI_Barrier(comm);
    if (!failure.empty())
      {
        say("run failed: " + failure + "; outputs so far in " + out.string());
        return run_failure;
      }
    if (stopped)
      {
        char when[64];
        std::snprintf(when, sizeof when, "%.4g", model->time());
        say(std::string("interrupted (signal ") +
            std::to_string(SignalFlag::signal()) + ") at t = " + when +
            " s; checkpoint and outputs so far in " + out.string() +
            "; continue with: heartloop run " + scene_file + " --resume " +
            out.string());
        return interrupted;
      }
    if (is_root)
      std::cout << fs::absolute(out).lexically_normal().string() << '\n';
    return success;
  }
} // namespace app
