// JSON state files of the circulation.
#include "solver/circulation/state_file.h"

#include "solver/core/input_error.h"
#include "solver/core/json_errors.h"
#include "solver/io/atomic_file.h"
#include "solver/io/text_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace solver::circulation
{
  CirculationState
  read_state_file(const std::filesystem::path &file)
  {
    const std::string source = file.string();
    if (!std::filesystem::is_regular_file(file))
      throw core::InputError(source, 0, "", "state file not found");
    std::string text;
    try
      {
        text = io::read_text_file(file);
      }
    catch (const std::runtime_error &)
      {
        throw core::InputError(source, 0, "", "cannot open state file");
      }
    const auto line_of = [&text](const std::size_t offset) {
      return io::line_at(text, offset);
    };

    nlohmann::json json;
    try
      {
        json = nlohmann::json::parse(text);
      }
    catch (const nlohmann::json::parse_error &error)
      {
        throw core::InputError(source,
                               core::json_error_line(text, error),
                               "",
                               "malformed JSON");
      }
    catch (const nlohmann::json::out_of_range &error)
      {
        throw core::InputError(source,
                               core::json_error_line(text, error),
                               "",
                               "a number out of the range of a double");
      }
    if (!json.is_object())
      throw core::InputError(source, 1, "", "expected a JSON object");

    CirculationState state;
    for (unsigned i = 0; i < CirculationState::n_components; ++i)
      {
        const std::string name(CirculationState::name(i));
        if (!json.contains(name))
          throw core::InputError(source, 0, name, "missing state component");
        const auto &value = json[name];
        const auto  at    = text.find("\"" + name + "\"");
        if (!value.is_number() || !std::isfinite(value.get<double>()))
          throw core::InputError(source,
                                 line_of(at),
                                 name,
                                 "expected a finite number");
        state[i] = value.get<double>();
        if (i < CirculationState::Q_AR_SYS && state[i] < 0)
          throw core::InputError(source, line_of(at), name, "must be >= 0");
      }
    for (const auto &[key, value] : json.items())
      {
        bool known = key == "time";
        for (unsigned i = 0; i < CirculationState::n_components; ++i)
          known = known || key == CirculationState::name(i);
        if (!known)
          throw core::InputError(source,
                                 line_of(text.find("\"" + key + "\"")),
                                 key,
                                 "unknown state component");
      }
    return state;
  }

  void
  write_state_file(const std::filesystem::path &file,
                   const CirculationState      &state,
                   const double                 time)
  {
    nlohmann::ordered_json json;
    json["time"] = time;
    for (unsigned i = 0; i < CirculationState::n_components; ++i)
      json[std::string(CirculationState::name(i))] = state[i];
    io::AtomicFile::write(file, json.dump(2) + "\n");
  }
} // namespace solver::circulation
