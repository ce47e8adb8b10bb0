// heartloop land2015 [--problems LIST] [--refinements LIST] [--degrees LIST]
// [--bulk-ratio R] [--bulk-moduli LIST] [--load-steps N] [--report FILE]
// [--out DIR]
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct Land2015Options
  {
    std::vector<unsigned> problems = {1, 2, 3};
    /// Empty: 0, 1, 2 for the beam and 1, 2, 3 for the ellipsoid.
    std::vector<unsigned> refinements;
    std::vector<unsigned> degrees = {1, 2};
    /// kappa / C of the refinement x degree grid [-].
    double bulk_ratio = 1e3;
    /// kappa of the study at the middle refinement, Q2 [Pa]; empty:
    /// {1e2, 1e3, 1e4} C of each problem.
    std::vector<double> bulk_moduli;
    unsigned            load_steps       = 10;
    std::string         output_directory = "out/land2015";
    std::string         report           = "docs/verification/land2015.md";
  };

  CLI::App *
  add_land2015_command(CLI::App &app, Land2015Options &options);

  /// The Land et al. 2015 mechanics benchmark study: per problem one run per
  /// (refinement, degree) at kappa = bulk_ratio C, plus a kappa study on the
  /// middle mesh with Q2; writes the markdown report (rewritten after every
  /// run), land2015_results.json and one plot per problem next to it.
  int
  land2015(const Land2015Options &options);
} // namespace app
