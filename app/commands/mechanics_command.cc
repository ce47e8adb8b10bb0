// heartloop mechanics: inflation and a prescribed-calcium twitch of the
// biventricle (issue 5; paper Sec. 2.2.2-2.2.3).
#include "app/commands/mechanics_command.h"

#include "app/exit_codes.h"
#include "app/outputs/field_frames.h"
#include "app/outputs/surface_figures.h"
#include "app/scene/heartloop_parameters.h"
#include "app/scene/scene_loading.h"
#include "render/backends/figure_renderer.h"
#include "render/backends/png_file.h"
#include "render/backends/surface_renderer.h"
#include "solver/activation/active_force_model.h"
#include "solver/activation/rdq18_ann.h"
#include "solver/core/input_error.h"
#include "solver/core/progress_reporter.h"
#include "solver/core/units.h"
#include "solver/fibers/fiber_generator.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/boundary_surface.h"
#include "solver/geometry/cavity_volume.h"
#include "solver/io/atomic_file.h"
#include "solver/mechanics/mechanics_solver.h"
#include "solver/mechanics/nodal_fields.h"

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
    using solver::geometry::CavityVolume;
    using solver::mechanics::MechanicsSolver;
    using solver::mechanics::NewtonDivergence;
    using solver::mechanics::NewtonReport;

    using solver::core::kilopascal_per_pascal;
    using solver::core::millilitre_per_cubic_metre;
    using solver::core::millisecond_per_second;
    using solver::core::pascal_per_mmhg;

    /// One saved state: the pressures, volumes and the Newton effort.
    struct Sample
    {
      double   time;                     ///< [s]; -1 for the inflation ramp
      double   lv_pressure, rv_pressure; ///< [mmHg]
      double   lv_volume, rv_volume;     ///< [mL]
      double   calcium;                  ///< [uM]
      double   max_tension;              ///< [kPa]
      unsigned newton_iterations;
      double   final_residual; ///< [N]
    };

    nlohmann::json
    newton_json(const NewtonReport &report)
    {
      return {{"iterations", report.iterations},
              {"residual_norms", report.residual_norms},
              {"gmres_iterations", report.linear_iterations},
              {"step_lengths", report.step_lengths},
              {"wall_time_s", report.wall_time},
              {"assembly_s", report.assembly_time},
              {"amg_setup_s", report.preconditioner_time},
              {"gmres_s", report.linear_solve_time}};
    }

    /// Frames of one state: |d| on the warped geometry and the three
    /// stress indicators (diverging colormap, kPa).
    void
    write_edpvr_plot(const std::vector<Sample> &ramp,
                     const HeartloopParameters &parameters,
                     const fs::path            &file)
    {
      render::Figure figure;
      figure.width        = parameters.plots.width;
      figure.height       = parameters.plots.height;
      figure.title        = "End-diastolic pressure-volume relation";
      figure.x_axis.label = "Volume [mL]";
      figure.y_axis.label = "Pressure [mmHg]";
      render::Series lv, rv;
      lv.label      = "LV";
      lv.color      = render::palette::vermillion;
      lv.line_width = 3;
      rv.label      = "RV";
      rv.color      = render::palette::blue;
      rv.line_width = 3;
      for (const Sample &s : ramp)
        {
          lv.x.push_back(s.lv_volume);
          lv.y.push_back(s.lv_pressure);
          rv.x.push_back(s.rv_volume);
          rv.y.push_back(s.rv_pressure);
          figure.markers.push_back({s.lv_volume, s.lv_pressure, lv.color, 5});
          figure.markers.push_back({s.rv_volume, s.rv_pressure, rv.color, 5});
        }
      figure.series = {lv, rv};
      render::write_png(
        file,
        render::FigureRenderer(parameters.plots.font_size).render(figure));
    }

    std::string
    csv(const std::vector<Sample> &samples)
    {
      std::ostringstream out;
      out << "time_s,p_lv_mmHg,p_rv_mmHg,v_lv_mL,v_rv_mL,calcium_uM,"
             "max_T_a_kPa,newton_iterations,final_residual_N\n";
      out.precision(10);
      for (const Sample &s : samples)
        out << s.time << ',' << s.lv_pressure << ',' << s.rv_pressure << ','
            << s.lv_volume << ',' << s.rv_volume << ',' << s.calcium << ','
            << s.max_tension << ',' << s.newton_iterations << ','
            << s.final_residual << '\n';
      return out.str();
    }
  } // namespace

  CLI::App *
  add_mechanics_command(CLI::App &app, MechanicsOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "mechanics",
      "Passive inflation (EDPVR) or one twitch of the biventricle\n\n"
      "Tissue mechanics alone (paper Sec. 2.2.3): quasi-static inflation of "
      "the biventricle to the scene's LV and RV pressures (EDPVR), and with "
      "mechanics run/mode = contraction one twitch driven by the prescribed "
      "calcium transient through RDQ18-ANN at fixed pressures. Writes "
      "edpvr.csv, traces.csv, plots/edpvr.png, vtu/*.vtu with "
      "mechanics.pvd, images/{displacement,S_ff,S_ss,S_nn}_*.png and "
      "mechanics_report.json into the output folder, whose path is printed "
      "last.");
    command
      ->add_option("SCENE", options.scene_file, "scene file (.prm or .json)")
      ->required();
    command->add_option("--out",
                        options.output_directory,
                        "output folder (default: out/<scene name>/mechanics)");
    command->add_option("--set",
                        options.overrides,
                        "override an entry: section/entry=value (repeatable)");
    return command;
  }

  int
  mechanics(const MechanicsOptions &options)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool is_root  = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    const auto start    = std::chrono::steady_clock::now();

    // 1. Scene, mesh, output folder, activation weights: all input errors
    //    before any output.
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
          options.output_directory, options.scene_file, "mechanics", out))
      return bad_input;
    const MechanicsRunParameters &run = parameters.mechanics_run;
    const bool                    contraction =
      run.mode == MechanicsRunParameters::Mode::contraction;
    std::optional<solver::activation::Rdq18Ann> network;
    if (contraction)
      try
        {
          network = solver::activation::Rdq18Ann::load(
            parameters.activation.weights_folder);
        }
      catch (const solver::core::InputError &error)
        {
          if (is_root)
            std::cerr << "heartloop: error: " << error.what() << '\n';
          return bad_input;
        }

    std::vector<Sample>                         samples;
    std::vector<std::pair<double, std::string>> vtu_series;
    nlohmann::json                              report;
    const auto                                  write_records = [&]() {
      if (!is_root)
        return;
      std::vector<Sample> ramp, twitch;
      for (const Sample &s : samples)
        (s.time < 0 ? ramp : twitch).push_back(s);
      solver::io::AtomicFile::write(out / "edpvr.csv", csv(ramp));
      if (contraction)
        solver::io::AtomicFile::write(out / "traces.csv", csv(twitch));
      std::ostringstream pvd;
      dealii::DataOutBase::write_pvd_record(pvd, vtu_series);
      solver::io::AtomicFile::write(out / "mechanics.pvd", pvd.str());
      solver::io::AtomicFile::write(out / "mechanics_report.json",
                                    report.dump(2) + "\n");
    };

    std::unique_ptr<MechanicsSolver> solver;
    double                           time = -1; // the ramp has no time
    try
      {
        // 2. Fibers, the solver, the cavities.
        const solver::fibers::FiberField fibers =
          solver::fibers::FiberGenerator(triangulation, parameters.fibers)
            .generate();
        solver = std::make_unique<MechanicsSolver>(
          parameters.mechanics,
          triangulation,
          solver::mechanics::MechanicsBoundaries::biventricle());
        solver->set_material_frames(fibers);
        namespace id = solver::geometry::boundary_id;
        const std::set<dealii::types::boundary_id> lv_endo{id::lv_endocardium};
        const std::set<dealii::types::boundary_id> rv_endo{
          id::rv_endocardium_free_wall, id::rv_endocardium_septum};
        const CavityVolume lv_cavity(
          lv_endo,
          CavityVolume::lid_or_from_base(
            parameters.geometry.lv_lid, triangulation, lv_endo, id::base));
        const CavityVolume rv_cavity(
          rv_endo,
          CavityVolume::lid_or_from_base(
            parameters.geometry.rv_lid, triangulation, rv_endo, id::base));
        report["dofs"]   = solver->dof_handler().n_dofs();
        report["cells"]  = triangulation.n_global_active_cells();
        report["ranks"]  = dealii::Utilities::MPI::n_mpi_processes(comm);
        report["degree"] = parameters.mechanics.degree;

        if (is_root)
          {
            create_output_folder(scene, out);
            fs::create_directories(out / "vtu");
            fs::create_directories(out / "plots");
          }
        std::unique_ptr<render::SurfaceRenderer> renderer;
        if (is_root && run.frames)
          renderer = std::make_unique<render::SurfaceRenderer>(
            parameters.plots.font_size);

        double     tension_kpa = 0, calcium = 0;
        const auto record = [&](const NewtonReport &newton) {
          const double lv =
            millilitre_per_cubic_metre *
            lv_cavity.displaced(solver->dof_handler(), solver->displacement());
          const double rv =
            millilitre_per_cubic_metre *
            rv_cavity.displaced(solver->dof_handler(), solver->displacement());
          samples.push_back({time,
                             0.0,
                             0.0,
                             lv,
                             rv,
                             calcium,
                             tension_kpa,
                             newton.iterations,
                             newton.residual_norms.back()});
        };
        const auto save = [&](const std::string &tag, const std::string &when) {
          const std::string name = "vtu/mechanics_" + tag + ".vtu";
          solver->write_vtu((out / name).string(), &fibers);
          vtu_series.emplace_back(time < 0 ? 0.0 : time, name);
          if (run.frames)
            write_mechanics_frames(triangulation,
                                   *solver,
                                   parameters,
                                   renderer.get(),
                                   out / "images",
                                   tag,
                                   when,
                                   &fibers);
        };

        // 3. Inflation: quasi-static ramp of both pressures (the EDPVR).
        {
          NewtonReport none;
          none.residual_norms = {0.0};
          record(none);
          samples.back().lv_pressure = samples.back().rv_pressure = 0;
          save("ramp_00", "unloaded");
        }
        nlohmann::json ramp_newton = nlohmann::json::array();
        const auto     ramp_start  = std::chrono::steady_clock::now();
        const double   p_lv        = run.lv_pressure * pascal_per_mmhg;
        const double   p_rv        = run.rv_pressure * pascal_per_mmhg;
        for (unsigned step = 1; step <= run.load_steps; ++step)
          {
            const double                    s = double(step) / run.load_steps;
            const std::vector<NewtonReport> newton =
              solver->ramp_pressures(s * p_lv, s * p_rv, 1);
            for (const NewtonReport &r : newton)
              ramp_newton.push_back(newton_json(r));
            record(newton.back());
            samples.back().lv_pressure = s * run.lv_pressure;
            samples.back().rv_pressure = s * run.rv_pressure;
            if (is_root)
              {
                const double elapsed =
                  std::chrono::duration<double>(
                    std::chrono::steady_clock::now() - ramp_start)
                    .count();
                std::fprintf(stderr,
                             "inflation %u/%u: p_LV %.2f, p_RV %.2f mmHg, "
                             "V_LV %.1f, V_RV %.1f mL, %u Newton iterations, "
                             "wall %s, ETA %s\n",
                             step,
                             run.load_steps,
                             samples.back().lv_pressure,
                             samples.back().rv_pressure,
                             samples.back().lv_volume,
                             samples.back().rv_volume,
                             newton.back().iterations,
                             solver::core::ProgressReporter::format_duration(
                               elapsed)
                               .c_str(),
                             solver::core::ProgressReporter::format_duration(
                               elapsed / step * (run.load_steps - step))
                               .c_str());
              }
          }
        report["inflation"] = {{"lv_pressure_mmHg", run.lv_pressure},
                               {"rv_pressure_mmHg", run.rv_pressure},
                               {"load_steps", run.load_steps},
                               {"newton", ramp_newton}};
        char when[64];
        std::snprintf(when,
                      sizeof when,
                      "p_LV = %.1f, p_RV = %.1f mmHg",
                      run.lv_pressure,
                      run.rv_pressure);
        save("ramp_end", when);
        if (is_root)
          write_edpvr_plot(samples, parameters, out / "plots" / "edpvr.png");
        write_records();

        // 4. The twitch: activation (explicit) then mechanics, per step.
        if (contraction)
          {
            solver::activation::ActiveForceModel force(
              *network, parameters.activation, solver->n_quadrature_points());
            // Paper Sec. 3.3: constant calcium, SL = 2.2 um, to steady state.
            force.initialize(parameters.activation.initial_calcium, 2.2);
            const unsigned n_steps =
              static_cast<unsigned>(std::lround(run.duration / run.time_step));
            const unsigned every =
              std::max(1u,
                       static_cast<unsigned>(
                         std::lround(run.output_interval / run.time_step)));
            std::vector<double> ca(solver->n_quadrature_points());
            std::vector<double> sl(solver->n_quadrature_points());
            nlohmann::json      twitch_newton = nlohmann::json::array();
            solver::core::ProgressReporter progress(
              run.duration, parameters.time.heartbeat_period);
            time = 0;
            for (unsigned step = 1; step <= n_steps; ++step)
              {
                // Calcium at the start of the step (explicit, as the ANN).
                calcium = parameters.calcium_transient(time);
                std::fill(ca.begin(), ca.end(), calcium);
                const std::vector<double> stretch = solver->fiber_stretch();
                for (unsigned q = 0; q < sl.size(); ++q)
                  sl[q] = parameters.activation.reference_sarcomere_length *
                          stretch[q];
                force.advance(run.time_step, ca, sl);
                double largest = 0;
                for (unsigned q = 0; q < sl.size(); ++q)
                  {
                    solver->active_tension()[q] =
                      force.active_tension(q, solver->quadrature_xi_hat()[q]);
                    largest = std::max(largest, solver->active_tension()[q]);
                  }
                tension_kpa = kilopascal_per_pascal *
                              dealii::Utilities::MPI::max(largest, comm);
                const NewtonReport newton = solver->solve_step(run.time_step);
                time                      = step * run.time_step;
                twitch_newton.push_back(newton_json(newton));
                record(newton);
                samples.back().lv_pressure = run.lv_pressure;
                samples.back().rv_pressure = run.rv_pressure;
                if (step % every == 0)
                  {
                    char tag[16], title[48];
                    std::snprintf(tag, sizeof tag, "%04u", step / every);
                    std::snprintf(title,
                                  sizeof title,
                                  "t = %.0f ms",
                                  millisecond_per_second * time);
                    save(tag, title);
                    write_records();
                  }
                if (is_root)
                  progress.update(time);
              }
            if (is_root)
              progress.finish();
            report["twitch"] = {{"time_step_s", run.time_step},
                                {"duration_s", run.duration},
                                {"newton", twitch_newton}};
          }
        report["wall_time_s"] = std::chrono::duration<double>(
                                  std::chrono::steady_clock::now() - start)
                                  .count();
        write_records();
      }
    catch (const NewtonDivergence &error)
      {
        if (solver)
          {
            solver->write_vtu((out / "vtu" / "mechanics_failed.vtu").string());
            vtu_series.emplace_back(time < 0 ? 0.0 : time,
                                    "vtu/mechanics_failed.vtu");
          }
        report["failure"] = error.what();
        write_records();
        if (is_root)
          std::cerr
            << "\nheartloop: run failed: " << error.what()
            << (time < 0 ? " (inflation ramp)" : "")
            << "; the last converged state is vtu/mechanics_failed.vtu in "
            << out.string() << '\n';
        return run_failure;
      }
    catch (const solver::core::InputError &error)
      {
        if (is_root)
          std::cerr << "heartloop: error: " << scene.locate(error).what()
                    << '\n';
        return bad_input;
      }
    if (is_root)
      std::cout << out.string() << '\n';
    return success;
  }
} // namespace app
