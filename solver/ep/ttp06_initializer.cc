// Cached single-cell TTP06 initialization.
#include "solver/ep/ttp06_initializer.h"

#include "solver/io/atomic_file.h"
#include "solver/io/cache_key.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace solver::ep
{
  namespace
  {
    // Bump when the equations or the time stepping change: old caches then
    // no longer match.
    constexpr const char *model_version = "ttp06-epi-cellml/1";
  } // namespace

  Ttp06Initializer::Ttp06Initializer(const Ttp06Parameters &parameters,
                                     const Ttp06Protocol   &protocol)
      : parameters_(parameters)
      , protocol_(protocol)
  {
  }

  std::string
  Ttp06Initializer::canonical_inputs() const
  {
    std::string text = model_version;
    for (const auto &[name, value] : parameters_.entries())
      text += ";" + name + "=" + io::round_trip(value);
    text += ";dt=" + io::round_trip(protocol_.dt);
    text += ";period=" + io::round_trip(protocol_.period);
    text += ";n_beats=" + std::to_string(protocol_.n_beats);
    text +=
      ";stimulus_amplitude=" + io::round_trip(protocol_.stimulus_amplitude);
    text += ";stimulus_duration=" + io::round_trip(protocol_.stimulus_duration);
    for (const Ttp06VariableInfo &v : ttp06_variables())
      text +=
        ";" + std::string(v.name) + "_0=" + io::round_trip(v.initial_value);
    return text;
  }

  std::string
  Ttp06Initializer::key() const
  {
    return io::cache_key(canonical_inputs());
  }

  std::filesystem::path
  Ttp06Initializer::cache_file(const std::filesystem::path &cache_dir) const
  {
    return cache_dir / ("ttp06_" + key() + ".json");
  }

  Ttp06State
  Ttp06Initializer::state(const std::filesystem::path &cache_dir)
  {
    const std::filesystem::path file      = cache_file(cache_dir);
    const std::string           inputs    = canonical_inputs();
    const auto                 &variables = ttp06_variables();

    loaded_from_cache_ = false;
    if (std::ifstream in{file})
      {
        // A file that does not parse or does not match is recomputed.
        try
          {
            const nlohmann::json json = nlohmann::json::parse(in);
            if (json.at("inputs").get<std::string>() == inputs)
              {
                Ttp06State cached;
                for (std::size_t k = 0; k < n_ttp06_variables; ++k)
                  cached.y[k] =
                    json.at("state").at(variables[k].name).get<double>();
                loaded_from_cache_ = true;
                return cached;
              }
          }
        catch (const nlohmann::json::exception &)
          {
          }
      }

    const Ttp06SingleCellResult result =
      simulate_single_cell(Ttp06Cell(parameters_),
                           protocol_,
                           Ttp06State::initial());

    nlohmann::json json;
    json["model"]  = "ten Tusscher-Panfilov 2006, epicardial";
    json["key"]    = key();
    json["inputs"] = inputs;
    for (std::size_t k = 0; k < n_ttp06_variables; ++k)
      json["state"][variables[k].name] = result.final_state.y[k];
    const Ttp06BeatBiomarkers &b              = result.last_beat;
    json["last_beat"]["resting_potential_mV"] = b.resting_potential;
    json["last_beat"]["peak_potential_mV"]    = b.peak_potential;
    json["last_beat"]["apd90_ms"]             = b.apd90;
    json["last_beat"]["peak_Ca_i_mM"]         = b.peak_Ca_i;

    std::filesystem::create_directories(cache_dir);
    io::AtomicFile::write(file, json.dump(2) + "\n");
    return result.final_state;
  }
} // namespace solver::ep
