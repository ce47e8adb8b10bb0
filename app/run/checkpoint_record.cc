// The run's records of a checkpoint: run.json, records.bin and the scene.
#include "app/run/checkpoint_record.h"

#include "solver/core/input_error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/binary_archive.h"
#include "solver/io/text_file.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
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
  } // namespace

  void
  write_run_record(const fs::path         &folder,
                   const CoupledRunRecord &record,
                   const std::string      &resolved_scene,
                   const unsigned          n_ranks,
                   const double            time_s)
  {
    solver::io::BinaryWriter records(folder / "records.bin");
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
                                        {"time_s", time_s},
                                        {"step", record.step},
                                        {"frame", record.frame},
                                        {"wall_s", record.wall_s},
                                        {"output_wall_s", record.output_wall_s},
                                        {"series", series},
                                        {"steps", record.steps},
                                        {"report", record.report}};
    solver::io::AtomicFile::write(folder / "run.json", run.dump(1) + "\n");
    solver::io::AtomicFile::write(folder / "scene.resolved.prm",
                                  resolved_scene);
  }

  CoupledRunRecord
  read_run_record(const fs::path    &checkpoint,
                  const std::string &resolved_scene,
                  const unsigned     n_ranks)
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

    // 2. The records. Every field of run.json is checked for the type it was
    //    written with: nlohmann's get<>() would throw its own type_error
    //    for a damaged file, or convert 1e30 into an unsigned (undefined).
    const std::string      json_file = (checkpoint / "run.json").string();
    CoupledRunRecord       record;
    nlohmann::ordered_json run;
    {
      std::ifstream file(checkpoint / "run.json");
      run = nlohmann::ordered_json::parse(file, nullptr, false);
      if (!run.is_object() || !run.contains("format"))
        throw InputError("--resume",
                         json_file + ": missing or not a heartloop checkpoint");
      if (!run["format"].is_number_integer() ||
          run["format"].get<std::int64_t>() != checkpoint_format)
        throw InputError("--resume",
                         json_file +
                           ": written by another version of heartloop "
                           "(checkpoint format " +
                           run["format"].dump() + ", this one reads " +
                           std::to_string(checkpoint_format) + ")");
    }
    const auto damaged = [&](const std::string &field,
                             const std::string &expected) {
      return InputError("--resume",
                        json_file + ": '" + field + "' is missing or not " +
                          expected + " (a damaged checkpoint)");
    };
    const auto count = [&](const char *field) {
      const auto found = run.find(field);
      if (found == run.end() || !found->is_number_unsigned() ||
          found->get<std::uint64_t>() > std::numeric_limits<unsigned>::max())
        throw damaged(field, "a count");
      return found->get<unsigned>();
    };
    const auto seconds = [&](const char *field) {
      const auto found = run.find(field);
      if (found == run.end() || !found->is_number() ||
          !std::isfinite(found->get<double>()))
        throw damaged(field, "a finite number");
      return found->get<double>();
    };
    const unsigned saved_ranks = count("ranks");
    if (saved_ranks != n_ranks)
      throw InputError("--resume",
                       checkpoint.string() + " was written by " +
                         std::to_string(saved_ranks) +
                         " ranks; resume it with mpirun -np " +
                         std::to_string(saved_ranks) + " (this run has " +
                         std::to_string(n_ranks) + ")");
    record.step          = count("step");
    record.frame         = count("frame");
    record.wall_s        = seconds("wall_s");
    record.output_wall_s = seconds("output_wall_s");
    const auto series    = run.find("series");
    if (series == run.end() || !series->is_array())
      throw damaged("series", "a list of [time, file]");
    for (const auto &entry : *series)
      {
        if (!entry.is_array() || entry.size() != 2 || !entry[0].is_number() ||
            !entry[1].is_string())
          throw damaged("series", "a list of [time, file]");
        record.series.emplace_back(entry[0].get<double>(),
                                   entry[1].get<std::string>());
      }
    // Written as the run keeps them: null before the first entry.
    record.steps  = run.value("steps", nlohmann::ordered_json());
    record.report = run.value("report", nlohmann::ordered_json());
    if (!record.steps.is_null() && !record.steps.is_array())
      throw damaged("steps", "a list");
    if (!record.report.is_null() && !record.report.is_object())
      throw damaged("report", "an object");

    try
      {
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
      }
    catch (const solver::io::ArchiveError &error)
      {
        throw InputError("--resume", error.what());
      }
    return record;
  }
} // namespace app
