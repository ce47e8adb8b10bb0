// The line of nlohmann's refusal of a JSON text, for the one-line located
// errors of every JSON reader (scenes, state files, replay scripts).
#pragma once

#include "solver/io/text_file.h"

#include <nlohmann/json.hpp>

#include <string>

namespace solver::core
{
  /// 1-based line of @p error in @p text: a parse_error at its byte; an
  /// out_of_range ("number overflow parsing '1e999'", a number beyond a
  /// double) has no offset, so the number is looked up in the text; 0 if
  /// it cannot be found.
  inline unsigned
  json_error_line(const std::string               &text,
                  const nlohmann::json::exception &error)
  {
    if (const auto *parse =
          dynamic_cast<const nlohmann::json::parse_error *>(&error))
      return io::line_at(text, parse->byte == 0 ? 0 : parse->byte - 1);
    const std::string what  = error.what();
    const auto        open  = what.find('\'');
    const auto        close = what.rfind('\'');
    const auto        at    = open == std::string::npos || close <= open
                                ? std::string::npos
                                : text.find(what.substr(open + 1, close - open - 1));
    return at == std::string::npos ? 0 : io::line_at(text, at);
  }
} // namespace solver::core
