// The Niederer grid study: runs, results.json, a diagonal plot and the
// markdown table. Every run uses all ranks; runs are sequential, so their
// wall times can be compared.
#include "app/commands/niederer_command.h"
#include "app/commands/option_checks.h"

#include "app/exit_codes.h"
#include "app/scene/scene_loading.h"

#include "render/backends/figure_renderer.h"
#include "render/backends/png_file.h"
#include "solver/core/scene.h"
#include "solver/ep/conduction_velocity.h"
#include "solver/ep/ep_run_parameters.h"
#include "solver/io/atomic_file.h"
#include "solver/verification/niederer_benchmark.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/patterns.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <tuple>

namespace app
{
  namespace
  {
    namespace fs = std::filesystem;

    void
    declare(dealii::ParameterHandler &prm)
    {
      using namespace dealii::Patterns;
      prm.enter_subsection("niederer");
      prm.declare_entry("dx",
                        "0.5, 0.2, 0.1",
                        List(Double(0.01, 5), 1),
                        "[mm] node spacings of the study");
      prm.declare_entry("dt",
                        "0.05, 0.01, 0.005",
                        List(Double(1e-4, 1), 1),
                        "[ms] time steps of the study");
      prm.declare_entry("end time",
                        "100",
                        Double(1, 1000),
                        "[ms] latest simulated time of a run (each stops when "
                        "every node has activated)");
      prm.leave_subsection();
    }

    std::vector<double>
    numbers(const std::string &list)
    {
      std::vector<double> values;
      for (const auto &item : dealii::Utilities::split_string_list(list))
        values.push_back(std::stod(item));
      return values;
    }

    std::string
    format(const double value, const char *spec = "%.2f")
    {
      if (!std::isfinite(value))
        return "—";
      char text[32];
      std::snprintf(text, sizeof text, spec, value);
      return text;
    }
  } // namespace

  CLI::App *
  add_niederer_command(CLI::App &app, NiedererOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "niederer",
      "Niederer et al. 2011 benchmark: monodomain on a slab\n\n"
      "The Niederer et al. 2011 monodomain benchmark (20 x 7 x 3 mm slab, "
      "TTP06): one run per (dx, dt), "
      "activation times at P1-P9 and along the P1-P8 diagonal; writes "
      "results.json, diagonal.png and "
      "the markdown report. Run it under mpirun to use several ranks.");
    command->add_option("SCENE",
                        options.scene_file,
                        "the study's scene (default scenes/niederer_slab.prm)");
    command
      ->add_option("--dx",
                   options.dx,
                   "node spacings [mm] (default: the scene's)")
      ->check(positive_number)
      ->delimiter(',');
    command
      ->add_option("--dt", options.dt, "time steps [ms] (default: the scene's)")
      ->check(positive_number)
      ->delimiter(',');
    command
      ->add_option("--calibrated",
                   options.calibrated,
                   "node spacings [mm] of extra rows whose conductivities are "
                   "calibrated to the spacing and time step (targets: the "
                   "benchmark's conductivities on a converged strand)")
      ->check(positive_number)
      ->delimiter(',');
    command->add_option("--out",
                        options.output_directory,
                        "output folder (default: out/niederer)");
    command->add_option("--report",
                        options.report,
                        "markdown report (default: <out>/niederer.md)");
    return command;
  }

  int
  niederer(const NiedererOptions &options)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool is_root  = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

    // 1. The study's scene.
    solver::core::Scene scene(declare);
    std::vector<double> dxs = options.dx, dts = options.dt;
    double              end_time = 0;
    try
      {
        scene.read(options.scene_file);
        scene.parse([&](dealii::ParameterHandler &prm) {
          prm.enter_subsection("niederer");
          if (dxs.empty())
            dxs = numbers(prm.get("dx"));
          if (dts.empty())
            dts = numbers(prm.get("dt"));
          end_time = prm.get_double("end time");
          prm.leave_subsection();
        });
        for (const double dx : dxs)
          if (dx <= 0 || std::abs(3 / dx - std::round(3 / dx)) > 1e-9 ||
              std::abs(20 / dx - std::round(20 / dx)) > 1e-9 ||
              std::abs(7 / dx - std::round(7 / dx)) > 1e-9)
            throw solver::core::InputError(
              "niederer/dx",
              format(dx, "%g") +
                " mm must divide 3, 7 and 20 mm, so that nodes lie on P1-P9");
        for (const double dt : dts)
          if (dt <= 0)
            throw solver::core::InputError("niederer/dt",
                                           "time steps must be positive");
      }
    catch (const std::exception &error)
      {
        if (is_root)
          std::cerr << "heartloop: error: " << error.what() << '\n';
        return bad_input;
      }
    const fs::path out = options.output_directory.empty()
                           ? fs::path("out/niederer")
                           : fs::path(options.output_directory);
    const fs::path report =
      options.report.empty() ? out / "niederer.md" : fs::path(options.report);
    // The report's folder is made with the report (it is <out> by default),
    // so it must only be makeable, as --out is.
    const fs::path report_folder =
      report.has_parent_path() ? report.parent_path() : fs::path(".");
    std::string refusal = output_refusal("--out", out, true);
    if (refusal.empty() && fs::is_directory(report))
      refusal = "--report " + report.string() + ": is a folder";
    if (refusal.empty())
      refusal = output_refusal("--report", report_folder, true);
    if (!refusal.empty())
      {
        if (is_root)
          std::cerr << "heartloop: error: " << refusal << '\n';
        return bad_input;
      }

    try
      {
        // 2. The runs, coarsest first; the report is rewritten after each, so
        //    that a study stopped early still documents what it finished.
        std::vector<solver::verification::NiedererResult> results;
        const std::size_t                                 n_runs =
          (dxs.size() + options.calibrated.size()) * dts.size();
        const auto write_report = [&]() {
          fs::create_directories(out);
          if (report.has_parent_path())
            fs::create_directories(report.parent_path());
          nlohmann::ordered_json json = nlohmann::ordered_json::array();
          for (const auto &r : results)
            {
              nlohmann::ordered_json points = nlohmann::ordered_json::array();
              for (const double t : r.point_activation_times)
                points.push_back(std::isfinite(t) ? nlohmann::ordered_json(t)
                                                  : nlohmann::ordered_json());
              json.push_back(
                {{"dx_mm", r.dx},
                 {"dt_ms", r.dt},
                 {"nodes", r.n_nodes},
                 {"steps", r.n_steps},
                 {"activation_ms_P1_to_P9", points},
                 {"mean_cg_iterations", r.average_cg_iterations},
                 {"setup_seconds", r.setup_time},
                 {"wall_seconds", r.wall_time},
                 {"ranks", dealii::Utilities::MPI::n_mpi_processes(comm)}});
            }
          solver::io::AtomicFile::write(out / "results.json",
                                        json.dump(2) + "\n");

          render::Figure figure;
          figure.title =
            "Niederer benchmark: activation along the P1-P8 diagonal";
          figure.x_axis.label           = "Distance from P1 [mm]";
          figure.y_axis.label           = "Activation time [ms]";
          const render::Color colours[] = {render::palette::blue,
                                           render::palette::orange,
                                           render::palette::green,
                                           render::palette::vermillion,
                                           render::palette::purple,
                                           render::palette::sky_blue,
                                           render::palette::black,
                                           render::palette::yellow,
                                           render::palette::grey};
          for (std::size_t k = 0; k < results.size(); ++k)
            {
              render::Series series;
              series.label = "dx " + format(results[k].dx, "%g") + " mm, dt " +
                             format(results[k].dt, "%g") + " ms";
              series.color = colours[k % 9];
              for (std::size_t i = 0; i < results[k].diagonal_distance.size();
                   ++i)
                if (std::isfinite(results[k].diagonal_activation_times[i]))
                  {
                    series.x.push_back(results[k].diagonal_distance[i]);
                    series.y.push_back(results[k].diagonal_activation_times[i]);
                  }
              figure.series.push_back(series);
            }
          const fs::path plot =
            report.parent_path() / (report.stem().string() + "_diagonal.png");
          render::write_png(plot, render::FigureRenderer(20.0f).render(figure));

          std::ostringstream md;
          md << "# Niederer et al. 2011 benchmark: activation times\n\n"
             << (results.size() < n_runs
                   ? "**Partial: " + std::to_string(results.size()) + " of " +
                       std::to_string(n_runs) +
                       " runs done; the rest are still running or were "
                       "stopped.**\n\n"
                   : std::string())
             << "Written by `heartloop niederer " << options.scene_file
             << "` on " << dealii::Utilities::MPI::n_mpi_processes(comm)
             << " rank(s). Setup: docs/electrophysiology.md; slab 20 x 7 x 3 "
                "mm, fibers along x, TTP06 "
                "epicardial cells from the standard initial state, stimulus "
                "[0, 1.5]^3 mm, 50 000 uA/cm^3 for 2 ms; "
                "activation = first upward crossing of 0 mV, linear in time. "
                "Nothing is tuned to the published "
                "values.\n\n"
             << "| dx [mm] | dt [ms] | P1 | P2 | P3 | P4 | P5 | P6 | P7 | P8 | "
                "P9 | nodes | CG/step | wall [s] |\n"
             << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
          for (const auto &r : results)
            {
              md << "| " << format(r.dx, "%g")
                 << (r.calibrated ? " calibrated" : "") << " | "
                 << format(r.dt, "%g");
              for (const double t : r.point_activation_times)
                md << " | " << format(t);
              md << " | " << r.n_nodes << " | "
                 << format(r.average_cg_iterations, "%.1f") << " | "
                 << format(r.wall_time, "%.1f") << " |\n";
            }
          md << "\nTimes in ms. Activation along the P1–P8 diagonal: "
                "![diagonal]("
             << plot.filename().string() << ")\n";
          for (const auto &r : results)
            if (r.calibrated)
              md << "\nCalibrated at dx = " << format(r.dx, "%g")
                 << " mm, dt = " << format(r.dt, "%g")
                 << " ms (heartloop tune-cv; the benchmark's conductivities "
                    "on the converged strand as targets): sigma_l = "
                 << format(r.conductivities.longitudinal, "%.4g")
                 << ", sigma_t = sigma_n = "
                 << format(r.conductivities.transversal, "%.4g")
                 << " mS/cm (benchmark: 1.334, 0.1761).\n";
          solver::io::AtomicFile::write(report, md.str());
        };
        for (const double dx : dxs)
          for (const double dt : dts)
            {
              if (is_root)
                std::fprintf(stderr,
                             "niederer: dx = %g mm, dt = %g ms ...\n",
                             dx,
                             dt);
              results.push_back(
                solver::verification::run_niederer(dx, dt, end_time, comm));
              if (is_root)
                {
                  std::fprintf(
                    stderr,
                    "niederer: dx = %g mm, dt = %g ms: P8 at %s ms, %.1f s "
                    "wall\n",
                    dx,
                    dt,
                    format(results.back().point_activation_times[7]).c_str(),
                    results.back().wall_time);
                  write_report();
                }
            }
        for (const double dx : options.calibrated)
          for (const double dt : dts)
            {
              solver::ep::MonodomainParameters benchmark =
                solver::verification::niederer_parameters(dt);
              benchmark.conduction_velocity.calibrate = true;
              const solver::ep::ConductivityCalibration calibration =
                solver::ep::calibrate_conductivities(
                  benchmark, dx, solver::ep::default_cache_folder(), comm);
              // Fibers along x: sigma_l calibrated, sigma_t = sigma_n.
              const solver::ep::Conductivities sigma = calibration.myocardium;
              if (is_root)
                std::fprintf(stderr,
                             "niederer: dx = %g mm, dt = %g ms, calibrated "
                             "sigma %.4g / %.4g / %.4g mS/cm ...\n",
                             dx,
                             dt,
                             sigma.longitudinal,
                             sigma.transversal,
                             sigma.normal);
              results.push_back(solver::verification::run_niederer(
                dx, dt, end_time, comm, sigma));
              if (is_root)
                write_report();
            }
        if (!is_root)
          return success;
        std::cout << fs::absolute(report).lexically_normal().string() << '\n';
      }
    catch (const std::exception &error)
      {
        if (is_root)
          std::cerr << "heartloop: run failed: " << error.what() << '\n';
        return run_failure;
      }
    return success;
  }
} // namespace app
