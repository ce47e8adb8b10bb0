// Checkpoint folders of a coupled run.
#include "app/run/coupled_checkpoint.h"

#include "solver/core/input_error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/binary_archive.h"
#include "solver/io/text_file.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

namespace app
{
  namespace
  {
    namespace fs = std::filesystem;
    using solver::core::InputError;

    std::string
    step_name(const unsigned step)
    {
      char name[32];
      std::snprintf(name, sizeof name, "step_%06u", step);
      return name;
    }

    std::string
    rank_file(const unsigned rank)
    {
      char name[32];
      std::snprintf(name, sizeof name, "rank_%04u.bin", rank);
      return name;
    }

    template <typename T>
    T
    checked(const std::function<T()> &read)
    {
      try
        {
          return read();
        }
      catch (const solver::io::ArchiveError &error)
        {
          throw InputError("--resume", error.what());
        }
    }
  } // namespace

  CoupledCheckpoints::CoupledCheckpoints(fs::path run_folder, MPI_Comm comm)
      : folder_(std::move(run_folder) / "checkpoints")
      , comm_(comm)
  {
  }

  void
  CoupledCheckpoints::write(solver::coupling::Electromechanics &model,
                            const CoupledRunRecord             &record,
                            const std::string                  &resolved_scene,
                            const unsigned                      kept) const
  {
    const unsigned rank    = dealii::Utilities::MPI::this_mpi_process(comm_);
    const unsigned n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm_);
    const fs::path target  = folder_ / step_name(record.step);
    const fs::path partial = target.string() + ".partial";
    if (rank == 0)
      {
        std::error_code ignored;
        fs::remove_all(partial, ignored);
        fs::create_directories(partial);
      }
    MPI_Barrier(comm_);

    solver::io::BinaryWriter state(partial / rank_file(rank));
    model.save(state);
    state.commit();

    if (rank == 0)
      {
        write_run_record(
          partial, record, resolved_scene, n_ranks, model.time());
      }
    MPI_Barrier(comm_); // every rank's file is complete
    if (rank == 0)
      {
        std::error_code ignored;
        fs::remove_all(target, ignored);
        fs::rename(partial, target);
        solver::io::AtomicFile::write(folder_ / "latest",
                                      target.filename().string() + "\n");
        // The newest `kept` complete checkpoints stay.
        std::vector<fs::path> old;
        for (const auto &entry : fs::directory_iterator(folder_))
          if (entry.is_directory() &&
              entry.path().filename().string().rfind("step_", 0) == 0 &&
              entry.path().extension() != ".partial")
            old.push_back(entry.path());
        std::sort(old.begin(), old.end());
        for (std::size_t i = 0; i + kept < old.size(); ++i)
          fs::remove_all(old[i], ignored);
      }
    MPI_Barrier(comm_);
  }

  fs::path
  CoupledCheckpoints::latest() const
  {
    std::ifstream file(folder_ / "latest");
    std::string   name;
    if (!(file >> name) || !fs::is_directory(folder_ / name))
      throw InputError("--resume",
                       "no checkpoint in " + folder_.string() +
                         " (a run writes one every coupling/checkpoint "
                         "interval, at its end and on SIGINT/SIGTERM)");
    return folder_ / name;
  }

  CoupledRunRecord
  CoupledCheckpoints::read_record(const fs::path    &checkpoint,
                                  const std::string &resolved_scene) const
  {
    return read_run_record(checkpoint,
                           resolved_scene,
                           dealii::Utilities::MPI::n_mpi_processes(comm_));
  }

  void
  CoupledCheckpoints::read_model(
    const fs::path                     &checkpoint,
    solver::coupling::Electromechanics &model) const
  {
    const unsigned rank = dealii::Utilities::MPI::this_mpi_process(comm_);
    // Every rank opens its file first and all learn whether one cannot:
    // load() is collective. (Files are written whole, so a record that
    // does not fit later means a file from elsewhere; that rank throws.)
    std::optional<solver::io::BinaryReader> state;
    std::string                             failure;
    try
      {
        state.emplace(checkpoint / rank_file(rank));
      }
    catch (const solver::io::ArchiveError &error)
      {
        failure = error.what();
      }
    if (dealii::Utilities::MPI::max(failure.empty() ? 0 : 1, comm_) > 0)
      throw InputError("--resume",
                       failure.empty()
                         ? "another rank's checkpoint file is damaged"
                         : failure);
    checked<int>([&]() {
      model.load(*state);
      return 0;
    });
  }
} // namespace app
