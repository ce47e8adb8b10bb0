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
    /// Version of run.json and the rank files: 2 since the wall samples
    /// carry the base and apex heights (2026-12-21).
    constexpr int checkpoint_format = 2;

    namespace fs = std::filesystem;
    using solver::core::InputError;

    /// Entries that may differ on resume: the run's length and checkpoints.
    const std::set<std::string> resumable_changes{
      "time/number of beats",
      "coupling/duration",
      "coupling/checkpoint interval",
      "coupling/checkpoints kept"};

    /// "section/entry" -> value of a printed (resolved) scene.
    std::map<std::string, std::string>
    entries_of(const std::string &resolved_scene)
    {
      std::map<std::string, std::string> entries;
      std::vector<std::string>           path;
      std::istringstream                 lines(resolved_scene);
      std::string                        line;
      const auto                         trim = [](std::string s) {
        const auto begin = s.find_first_not_of(" \t");
        const auto end   = s.find_last_not_of(" \t\r");
        return begin == std::string::npos ? std::string()
                                                                  : s.substr(begin, end - begin + 1);
      };
      while (std::getline(lines, line))
        {
          line = trim(line);
          if (line.rfind("subsection ", 0) == 0)
            path.push_back(trim(line.substr(11)));
          else if (line == "end" && !path.empty())
            path.pop_back();
          else if (line.rfind("set ", 0) == 0)
            {
              const auto equals = line.find('=');
              if (equals == std::string::npos)
                continue;
              std::string key;
              for (const auto &p : path)
                key += p + "/";
              key += trim(line.substr(4, equals - 4));
              entries[key] = trim(line.substr(equals + 1));
            }
        }
      return entries;
    }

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
        solver::io::BinaryWriter records(partial / "records.bin");
        records.put("trace/time", record.trace.time);
        records.put("trace/states", record.trace.states);
        records.put("trace/pressures", record.trace.pressures);
        records.put("trace/flows", record.trace.flows);
        records.put("trace/blood_volume", record.trace.blood_volume);
        records.put("wall", record.wall);
        std::vector<double> vertices;
        for (const auto &v : record.coarse_vertices)
          vertices.insert(vertices.end(), {v[0], v[1], v[2]});
        records.put("mesh/coarse_vertices", vertices);
        records.commit();

        nlohmann::ordered_json series = nlohmann::ordered_json::array();
        for (const auto &[t, file] : record.series)
          series.push_back({t, file});
        const nlohmann::ordered_json run = {{"format", checkpoint_format},
                                            {"ranks", n_ranks},
                                            {"time_s", model.time()},
                                            {"step", record.step},
                                            {"frame", record.frame},
                                            {"wall_s", record.wall_s},
                                            {"output_wall_s",
                                             record.output_wall_s},
                                            {"series", series},
                                            {"steps", record.steps},
                                            {"report", record.report}};
        solver::io::AtomicFile::write(partial / "run.json", run.dump(1) + "\n");
        solver::io::AtomicFile::write(partial / "scene.resolved.prm",
                                      resolved_scene);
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
    // 1. The same model: every entry but the run's length.
    std::string saved_scene;
    try
      {
        saved_scene =
          solver::io::read_text_file(checkpoint / "scene.resolved.prm");
      }
    catch (const std::exception &error)
      {
        throw InputError("--resume", error.what());
      }
    const auto saved = entries_of(saved_scene);
    const auto now   = entries_of(resolved_scene);
    for (const auto &[key, value] : now)
      {
        const auto found = saved.find(key);
        if (resumable_changes.count(key) == 0 &&
            (found == saved.end() || found->second != value))
          throw InputError(key,
                           "is " + value + " here but " +
                             (found == saved.end() ? std::string("absent")
                                                   : found->second) +
                             " in the checkpoint " + checkpoint.string() +
                             "; a resumed run needs the same scene (only "
                             "its length and checkpoint entries may change)");
      }

    // 2. The records.
    CoupledRunRecord       record;
    nlohmann::ordered_json run;
    {
      std::ifstream file(checkpoint / "run.json");
      run = nlohmann::ordered_json::parse(file, nullptr, false);
      if (!run.is_object() || !run.contains("format"))
        throw InputError("--resume",
                         (checkpoint / "run.json").string() +
                           ": missing or not a heartloop checkpoint");
      if (run.value("format", 0) != checkpoint_format)
        throw InputError("--resume",
                         (checkpoint / "run.json").string() +
                           ": written by another version of heartloop "
                           "(checkpoint format " +
                           run["format"].dump() + ", this one reads " +
                           std::to_string(checkpoint_format) + ")");
    }
    const unsigned n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm_);
    if (run["ranks"].get<unsigned>() != n_ranks)
      throw InputError("--resume",
                       checkpoint.string() + " was written by " +
                         std::to_string(run["ranks"].get<unsigned>()) +
                         " ranks; resume it with mpirun -np " +
                         std::to_string(run["ranks"].get<unsigned>()) +
                         " (this run has " + std::to_string(n_ranks) + ")");
    record.step          = run["step"];
    record.frame         = run["frame"];
    record.wall_s        = run["wall_s"];
    record.output_wall_s = run["output_wall_s"];
    for (const auto &entry : run["series"])
      record.series.emplace_back(entry[0].get<double>(),
                                 entry[1].get<std::string>());
    record.steps  = run["steps"];
    record.report = run["report"];

    checked<int>([&]() {
      solver::io::BinaryReader records(checkpoint / "records.bin");
      records.get("trace/time", record.trace.time);
      const std::size_t n = record.trace.time.size();
      records.get("trace/states", record.trace.states, n);
      records.get("trace/pressures", record.trace.pressures, n);
      records.get("trace/flows", record.trace.flows, n);
      records.get("trace/blood_volume", record.trace.blood_volume, n);
      records.get("wall", record.wall, n);
      std::vector<double> vertices;
      records.get("mesh/coarse_vertices", vertices);
      for (std::size_t i = 0; i + 2 < vertices.size(); i += 3)
        record.coarse_vertices.emplace_back(vertices[i],
                                            vertices[i + 1],
                                            vertices[i + 2]);
      return 0;
    });
    return record;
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
