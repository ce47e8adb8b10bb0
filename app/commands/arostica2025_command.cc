// The Arostica 2025 elastodynamics benchmark study: runs, their CSV traces,
// one plot per step and the markdown report. Every run uses all ranks; runs
// are sequential, so their wall times can be compared.
#include "app/commands/arostica2025_command.h"
#include "app/commands/option_checks.h"

#include "app/exit_codes.h"

#include "render/backends/figure_renderer.h"
#include "render/backends/png_file.h"
#include "solver/core/input_error.h"
#include "solver/core/units.h"
#include "solver/io/atomic_file.h"
#include "solver/verification/arostica2025_benchmark.h"

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace app
{
  namespace
  {
    namespace fs        = std::filesystem;
    namespace benchmark = solver::verification::arostica2025;
    using solver::core::millimetre_per_metre;

    struct Run
    {
      benchmark::Step   step;
      unsigned          refinement;
      bool              done = false;
      std::string       failure;
      benchmark::Traces traces;
    };

    std::string
    format(const double value, const char *spec = "%.3f")
    {
      if (!std::isfinite(value))
        return "—";
      char text[48];
      std::snprintf(text, sizeof text, spec, value);
      return text;
    }

    /// "_g1" for a geometry of another degree than the default 2 (a
    /// trilinear study does not overwrite the curved one's files).
    std::string
    geometry_suffix(const Arostica2025Options &options)
    {
      return options.mapping_degree == 2
               ? ""
               : "_g" + std::to_string(options.mapping_degree);
    }

    /// The plot of a step next to the report: arostica2025_step1.png, with
    /// _q2 for quadratic elements (a Q2 study does not overwrite Q1's).
    std::string
    plot_name(const std::string &step, const Arostica2025Options &options)
    {
      return "arostica2025_step" + step + (options.degree == 1 ? "" : "_q2") +
             geometry_suffix(options) + ".png";
    }

    std::string
    run_name(const Run &run, const Arostica2025Options &options)
    {
      return "step" + run.step.name + "_r" + std::to_string(run.refinement) +
             "_q" + std::to_string(options.degree) + geometry_suffix(options);
    }

    void
    write_csv(const Run &run, const fs::path &file)
    {
      const benchmark::Traces &t = run.traces;
      std::ostringstream       csv;
      csv << "time_s,p0_ux_m,p0_uy_m,p0_uz_m,p1_ux_m,p1_uy_m,p1_uz_m,"
             "volume_m3,pressure_Pa,active_stress_Pa\n";
      char line[320];
      for (std::size_t i = 0; i < t.time.size(); ++i)
        {
          std::snprintf(line,
                        sizeof line,
                        "%.6g,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e,%.9e\n",
                        t.time[i],
                        t.u0[i][0],
                        t.u0[i][1],
                        t.u0[i][2],
                        t.u1[i][0],
                        t.u1[i][1],
                        t.u1[i][2],
                        t.volume[i],
                        t.pressure[i],
                        t.active_stress[i]);
          csv << line;
        }
      solver::io::AtomicFile::write(file, csv.str());
    }

    /// u_x, u_y, u_z at p0 and p1 against time [mm, s].
    void
    write_plot(const Run                 &run,
               const Arostica2025Options &options,
               const fs::path            &file)
    {
      render::Figure figure;
      figure.title = "Arostica 2025 Step " + run.step.name +
                     ": displacement at p0 and p1, Q" +
                     std::to_string(options.degree) + " on a degree-" +
                     std::to_string(options.mapping_degree) +
                     " geometry, r = " + std::to_string(run.refinement);
      figure.x_axis.label = "t [s]";
      figure.y_axis.label = "u [mm]";
      // p0 in dark colours, p1 in their light counterparts.
      const render::Color colours[2][3] = {{render::palette::blue,
                                            render::palette::vermillion,
                                            render::palette::green},
                                           {render::palette::sky_blue,
                                            render::palette::orange,
                                            render::palette::purple}};
      const char         *axes[3]       = {"x", "y", "z"};
      for (unsigned point = 0; point < 2; ++point)
        for (unsigned d = 0; d < 3; ++d)
          {
            render::Series series;
            series.label =
              std::string("p") + char('0' + point) + " u_" + axes[d];
            series.color  = colours[point][d];
            const auto &u = point == 0 ? run.traces.u0 : run.traces.u1;
            for (std::size_t i = 0; i < u.size(); ++i)
              {
                series.x.push_back(run.traces.time[i]);
                series.y.push_back(millimetre_per_metre * u[i][d]);
              }
            figure.series.push_back(series);
          }
      render::write_png(file, render::FigureRenderer(20.0f).render(figure));
    }

    /// The signed extreme of one component and its time.
    std::string
    peak(const benchmark::Traces &t, const bool at_p0, const unsigned d)
    {
      const auto &u    = at_p0 ? t.u0 : t.u1;
      std::size_t best = 0;
      for (std::size_t i = 0; i < u.size(); ++i)
        if (std::abs(u[i][d]) > std::abs(u[best][d]))
          best = i;
      return format(millimetre_per_metre * u[best][d]) + " (" +
             format(t.time[best], "%.2f") + ")";
    }

    void
    write_report(const std::vector<Run>    &runs,
                 const Arostica2025Options &options,
                 const fs::path            &report,
                 const std::string         &command_line,
                 const unsigned             n_ranks)
    {
      const fs::path folder = report.parent_path();
      if (!folder.empty())
        fs::create_directories(folder);
      const std::size_t n_done =
        std::count_if(runs.begin(), runs.end(), [](const Run &r) {
          return r.done;
        });
      std::ostringstream md;
      md << "# Aróstica et al. 2025 cardiac elastodynamics benchmark\n\n";
      if (n_done < runs.size())
        md << "**Partial: " << n_done << " of " << runs.size()
           << " runs done; the rest are still running or were stopped.**\n\n";
      md << "Written by `" << command_line << "` on " << n_ranks
         << " rank(s). Aróstica et al., \"A software benchmark for cardiac "
            "elastodynamics\", CMAME 435 (2025) 117485. Set-up, geometry "
            "and the choices made where the benchmark leaves room: "
            "docs/mechanics.md, section \"Elastodynamics benchmark of "
            "Aróstica et al. 2025\". Holzapfel–Ogden with the full "
            "invariants, viscosity 100 Pa s, generalized-α (α_m 0.2, α_f "
            "0.4), Δt = "
         << format(options.time_step * 1e3, "%g")
         << " ms, T = " << format(options.end_time, "%g") << " s, Q"
         << options.degree << " elements on a geometry of degree "
         << options.mapping_degree
         << " (1: trilinear; 2: the surfaces interpolated quadratically), "
            "the hexahedral ellipsoid of 5 · 8^r cells. Nothing is tuned "
            "to anyone's published values; none are quoted.\n\n"
            "Peaks: the signed extreme of each displacement component [mm] "
            "and its time [s], sampled every 10 ms; volumes in mL.\n\n"
            "| step | r | cells | dofs | p0 u_x | p0 u_y | p0 u_z | p1 u_x | "
            "p1 u_y | p1 u_z | V min | V max | Newton | wall [s] |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (const Run &run : runs)
        {
          if (!run.done)
            continue;
          const benchmark::Traces &t = run.traces;
          md << "| " << run.step.name << " | " << run.refinement << " | ";
          if (!run.failure.empty())
            {
              md << "failed: " << run.failure << " |||||||||||\n";
              continue;
            }
          const auto [low, high] =
            std::minmax_element(t.volume.begin(), t.volume.end());
          md << t.n_cells << " | " << t.n_dofs << " | ";
          for (const bool at_p0 : {true, false})
            for (unsigned d = 0; d < 3; ++d)
              md << peak(t, at_p0, d) << " | ";
          md << format(*low * 1e6, "%.2f") << " | "
             << format(*high * 1e6, "%.2f") << " | " << t.newton_iterations
             << " | " << format(t.wall_time, "%.0f") << " |\n";
        }
      md << "\nTraces: `" << options.output_directory
         << "/step*_r*_q*.csv` (time, u at p0 and p1, cavity volume, "
            "pressure, active stress; SI units). Plots (the finest run of "
            "each step): `arostica2025_step*.png` next to this report.\n";
      for (const Run &run : runs)
        if (run.done && run.failure.empty() &&
            run.refinement == options.refinements.back())
          md << "\n![Step " << run.step.name << "]("
             << plot_name(run.step.name, options) << ")\n";
      solver::io::AtomicFile::write(report, md.str());
    }
  } // namespace

  CLI::App *
  add_arostica2025_command(CLI::App &app, Arostica2025Options &options)
  {
    CLI::App *command = app.add_subcommand(
      "arostica2025",
      "Arostica et al. 2025 benchmark: cardiac elastodynamics\n\n"
      "The cardiac elastodynamics benchmark of Arostica et al. (CMAME 2025) "
      "on the truncated ellipsoid: Holzapfel-Ogden, viscosity, spring-"
      "dashpots, Bestel active stress and pressure, generalized-alpha. One "
      "run per (step, refinement); writes CSV traces, one plot per step and "
      "the markdown report. Run it under mpirun to use several ranks.");
    command->add_option("--steps", options.steps, "steps (0A,0B,1,2A,2B,2C)")
      ->delimiter(',');
    command
      ->add_option("--refinements",
                   options.refinements,
                   "refinements of the 5-cell shell, 5 * 8^r cells (default "
                   "2)")
      ->delimiter(',')
      ->check(CLI::Range(1u, 5u));
    command->add_option("--degree", options.degree, "element degree (1, 2)")
      ->check(CLI::Range(1u, 2u));
    command
      ->add_option("--mapping-degree",
                   options.mapping_degree,
                   "degree of the geometry (default 2: the ellipsoid's "
                   "surfaces interpolated quadratically; 1: trilinear)")
      ->check(CLI::Range(1u, 4u));
    command->add_option("--time-step", options.time_step, "[s] (default 1e-3)")
      ->check(positive_number);
    command->add_option("--end", options.end_time, "[s] end time (default 1)")
      ->check(positive_number);
    command->add_option("--report",
                        options.report,
                        "markdown report (default "
                        "docs/verification/arostica2025.md); the plots go "
                        "next to it");
    command->add_option("--out",
                        options.output_directory,
                        "folder of the CSV traces (default "
                        "out/arostica2025)");
    return command;
  }

  int
  arostica2025(const Arostica2025Options &options)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool is_root  = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    const unsigned n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);

    std::vector<Run> runs;
    try
      {
        const double n_steps = options.end_time / options.time_step;
        if (n_steps < 1 ||
            std::abs(n_steps - std::round(n_steps)) > 1e-9 * n_steps)
          throw solver::core::InputError(
            "--end", "must be a whole number of time steps (--time-step)");
        for (const std::string &name : options.steps)
          for (const unsigned r : options.refinements)
            runs.push_back({benchmark::step(name), r, false, {}, {}});
      }
    catch (const std::exception &error)
      {
        if (is_root)
          std::cerr << "heartloop: error: " << error.what() << '\n';
        return bad_input;
      }
    std::ostringstream command_line;
    command_line << "heartloop arostica2025 --steps ";
    for (std::size_t k = 0; k < options.steps.size(); ++k)
      command_line << (k ? "," : "") << options.steps[k];
    command_line << " --refinements ";
    for (std::size_t k = 0; k < options.refinements.size(); ++k)
      command_line << (k ? "," : "") << options.refinements[k];
    command_line << " --degree " << options.degree << " --mapping-degree "
                 << options.mapping_degree;
    const fs::path report(options.report);
    const fs::path out(options.output_directory);

    bool all_converged = true;
    // Files are rank 0's; a failure there must stop every rank, or the
    // others would wait in the next run's collective calls.
    const auto on_root = [&](const std::function<void()> &write) {
      std::string failure;
      if (is_root)
        try
          {
            write();
          }
        catch (const std::exception &error)
          {
            failure = error.what();
          }
      if (dealii::Utilities::MPI::max(failure.empty() ? 0 : 1, comm) != 0)
        throw std::runtime_error(is_root ? failure : "rank 0 could not write");
    };
    try
      {
        on_root([&] {
          fs::create_directories(out);
          if (!report.parent_path().empty())
            fs::create_directories(report.parent_path());
        });
        for (Run &run : runs)
          {
            benchmark::Options o;
            o.refinement        = run.refinement;
            o.degree            = options.degree;
            o.mapping_degree    = options.mapping_degree;
            o.time_step         = options.time_step;
            o.end_time          = options.end_time;
            double     last     = -1;
            const auto progress = [&](const double t) {
              if (is_root && t >= last + 0.05 * options.end_time)
                {
                  last = t;
                  std::fprintf(stderr,
                               "arostica2025: step %s, r = %u: t = %.3f s "
                               "(%.0f %%)\n",
                               run.step.name.c_str(),
                               run.refinement,
                               t,
                               100 * t / options.end_time);
                }
            };
            try
              {
                run.traces = benchmark::run(run.step, o, comm, progress);
              }
            catch (const std::exception &error)
              {
                run.failure   = error.what();
                all_converged = false;
              }
            run.done = true;
            on_root([&] {
              if (run.failure.empty())
                {
                  write_csv(run, out / (run_name(run, options) + ".csv"));
                  if (run.refinement == options.refinements.back())
                    write_plot(run,
                               options,
                               report.parent_path() /
                                 plot_name(run.step.name, options));
                }
              std::fprintf(stderr,
                           "arostica2025: step %s, r = %u: %s, %.1f s\n",
                           run.step.name.c_str(),
                           run.refinement,
                           run.failure.empty() ? "done" : "FAILED",
                           run.traces.wall_time);
              write_report(runs, options, report, command_line.str(), n_ranks);
            });
          }
        if (is_root)
          std::cout << fs::absolute(report).lexically_normal().string() << '\n';
      }
    catch (const std::exception &error)
      {
        if (is_root)
          std::cerr << "heartloop: run failed: " << error.what() << '\n';
        return run_failure;
      }
    return all_converged ? success : run_failure;
  }
} // namespace app
