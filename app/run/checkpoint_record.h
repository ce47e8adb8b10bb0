// The run's records in a checkpoint folder (rank 0's files: run.json,
// records.bin, scene.resolved.prm), written and read without the model: the
// part of a checkpoint that a resumed run takes as it is found on disk, so
// the part tests/fuzz/fuzz_checkpoint_record.cc feeds.
#pragma once

#include "app/outputs/wall_outputs.h"
#include "solver/circulation/circulation_simulation.h"

#include <deal.II/base/point.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace app
{
  /// What a coupled run has recorded when it writes a checkpoint, besides
  /// the model's state.
  struct CoupledRunRecord
  {
    unsigned step          = 0; ///< SIS steps done
    unsigned frame         = 0; ///< number of the next output frame
    double   wall_s        = 0; ///< wall time of the run so far [s]
    double   output_wall_s = 0; ///< of it, samples, outputs, checkpoints [s]
    solver::circulation::CirculationTrace trace;
    WallTrace                             wall;
    /// (time, VTU) of the outputs so far, for electromechanics.pvd.
    std::vector<std::pair<double, std::string>> series;
    nlohmann::ordered_json                      steps, report;
    /// Level-0 vertices of the mechanics mesh: the stress-free Omega_0.
    std::vector<dealii::Point<3>> coarse_vertices;
  };

  /// Writes @p record, the run's @p n_ranks and model time @p time_s, and
  /// the resolved scene into @p folder (atomically, file by file).
  void
  write_run_record(const std::filesystem::path &folder,
                   const CoupledRunRecord      &record,
                   const std::string           &resolved_scene,
                   unsigned                     n_ranks,
                   double                       time_s);

  /**
   * The records in @p folder, checked against this run: the same scene but
   * for the run's length and the checkpoint entries, the same @p n_ranks,
   * the format of this version, every field of the type it was written
   * with and every record of its size.
   * @throws solver::core::InputError naming the scene entry that differs,
   *   or "--resume" with the file for anything else; nothing else.
   */
  CoupledRunRecord
  read_run_record(const std::filesystem::path &folder,
                  const std::string           &resolved_scene,
                  unsigned                     n_ranks);
} // namespace app
