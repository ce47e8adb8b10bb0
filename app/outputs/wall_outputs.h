// The 3D biomarkers of a coupled run: LFS, WT, total activation time and the
// stress statistics (paper Table 1, Secs. 4.2-4.3), their traces, and
// report.md beside the paper's literature values.
#pragma once

#include "solver/analysis/wall_motion.h"
#include "solver/circulation/circulation_simulation.h"
#include "solver/ep/monodomain_solver.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace app
{
  /// WallMotion samples at the times of the circulation trace.
  using WallTrace = std::vector<solver::analysis::WallSample>;

  /// The total activation time: the latest minus the earliest activation
  /// over the EP nodes reached [ms], and the fraction of nodes reached.
  /// Collective.
  std::pair<double, double>
  total_activation_time(const solver::ep::MonodomainSolver &ep);

  /**
   * The "tissue" block of biomarkers.json for the last beat of @p trace
   * (beats of @p n_per_beat samples; a shorter run: all of it): LFS and WT
   * between the beat's start and end systole (the LV volume's minimum), the
   * extreme stresses over the beat, the activation time.
   */
  nlohmann::ordered_json
  wall_biomarkers_json(const solver::circulation::CirculationTrace &trace,
                       const WallTrace                             &wall,
                       unsigned                                     n_per_beat,
                       std::pair<double, double>                    activation);

  /// wall_traces.csv: time, L, T and the stress statistics, with units.
  void
  write_wall_csv(const solver::circulation::CirculationTrace &trace,
                 const WallTrace                             &wall,
                 const std::filesystem::path                 &file);

  /// The sentence of report.md that says whether the reported beat is
  /// periodic: the beat-to-beat change of EDV and ESV of the last two beats
  /// (biomarkers.json's beat_to_beat_relative_change), or that there is one
  /// beat or none.
  std::string
  periodicity_line(const nlohmann::ordered_json &biomarkers);

  /// report.md: the paper's Table 1 (literature and the paper's simulation)
  /// beside this run's values, links to the plots and, with
  /// @p end_systole_frame ("0019"), to that frame's pictures.
  void
  write_report(const nlohmann::ordered_json &biomarkers,
               const std::filesystem::path  &folder,
               const std::string            &end_systole_frame = "");
} // namespace app
