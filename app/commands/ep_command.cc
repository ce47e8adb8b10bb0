// The ep command, as numbered steps: scene and mesh, fibers, prepaced
// cells, time loop with outputs, activation map and report.
#include "app/commands/ep_command.h"

#include "app/exit_codes.h"
#include "app/outputs/field_frames.h"
#include "app/outputs/surface_figures.h"
#include "app/scene/heartloop_parameters.h"
#include "app/scene/scene_loading.h"

#include "render/backends/png_file.h"
#include "render/backends/surface_renderer.h"
#include "solver/core/progress_reporter.h"
#include "solver/core/units.h"
#include "solver/ep/monodomain_solver.h"
#include "solver/ep/ttp06_initializer.h"
#include "solver/fibers/fiber_generator.h"
#include "solver/geometry/boundary_surface.h"
#include "solver/io/atomic_file.h"

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace app
{
  namespace
  {
    namespace fs = std::filesystem;
    using solver::core::millisecond_per_second;
    using solver::core::second_per_millisecond;
    using solver::ep::MonodomainParameters;
    using solver::ep::MonodomainSolver;

  } // namespace

  CLI::App *
  add_ep_command(CLI::App &app, EpOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "ep",
      "Monodomain electrophysiology alone on a scene's mesh\n\n"
      "Electrophysiology alone (paper Sec. 2.2.1): "
      "monodomain with TTP06 on the scene's mesh and "
      "fibers for one heartbeat (or ep run/duration); "
      "writes vtu/ep_NNNN.vtu with ep.pvd, "
      "images/potential_NNNN.png and calcium_NNNN.png, "
      "images/activation_map_*.png and ep_report.json "
      "into the output folder, whose path is printed last.");
    command
      ->add_option("SCENE", options.scene_file, "scene file (.prm or .json)")
      ->required();
    command->add_option("--out",
                        options.output_directory,
                        "output folder (default: out/<scene name>/ep)");
    command->add_option("--set",
                        options.overrides,
                        "override an entry: section/entry=value (repeatable)");
    return command;
  }

  int
  ep(const EpOptions &options)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool is_root  = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    const auto start    = std::chrono::steady_clock::now();

    // 1. Scene, mesh and output folder: every input error before any output.
    solver::core::Scene scene(HeartloopParameters::declare);
    HeartloopParameters parameters;
    dealii::parallel::distributed::Triangulation<3> triangulation(comm);
    fs::path                                        out;
    if (!load_scene_and_mesh(options.scene_file,
                             options.overrides,
                             scene,
                             parameters,
                             triangulation) ||
        !choose_output_folder(
          options.output_directory, options.scene_file, "ep", out))
      return bad_input;

    std::vector<std::pair<double, std::string>> vtu_series;
    const auto                                  write_series = [&]() {
      if (!is_root)
        return;
      std::ostringstream pvd;
      dealii::DataOutBase::write_pvd_record(pvd, vtu_series);
      solver::io::AtomicFile::write(out / "ep.pvd", pvd.str());
    };
    try
      {
        // 2. Fibers and the solver; stimuli are placed here (bad input).
        const solver::fibers::FiberField fibers =
          solver::fibers::FiberGenerator(triangulation, parameters.fibers)
            .generate();
        std::unique_ptr<MonodomainSolver> solver;
        MonodomainParameters electrophysiology = parameters.electrophysiology;
        try
          {
            // The conductivities calibrated to this mesh, if asked for.
            const auto &cv = electrophysiology.conduction_velocity;
            if (cv.calibrate)
              {
                const solver::ep::ConductivityCalibration calibration =
                  solver::ep::calibrate_conductivities(
                    electrophysiology,
                    cv.element_size > 0
                      ? cv.element_size
                      : solver::ep::mean_edge_length(triangulation),
                    parameters.ep_run.cell_cache_folder,
                    comm);
                report_calibration(calibration, comm);
                electrophysiology.myocardium = calibration.myocardium;
                electrophysiology.fast_layer = calibration.fast_layer;
              }
            solver =
              std::make_unique<MonodomainSolver>(electrophysiology, fibers);
          }
        catch (const solver::core::InputError &error)
          {
            if (is_root)
              std::cerr << "heartloop: error: " << scene.locate(error).what()
                        << '\n';
            return bad_input;
          }
        if (parameters.electrophysiology.ionic_model ==
              MonodomainParameters::IonicModel::ttp06 &&
            parameters.ep_run.prepacing_beats > 0)
          solver->set_cell_state(prepaced_cell(parameters, comm));

        // 3. Time loop, outputs every output interval.
        if (is_root)
          {
            create_output_folder(scene, out);
            fs::create_directories(out / "vtu");
          }
        const double end_time =
          parameters.ep_run.duration > 0
            ? parameters.ep_run.duration
            : millisecond_per_second * parameters.time.heartbeat_period;
        const double   dt = parameters.electrophysiology.time_step;
        const unsigned n_steps =
          static_cast<unsigned>(std::lround(end_time / dt));
        const unsigned every =
          std::max(1u,
                   static_cast<unsigned>(std::lround(
                     parameters.electrophysiology.output_interval / dt)));
        std::unique_ptr<render::SurfaceRenderer> renderer;
        if (is_root && parameters.ep_run.frames)
          renderer = std::make_unique<render::SurfaceRenderer>(
            parameters.plots.font_size);
        const auto output = [&](const unsigned frame) {
          char name[32];
          std::snprintf(name, sizeof name, "vtu/ep_%04u.vtu", frame);
          solver->write_vtu((out / name).string());
          vtu_series.emplace_back(solver->time(), name);
          if (parameters.ep_run.frames)
            write_ep_frames(triangulation,
                            *solver,
                            parameters,
                            renderer.get(),
                            out / "images",
                            frame);
        };
        // The reporter speaks seconds; the electrophysiology, milliseconds.
        solver::core::ProgressReporter progress(
          second_per_millisecond * end_time, parameters.time.heartbeat_period);
        unsigned frame = 0;
        output(frame++);
        for (unsigned step = 1; step <= n_steps; ++step)
          {
            solver->step();
            const double largest = solver->potential().linfty_norm();
            if (!std::isfinite(largest) || largest > 1e3)
              {
                output(frame++);
                write_series();
                if (is_root)
                  {
                    progress.interrupt();
                    std::cerr << "heartloop: run failed: electrophysiology "
                                 "diverged: |V| = "
                              << largest << " mV at t = " << solver->time()
                              << " ms (step " << step
                              << "); try a smaller electrophysiology/time "
                                 "step; outputs so far in "
                              << out.string() << '\n';
                  }
                return run_failure;
              }
            if (step % every == 0)
              output(frame++);
            if (is_root)
              progress.update(second_per_millisecond * solver->time());
          }
        if (is_root)
          progress.finish();
        write_series();

        // 4. Activation map and report.
        const auto surface = solver::geometry::BoundarySurface::gather(
          triangulation,
          &solver->dof_handler(),
          {{"activation", &solver->activation_time()}});
        // activation_time() exchanges ghosts (collective): once, not per dof.
        const auto &activation = solver->activation_time();
        double      latest     = -1;
        for (const auto dof : solver->dof_handler().locally_owned_dofs())
          latest = std::max(latest, activation[dof]);
        latest                = dealii::Utilities::MPI::max(latest, comm);
        const auto n_inactive = solver->n_inactive_nodes();
        const solver::ep::FastLayer::Extent layer =
          solver->fast_layer().extent(); // collective
        const double seconds = std::chrono::duration<double>(
                                 std::chrono::steady_clock::now() - start)
                                 .count();
        if (is_root)
          {
            render::SurfaceRenderer activation_renderer(
              parameters.plots.font_size);
            for (const auto &[name, preset] :
                 {std::pair{"anterior", render::CameraPreset::anterior},
                  std::pair{"posterior", render::CameraPreset::posterior}})
              {
                render::View3D view =
                  biventricle_view(preset,
                                   parameters.plots.width,
                                   parameters.plots.height,
                                   std::string("Activation time, ") + name +
                                     " view (never activated: darkest)");
                view.scalar_min = 0.0f;
                view.scalar_max = static_cast<float>(std::max(latest, 1.0));
                render::write_png(
                  out / "images" /
                    ("activation_map_" + std::string(name) + ".png"),
                  activation_renderer.render(scalar_surface(surface,
                                                            "activation",
                                                            "Activation time",
                                                            "ms"),
                                             view));
              }
            nlohmann::ordered_json report;
            report["scene"] = options.scene_file;
            report["ranks"] = dealii::Utilities::MPI::n_mpi_processes(comm);
            report["cells"] = triangulation.n_global_active_cells();
            report["nodes"] = solver->dof_handler().n_dofs();
            report["simulated_ms"]             = solver->time();
            report["time_step_ms"]             = dt;
            report["total_activation_time_ms"] = latest;
            report["nodes_never_activated"]    = n_inactive;
            // The fast endocardial layer (solver/ep/fast_layer.h).
            for (unsigned k = 0; k < 2; ++k)
              report["fast_layer"][k == 0 ? "lv" : "rv"] = {
                {"volume_mL",
                 solver::core::millilitre_per_cubic_metre * layer.volume[k]},
                {"endocardial_area_cm2",
                 solver::core::square_centimetre_per_square_metre *
                   layer.endocardial_area[k]},
                {"mean_thickness_mm",
                 solver::core::millimetre_per_metre * layer.thickness[k]}};
            report["fast_layer"]["endocardial_faces"] = layer.endocardial_faces;
            report["fast_layer"]["covered_faces"]     = layer.covered_faces;
            report["fast_layer"]["cells"]             = layer.cells;
            report["mean_cg_iterations"] = solver->average_n_iterations();
            report["wall_seconds"]       = seconds;
            solver::io::AtomicFile::write(out / "ep_report.json",
                                          report.dump(2) + "\n");
            std::printf("total activation time %.1f ms (%llu nodes never "
                        "activated), %.1f CG iterations per step, "
                        "%.1f s\n",
                        latest,
                        static_cast<unsigned long long>(n_inactive),
                        solver->average_n_iterations(),
                        seconds);
          }
      }
    catch (const std::exception &error)
      {
        write_series();
        if (is_root)
          std::cerr << "heartloop: run failed: " << error.what() << '\n';
        return run_failure;
      }
    if (is_root)
      std::cout << fs::absolute(out).lexically_normal().string() << '\n';
    return success;
  }
} // namespace app
