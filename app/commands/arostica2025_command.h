// heartloop arostica2025 [--steps LIST] [--refinements LIST] [--degree 1|2]
// [--mapping-degree K] [--time-step DT] [--end T] [--report FILE] [--out DIR]
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct Arostica2025Options
  {
    std::vector<std::string> steps       = {"0A", "0B", "1", "2A", "2B", "2C"};
    std::vector<unsigned>    refinements = {2};
    unsigned                 degree      = 1;
    unsigned                 mapping_degree   = 2;
    double                   time_step        = 1e-3;
    double                   end_time         = 1.0;
    std::string              output_directory = "out/arostica2025";
    std::string              report = "docs/verification/arostica2025.md";
  };

  CLI::App *
  add_arostica2025_command(CLI::App &app, Arostica2025Options &options);

  /// The cardiac elastodynamics benchmark of Arostica et al. 2025: one run
  /// per (step, refinement); writes a CSV of the traces per run, one plot
  /// per step next to the report, and the markdown report (rewritten after
  /// every run).
  int
  arostica2025(const Arostica2025Options &options);
} // namespace app
