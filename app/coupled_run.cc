// The 3D-0D run: set-up, end-diastolic inflation, SIS loop, outputs.
#include "app/coupled_run.h"

#include "app/circulation_outputs.h"
#include "app/exit_codes.h"
#include "app/field_frames.h"
#include "app/limit_cycle_run.h"
#include "app/wall_outputs.h"
#include "solver/activation/active_force_model.h"
#include "solver/activation/rdq18_ann.h"
#include "solver/circulation/state_file.h"
#include "solver/core/input_error.h"
#include "solver/core/progress_reporter.h"
#include "solver/coupling/electromechanics.h"
#include "solver/coupling/reference_configuration.h"
#include "solver/fibers/fiber_generator.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/io/atomic_file.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace app
{
  namespace
  {
    namespace fs = std::filesystem;
    using solver::circulation::CirculationState;
    using solver::circulation::CirculationTrace;
    using solver::coupling::Electromechanics;
    using solver::geometry::CavityVolume;
    using solver::mechanics::NewtonDivergence;
    namespace id = solver::geometry::boundary_id;
  } // namespace

  int
  run_coupled(solver::core::Scene       &scene,
              const HeartloopParameters &parameters,
              const CirculationState    &initial_state,
              const std::string         &scene_file,
              const fs::path            &out)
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
    dealii::parallel::distributed::Triangulation<3> mechanics_mesh(comm),
      ep_mesh(comm);
    std::optional<solver::activation::Rdq18Ann> network;
    const auto &reference = coupling.reference_configuration;
    try
      {
        solver::geometry::BiventricleMesh(parameters.geometry)
          .create(mechanics_mesh);
        if (coupling.ep_refinements > 0)
          solver::geometry::BiventricleMesh(parameters.geometry)
            .create(ep_mesh);
        network = solver::activation::Rdq18Ann::load(
          parameters.activation.weights_folder);
        if (reference.recover && mechanics_mesh.n_global_levels() > 1)
          throw solver::core::InputError(
            "coupling/reference configuration/recover",
            "needs geometry/global refinements = 0 (Omega_0 moves the "
            "vertices of the coarse mesh); refine with coupling/ep "
            "refinements or a smaller geometry/mesh size");
      }
    catch (const solver::core::InputError &error)
      {
        say("error: " + std::string(scene.locate(error).what()));
        return bad_input;
      }
    std::optional<solver::ep::Ttp06State> cells;
    if (parameters.electrophysiology.ionic_model ==
          solver::ep::MonodomainParameters::IonicModel::ttp06 &&
        parameters.ep_run.prepacing_beats > 0)
      cells = prepaced_cell(parameters, comm);

    // 2. The stress-free reference configuration (paper Sec. 2.3); the EP
    // mesh, nested in it, is refined from Omega_0.
    nlohmann::ordered_json report;
    if (reference.recover)
      {
        const double calcium = cells
                                 ? 1e3 * (*cells)[solver::ep::Ttp06State::Ca_i]
                                 : parameters.activation.initial_calcium;
        const double resting_permissivity =
          solver::activation::Rdq18Ann::permissivity(
            solver::activation::ActiveForceModel::steady_state(*network,
                                                               calcium,
                                                               2.2));
        const double scale = reference.residual_tension * resting_permissivity;
        const double ratio = reference.residual_contractility_ratio;
        const auto   tension = [scale, ratio](const double xi_hat) {
          return scale * (xi_hat + ratio * (1 - xi_hat));
        };
        say("recovering the stress-free reference configuration (p~ = " +
            std::to_string(reference.lv_pressure) + " / " +
            std::to_string(reference.rv_pressure) +
            " Pa, T~_a P_0 = " + std::to_string(scale) + " Pa) ...");
        const double imaged_lv =
          CavityVolume({id::lv_endocardium},
                       CavityVolume::lid_from_base(mechanics_mesh,
                                                   {id::lv_endocardium},
                                                   id::base))
            .reference(mechanics_mesh);
        try
          {
            const auto started = std::chrono::steady_clock::now();
            const auto iterations =
              solver::coupling::ReferenceConfiguration(reference,
                                                       parameters.mechanics,
                                                       parameters.fibers,
                                                       tension)
                .recover(mechanics_mesh);
            auto &json                   = report["reference_configuration"];
            json["resting_permissivity"] = resting_permissivity;
            json["residual_tension_Pa"]  = scale;
            json["wall_s"]               = std::chrono::duration<double>(
                               std::chrono::steady_clock::now() - started)
                               .count();
            for (const auto &it : iterations)
              {
                json["mismatch_mm"].push_back(1e3 * it.mismatch);
                json["newton_iterations"].push_back(it.newton_iterations);
              }
            json["imaged_lv_volume_mL"] = 1e6 * imaged_lv;
            json["reference_lv_volume_mL"] =
              1e6 *
              CavityVolume({id::lv_endocardium},
                           CavityVolume::lid_from_base(mechanics_mesh,
                                                       {id::lv_endocardium},
                                                       id::base))
                .reference(mechanics_mesh);
            std::ostringstream line;
            line << "Omega_0 in " << iterations.size()
                 << " iterations (vertex mismatch "
                 << 1e3 * iterations.back().mismatch << " mm), LV "
                 << json["imaged_lv_volume_mL"].get<double>() << " -> "
                 << json["reference_lv_volume_mL"].get<double>() << " mL";
            say(line.str());
          }
        catch (const std::exception &failure)
          {
            say("error: " + std::string(failure.what()));
            return run_failure;
          }
        if (coupling.ep_refinements > 0)
          solver::coupling::ReferenceConfiguration::move_vertices(
            ep_mesh, mechanics_mesh.get_vertices());
      }
    if (coupling.ep_refinements > 0)
      ep_mesh.refine_global(coupling.ep_refinements);
    const solver::fibers::FiberField fibers =
      solver::fibers::FiberGenerator(mechanics_mesh, parameters.fibers)
        .generate();
    std::optional<solver::fibers::FiberField> fine_fibers;
    if (coupling.ep_refinements > 0)
      fine_fibers =
        solver::fibers::FiberGenerator(ep_mesh, parameters.fibers).generate();
    const std::set<dealii::types::boundary_id> lv{id::lv_endocardium};
    const std::set<dealii::types::boundary_id> rv{id::rv_endocardium_free_wall,
                                                  id::rv_endocardium_septum};
    const solver::coupling::ElectromechanicsSetup setup{
      parameters.electrophysiology,
      parameters.mechanics,
      parameters.activation,
      *network,
      parameters.circulation,
      coupling,
      parameters.time.heartbeat_period,
      fibers,
      fine_fibers ? *fine_fibers : fibers,
      CavityVolume(lv,
                   CavityVolume::lid_or_from_base(
                     parameters.geometry.lv_lid, mechanics_mesh, lv, id::base)),
      CavityVolume(rv,
                   CavityVolume::lid_or_from_base(
                     parameters.geometry.rv_lid, mechanics_mesh, rv, id::base)),
      cells};
    // 3. The model at the circulation's state, inflated to its V_LV, V_RV
    // (Sec. 2.3); again for the restart of the limit-cycle procedure.
    std::unique_ptr<Electromechanics> model;
    // The inflation's (V [mL], p [mmHg]) per step: a simulated EDPVR.
    std::array<std::vector<solver::circulation::PressureVolumeSample>, 2> edpvr;
    const auto start_model = [&](const CirculationState &state) -> int {
      try
        {
          model.reset();
          model = std::make_unique<Electromechanics>(setup, state);
        }
      catch (const solver::core::InputError &error)
        {
          say("error: " + std::string(scene.locate(error).what()));
          return bad_input;
        }
      const std::array<double, 2> unloaded = model->volumes_mL();
      try
        {
          const auto inflation  = model->inflate_to_end_diastole();
          unsigned   iterations = 0;
          for (const auto &step : inflation)
            {
              iterations += step.newton.iterations;
              for (unsigned k = 0; k < 2; ++k)
                edpvr[k].push_back({0,
                                    1e6 * step.volumes[k],
                                    step.pressures[k] / 133.322387415});
            }
          report["inflation"] = {
            {"steps", inflation.size()},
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
    if (const int code = start_model(initial_state); code != success)
      return code;

    // 3b. The limit cycle by the 3D-0D-3D procedure (Sec. 3.3).
    if (coupling.limit_cycle.emulator)
      {
        LimitCycleApproach approach =
          approach_limit_cycle(*model, parameters, edpvr, is_root);
        report["limit_cycle"] = approach.report;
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
        std::ostringstream resolved;
        scene.print(resolved);
        solver::io::AtomicFile::write(out / "scene.resolved.prm",
                                      resolved.str());
      }

    // 5. The SIS loop; the trace holds the 0D state with the multipliers,
    // the wall trace LFS/WT/stress samples at the same times.
    CirculationTrace                   trace;
    WallTrace                          wall;
    const solver::analysis::WallMotion wall_motion(model->mechanics());
    const auto                         sample = [&]() {
      wall.push_back(wall_motion.measure());
      trace.time.push_back(model->time());
      trace.states.push_back(model->circulation_state());
      trace.pressures.push_back(model->chamber_pressures());
      trace.flows.push_back(
        model->circulation().valve_flows(trace.pressures.back(),
                                         trace.states.back()));
      trace.blood_volume.push_back(model->total_blood_volume());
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
    if (is_root && coupling.frames)
      renderer =
        std::make_unique<render::SurfaceRenderer>(parameters.plots.font_size);
    std::vector<std::pair<double, std::string>> series;
    unsigned                                    frame  = 0;
    const auto                                  output = [&]() {
      char name[48];
      std::snprintf(name, sizeof name, "vtu/mechanics_%04u.vtu", frame);
      model->mechanics().write_vtu((out / name).string());
      series.emplace_back(model->time(), name);
      std::snprintf(name, sizeof name, "vtu/ep_%04u.vtu", frame);
      model->electrophysiology().write_vtu((out / name).string());
      if (coupling.frames)
        {
          char tag[16], when[48];
          std::snprintf(tag, sizeof tag, "%04u", frame);
          std::snprintf(when, sizeof when, "t = %.0f ms", 1e3 * model->time());
          write_mechanics_frames(mechanics_mesh,
                                 model->mechanics(),
                                 parameters,
                                 renderer.get(),
                                 out / "images",
                                 tag,
                                 when);
          write_ep_frames(coupling.ep_refinements > 0 ? ep_mesh
                                                      : mechanics_mesh,
                          model->electrophysiology(),
                          parameters,
                          renderer.get(),
                          out / "images",
                          frame);
        }
      ++frame;
    };
    nlohmann::ordered_json         steps = nlohmann::ordered_json::array();
    std::string                    failure;
    solver::core::ProgressReporter progress(duration,
                                            parameters.time.heartbeat_period);
    sample();
    output();
    for (unsigned n = 1; n <= n_steps; ++n)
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
      }
    if (is_root && failure.empty())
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
        solver::core::TimeParameters time = parameters.time;
        time.time_step                    = dt;
        nlohmann::ordered_json biomarkers =
          biomarkers_json(trace, time, scene_file);
        biomarkers["tissue"] = wall_biomarkers_json(trace,
                                                    wall,
                                                    time.n_steps_per_beat(),
                                                    activation);
        solver::io::AtomicFile::write(out / "biomarkers.json",
                                      biomarkers.dump(2) + "\n");
        write_wall_csv(trace, wall, out / "wall_traces.csv");
        write_report(biomarkers, out);
        if (parameters.plots.enabled && trace.size() > 1)
          {
            HeartloopParameters plotted = parameters;
            plotted.time                = time;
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
                                  std::chrono::duration<double>(
                                    std::chrono::steady_clock::now() - start)
                                    .count()},
                                 {"electrophysiology", split.electrophysiology},
                                 {"activation", split.activation},
                                 {"mechanics", split.mechanics},
                                 {"circulation", split.circulation}};
        report["steps"]       = steps;
        report["failure"]     = failure;
        solver::io::AtomicFile::write(out / "coupled_report.json",
                                      report.dump(2) + "\n");
      }
    if (!failure.empty())
      {
        say("run failed: " + failure + "; outputs so far in " + out.string());
        return run_failure;
      }
    if (is_root)
      std::cout << fs::absolute(out).lexically_normal().string() << '\n';
    return success;
  }
} // namespace app
