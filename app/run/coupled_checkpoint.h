// Checkpoints of a 3D-0D run: checkpoints/step_NNNNNN/ in the run folder
// holds the model's state (one file per rank) and the run's records (rank
// 0); checkpoints/latest names the newest complete one. `heartloop run
// SCENE --resume RUN_DIR` continues from it.
#pragma once

#include "app/outputs/wall_outputs.h"
#include "solver/circulation/circulation_simulation.h"
#include "solver/coupling/electromechanics.h"

#include <deal.II/base/mpi.h>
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

  /**
   * Writes and reads the checkpoints of one run folder. A checkpoint is
   * written into step_NNNNNN.partial/ and renamed when every rank's file is
   * in place, then `latest` is replaced (atomically): a run killed at any
   * moment leaves the previous checkpoint intact. The model's save() renews
   * the preconditioners, so a resumed run repeats the uninterrupted one
   * bit for bit on the same number of ranks.
   */
  class CoupledCheckpoints
  {
  public:
    CoupledCheckpoints(std::filesystem::path run_folder, MPI_Comm comm);

    /// Writes a checkpoint of @p model and @p record with the run's
    /// resolved scene; keeps the newest @p kept. Collective.
    void
    write(solver::coupling::Electromechanics &model,
          const CoupledRunRecord             &record,
          const std::string                  &resolved_scene,
          unsigned                            kept) const;

    /// The newest complete checkpoint.
    /// @throws solver::core::InputError ("--resume") if there is none.
    std::filesystem::path
    latest() const;

    /**
     * The records of @p checkpoint (every rank reads them).
     * @throws solver::core::InputError naming the entry when the scene
     *   differs from the checkpoint's in anything but the run's length and
     *   the checkpoint entries, "--resume" when the number of ranks differs
     *   or a file is damaged.
     */
    CoupledRunRecord
    read_record(const std::filesystem::path &checkpoint,
                const std::string           &resolved_scene) const;

    /// This rank's model state from @p checkpoint. Collective.
    /// @throws solver::core::InputError ("--resume") for a damaged file.
    void
    read_model(const std::filesystem::path        &checkpoint,
               solver::coupling::Electromechanics &model) const;

  private:
    std::filesystem::path folder_; ///< <run>/checkpoints
    MPI_Comm              comm_;
  };
} // namespace app
