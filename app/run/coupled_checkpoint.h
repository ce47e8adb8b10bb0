// Checkpoints of a 3D-0D run: checkpoints/step_NNNNNN/ in the run folder
// holds the model's state (one file per rank) and the run's records (rank
// 0); checkpoints/latest names the newest complete one. `heartloop run
// SCENE --resume RUN_DIR` continues from it.
#pragma once

#include "app/run/checkpoint_record.h"
#include "solver/coupling/electromechanics.h"

#include <deal.II/base/mpi.h>

#include <filesystem>
#include <string>

namespace app
{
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
