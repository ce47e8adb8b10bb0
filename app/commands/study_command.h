// heartloop study: the paper's parameter studies (Secs. 4.3-4.4), each a set
// of coupled runs of scenes that include scenes/baseline.prm, and their
// tables in the layout of the paper's Tables 2-4 with overlaid PV loops.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct StudyOptions
  {
    std::string              study; ///< cross-fibers | fiber-methods
    std::string              resolution = "coarse"; ///< coarse | paper
    std::string              scenes     = "scenes"; ///< folder of the scenes
    std::string              output_directory;
    std::vector<std::string> overrides;
    /// Cases to run ("i", "drbm", ...); empty: all. The tables show every
    /// case whose folder exists, so a study can be run in parts.
    std::vector<std::string> only_cases;
    /// Run nothing: write the tables from the case folders in --out (the
    /// parts of a study run at different times, or on other machines).
    bool tables_only = false;
  };

  CLI::App *
  add_study_command(CLI::App &app, StudyOptions &options);

  /// Runs every case in turn (in process, on every rank), then writes
  /// study.md, study.json and plots/pv_loops_{lv,rv}.png. Exit code 1 if a
  /// case failed (the others still run and are tabulated).
  int
  study(const StudyOptions &options);
} // namespace app
