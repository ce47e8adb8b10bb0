// The Land 2015 mechanics benchmark study: runs, land2015_results.json, one
// plot per problem and the markdown report. Every run uses all ranks; runs
// are sequential, so their wall times can be compared.
#include "app/commands/land2015_command.h"
#include "app/commands/option_checks.h"

#include "app/exit_codes.h"

#include "render/backends/figure_renderer.h"
#include "render/backends/png_file.h"
#include "solver/core/input_error.h"
#include "solver/core/units.h"
#include "solver/io/atomic_file.h"
#include "solver/verification/land2015_benchmark.h"

#include <deal.II/base/mpi.h>

#include <nlohmann/json.hpp>

#include <algorithm>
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
    using solver::core::kilopascal_per_pascal;
    using solver::core::millimetre_per_metre;
    using solver::verification::land2015::Land2015Case;
    using solver::verification::land2015::Land2015Result;

    std::string
    format(const double value, const char *spec = "%.3f")
    {
      if (!std::isfinite(value))
        return "—";
      char text[48];
      std::snprintf(text, sizeof text, spec, value);
      return text;
    }

    /// One planned run and, once done, its result.
    struct Run
    {
      Run(const Land2015Case &planned, const bool in_kappa_study)
          : benchmark_case(planned)
          , kappa_study(in_kappa_study)
      {
      }
      Land2015Case   benchmark_case;
      bool           kappa_study;
      bool           done = false;
      Land2015Result result;
    };

    std::vector<unsigned>
    refinements_of(const Land2015Options &options, const unsigned problem)
    {
      if (!options.refinements.empty())
        return options.refinements;
      return problem == 1 ? std::vector<unsigned>{0, 1, 2}
                          : std::vector<unsigned>{1, 2, 3};
    }

    /// The planned runs: per problem the grid, coarsest first, then the
    /// kappa study on the middle mesh with Q2 (without the grid's kappa,
    /// which the grid already ran there).
    std::vector<Run>
    plan(const Land2015Options &options)
    {
      using namespace solver::verification::land2015;
      std::vector<Run> runs;
      for (const unsigned problem : options.problems)
        {
          const double                C = land2015_stiffness(problem);
          const std::vector<unsigned> refinements =
            refinements_of(options, problem);
          for (const unsigned r : refinements)
            for (const unsigned degree : options.degrees)
              runs.emplace_back(Land2015Case{problem,
                                             r,
                                             degree,
                                             options.bulk_ratio * C,
                                             options.load_steps},
                                false);
          std::vector<double> moduli = options.bulk_moduli;
          if (moduli.empty())
            moduli = {1e2 * C, 1e3 * C, 1e4 * C};
          const unsigned middle = refinements[refinements.size() / 2];
          const bool     has_q2 =
            std::find(options.degrees.begin(), options.degrees.end(), 2u) !=
            options.degrees.end();
          for (const double kappa : moduli)
            if (!has_q2 ||
                std::abs(kappa - options.bulk_ratio * C) > 1e-9 * kappa)
              runs.emplace_back(
                Land2015Case{problem, middle, 2, kappa, options.load_steps},
                true);
        }
      return runs;
    }

    nlohmann::ordered_json
    millimetres(const dealii::Point<3> &x)
    {
      return {millimetre_per_metre * x[0],
              millimetre_per_metre * x[1],
              millimetre_per_metre * x[2]};
    }

    std::string
    newton_per_step(const Land2015Result &r)
    {
      std::string text;
      for (std::size_t k = 0; k < r.newton_iterations.size(); ++k)
        text += (k ? " " : "") + std::to_string(r.newton_iterations[k]);
      return text;
    }

    /// The finest converged Q2 run of @p problem at the grid's kappa (or
    /// any finest converged run), for the plot; null if none.
    const Run *
    plotted_run(const std::vector<Run> &runs, const unsigned problem)
    {
      const Run *best = nullptr;
      for (const Run &run : runs)
        if (run.done && run.result.converged &&
            run.benchmark_case.problem == problem && !run.kappa_study)
          {
            const auto key = [](const Run &r) {
              return std::make_pair(r.benchmark_case.degree,
                                    r.benchmark_case.refinement);
            };
            if (!best || key(run) > key(*best))
              best = &run;
          }
      return best;
    }

    void
    write_plot(const Run &run, const fs::path &file)
    {
      const unsigned problem = run.benchmark_case.problem;
      render::Figure figure;
      figure.title =
        "Land 2015 Problem " + std::to_string(problem) +
        (problem == 1 ? ": deflection line" : ": deformed midlines (y = 0)") +
        ", Q" + std::to_string(run.benchmark_case.degree) +
        ", r = " + std::to_string(run.benchmark_case.refinement);
      figure.x_axis.label           = "x [mm]";
      figure.y_axis.label           = "z [mm]";
      const render::Color colours[] = {render::palette::blue,
                                       render::palette::vermillion};
      for (std::size_t k = 0; k < run.result.lines.size(); ++k)
        {
          const auto    &line = run.result.lines[k];
          render::Series reference, deformed;
          reference.label = line.name + " (reference)";
          reference.color = render::palette::grey;
          deformed.label  = line.name + " (deformed)";
          deformed.color  = colours[k % 2];
          for (std::size_t i = 0; i < line.reference.size(); ++i)
            {
              reference.x.push_back(millimetre_per_metre *
                                    line.reference[i][0]);
              reference.y.push_back(millimetre_per_metre *
                                    line.reference[i][2]);
              deformed.x.push_back(millimetre_per_metre * line.deformed[i][0]);
              deformed.y.push_back(millimetre_per_metre * line.deformed[i][2]);
            }
          figure.series.push_back(reference);
          figure.series.push_back(deformed);
        }
      render::write_png(file, render::FigureRenderer(20.0f).render(figure));
    }

    void
    write_report(const std::vector<Run> &runs,
                 const Land2015Options  &options,
                 const fs::path         &report,
                 const std::string      &command_line,
                 const unsigned          n_ranks)
    {
      const fs::path folder = report.parent_path();
      if (!folder.empty())
        fs::create_directories(folder);

      // Raw numbers.
      nlohmann::ordered_json json = nlohmann::ordered_json::array();
      for (const Run &run : runs)
        if (run.done)
          {
            const Land2015Result  &r      = run.result;
            const Land2015Case    &c      = run.benchmark_case;
            nlohmann::ordered_json probes = nlohmann::ordered_json::array();
            for (const auto &x : r.probes.deformed)
              probes.push_back(millimetres(x));
            nlohmann::ordered_json lines = nlohmann::ordered_json::object();
            for (const auto &line : r.lines)
              {
                nlohmann::ordered_json points = nlohmann::ordered_json::array();
                for (const auto &x : line.deformed)
                  points.push_back(millimetres(x));
                lines[line.name] = points;
              }
            json.push_back(
              {{"problem", c.problem},
               {"refinement", c.refinement},
               {"degree", c.degree},
               {"bulk_modulus_Pa", c.bulk_modulus},
               {"kappa_study", run.kappa_study},
               {"load_steps", c.load_steps},
               {"dofs", r.n_dofs},
               {"cells", r.n_cells},
               {"converged", r.converged},
               {"failure", r.failure},
               {"probe_names", r.probes.name},
               {"probes_deformed_mm", probes},
               {"load_fractions", r.load_fractions},
               {"newton_iterations_per_step", r.newton_iterations},
               {"newton_iterations_total", r.total_newton_iterations},
               {"rejected_steps", r.n_rejected_steps},
               {"epicardial_probe_tolerance_m", r.epicardial_probe_tolerance},
               {"wall_seconds", r.wall_time},
               {"ranks", n_ranks},
               {"lines_deformed_mm", lines}});
          }
      solver::io::AtomicFile::write(folder / "land2015_results.json",
                                    json.dump(2) + "\n");

      // The markdown report.
      const std::size_t n_done =
        std::count_if(runs.begin(), runs.end(), [](const Run &r) {
          return r.done;
        });
      std::ostringstream md;
      md << "# Land et al. 2015 cardiac mechanics benchmark\n\n";
      if (n_done < runs.size())
        md << "**Partial: " << n_done << " of " << runs.size()
           << " runs done; the rest are still running or were stopped.**\n\n";
      md << "Written by `" << command_line << "` on " << n_ranks
         << " rank(s). Setup: docs/mechanics.md (section \"Land 2015 "
            "benchmark\"), geometry and probes: "
            "docs/verification/land2015-geometry.md. Quasi-static, "
            "pressure (and T_a in Problem 3) ramped linearly in "
         << options.load_steps
         << " load steps (a failed step is halved, at most 6 times); "
            "epicardium free, no base condition. Nothing is tuned to the "
            "published values; these are not reproduced here. kappa is the "
            "bulk modulus of kappa/2 (J - 1) ln J.\n\n"
            "Apex and line points lie on the true ellipsoid surfaces, up to "
            "the chord sag outside the trilinear mesh; they take the "
            "displacement of the nearest mesh point within "
            "ProbeOptions::max_distance_outside = 1.5 mm * 4^max(0, 2 - r) "
            "(from r = 3 on, 1.5 mm: points of the r = 3 mesh lie farther than "
            "0.375 mm from the exact surface).\n\n";
      for (const unsigned problem : options.problems)
        {
          const bool beam = problem == 1;
          md << "## Problem " << problem
             << (problem == 1 ? ": beam bending, p = 0.004 kPa"
                 : problem == 2
                   ? ": passive ellipsoid inflation, p = 10 kPa"
                   : ": ellipsoid inflation and contraction, p = 15 kPa, "
                     "T_a = 60 kPa")
             << "\n\n";
          md << (beam ? "| r | Q | kappa [kPa] | dofs | tip x [mm] | tip "
                        "z [mm] | Newton total | Newton max/step | per step "
                        "| wall [s] |\n"
                        "|---|---|---|---|---|---|---|---|---|---|\n"
                      : "| r | Q | kappa [kPa] | dofs | endo apex z [mm] | "
                        "epi apex z [mm] | Newton total | Newton max/step | "
                        "per step | wall [s] |\n"
                        "|---|---|---|---|---|---|---|---|---|---|\n");
          for (const Run &run : runs)
            {
              if (!run.done || run.benchmark_case.problem != problem)
                continue;
              const Land2015Result &r = run.result;
              const Land2015Case   &c = run.benchmark_case;
              md << "| " << c.refinement << " | " << c.degree << " | "
                 << format(kilopascal_per_pascal * c.bulk_modulus, "%g")
                 << (run.kappa_study ? " (κ study)" : "") << " | " << r.n_dofs
                 << " | ";
              if (r.converged && beam)
                md << format(millimetre_per_metre * r.probes.deformed[0][0])
                   << " | "
                   << format(millimetre_per_metre * r.probes.deformed[0][2]);
              else if (r.converged)
                md << format(millimetre_per_metre * r.probes.deformed[0][2])
                   << " | "
                   << format(millimetre_per_metre * r.probes.deformed[1][2]);
              else
                md << "failed | failed";
              md << " | " << r.total_newton_iterations << " | "
                 << r.max_newton_iterations << " | " << newton_per_step(r)
                 << (r.n_rejected_steps
                       ? " (" + std::to_string(r.n_rejected_steps) +
                           " rejected)"
                       : std::string())
                 << " | " << format(r.wall_time, "%.1f") << " |\n";
            }
          for (const Run &run : runs)
            if (run.done && run.benchmark_case.problem == problem &&
                !run.result.converged)
              md << "\nFailed: r = " << run.benchmark_case.refinement << ", Q"
                 << run.benchmark_case.degree << ", kappa = "
                 << format(kilopascal_per_pascal *
                             run.benchmark_case.bulk_modulus,
                           "%g")
                 << " kPa: " << run.result.failure << "\n";
          if (const Run *plotted = plotted_run(runs, problem))
            {
              const fs::path plot = folder / ("land2015_problem" +
                                              std::to_string(problem) + ".png");
              write_plot(*plotted, plot);
              md << "\n![Problem " << problem << "]("
                 << plot.filename().string() << ")\n";
            }
          md << "\n";
        }
      solver::io::AtomicFile::write(report, md.str());
    }
  } // namespace

  CLI::App *
  add_land2015_command(CLI::App &app, Land2015Options &options)
  {
    CLI::App *command = app.add_subcommand(
      "land2015",
      "Land et al. 2015 benchmark: beam and ellipsoid mechanics\n\n"
      "The Land et al. 2015 cardiac mechanics benchmark (beam, passive and "
      "active ellipsoid): one run per (refinement, degree) and a bulk "
      "modulus study; writes the markdown report, land2015_results.json and "
      "one plot per problem next to it. Run it under mpirun to use several "
      "ranks. The scenes scenes/land2015_problem{1,2,3}.prm document the "
      "parameters, which the command builds in code.");
    command->add_option("--problems", options.problems, "problems (1,2,3)")
      ->delimiter(',')
      ->check(CLI::Range(1u, 3u));
    command
      ->add_option("--refinements",
                   options.refinements,
                   "global refinements (default: 0,1,2 beam, 1,2,3 "
                   "ellipsoid)")
      ->delimiter(',');
    command->add_option("--degrees", options.degrees, "element degrees (1,2)")
      ->delimiter(',')
      ->check(CLI::Range(1u, 2u));
    command
      ->add_option("--bulk-ratio",
                   options.bulk_ratio,
                   "kappa / C of the refinement x degree grid (default 1000)")
      ->check(positive_number);
    command
      ->add_option("--bulk-moduli",
                   options.bulk_moduli,
                   "kappa [Pa] of the study on the middle mesh with Q2 "
                   "(default: 1e2, 1e3, 1e4 times C)")
      ->check(positive_number)
      ->delimiter(',');
    command
      ->add_option("--load-steps",
                   options.load_steps,
                   "load steps of the ramp (default 10)")
      ->check(CLI::Range(1u, 1000u));
    command->add_option("--report",
                        options.report,
                        "markdown report (default "
                        "docs/verification/land2015.md); the json and the "
                        "plots go next to it");
    command->add_option("--out",
                        options.output_directory,
                        "folder of the final states, one .vtu per run "
                        "(default out/land2015)");
    return command;
  }

  int
  land2015(const Land2015Options &options)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool is_root  = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    const unsigned n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);

    // 1. The planned runs; bad input is reported before any run.
    std::vector<Run> runs;
    try
      {
        for (const unsigned problem : options.problems)
          for (const unsigned r : refinements_of(options, problem))
            if (problem > 1 && r < 1)
              throw solver::core::InputError(
                "--refinements", "the ellipsoid needs refinement >= 1");
        for (const double kappa : options.bulk_moduli)
          if (!(kappa > 0))
            throw solver::core::InputError("--bulk-moduli", "must be positive");
        runs = plan(options);
      }
    catch (const std::exception &error)
      {
        if (is_root)
          std::cerr << "heartloop: error: " << error.what() << '\n';
        return bad_input;
      }
    std::ostringstream command_line;
    command_line << "heartloop land2015 --problems ";
    for (std::size_t k = 0; k < options.problems.size(); ++k)
      command_line << (k ? "," : "") << options.problems[k];
    command_line << " --load-steps " << options.load_steps << " --bulk-ratio "
                 << options.bulk_ratio;
    const fs::path report(options.report);
    const fs::path out(options.output_directory);

    // 2. The runs, in plan order; the report is rewritten after each, so
    //    that a study stopped early still documents what it finished.
    try
      {
        if (is_root)
          fs::create_directories(out);
        for (Run &run : runs)
          {
            const Land2015Case &c = run.benchmark_case;
            char                name[96];
            std::snprintf(name,
                          sizeof name,
                          "problem%u_r%u_q%u_kappa%g.vtu",
                          c.problem,
                          c.refinement,
                          c.degree,
                          c.bulk_modulus);
            if (is_root)
              std::fprintf(stderr,
                           "land2015: problem %u, r = %u, Q%u, kappa = %g "
                           "Pa ...\n",
                           c.problem,
                           c.refinement,
                           c.degree,
                           c.bulk_modulus);
            run.result = solver::verification::land2015::run_land2015(
              c, comm, (out / name).string());
            run.done = true;
            if (is_root)
              {
                std::fprintf(stderr,
                             "land2015: %s, %u Newton iterations, %.1f s\n",
                             run.result.converged ? "converged" : "FAILED",
                             run.result.total_newton_iterations,
                             run.result.wall_time);
                write_report(
                  runs, options, report, command_line.str(), n_ranks);
              }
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
    const bool all_converged =
      std::all_of(runs.begin(), runs.end(), [](const Run &r) {
        return r.result.converged;
      });
    return all_converged ? success : run_failure;
  }
} // namespace app
