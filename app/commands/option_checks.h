// Checks of numeric command-line options shared by the commands.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace app
{
  /// A finite number. CLI::Range and CLI::PositiveNumber let NaN through
  /// (every comparison with it is false), and "inf" reads as a number.
  inline const CLI::Validator finite_number(
    [](std::string &text) {
      double value = 0;
      if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value))
        return std::string("not a finite number");
      return std::string();
    },
    "FINITE");

  /// A finite number above zero (spacings, time steps, moduli).
  inline const CLI::Validator positive_number(
    [](std::string &text) {
      double value = 0;
      if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) ||
          !(value > 0))
        return std::string("not a finite number above zero");
      return std::string();
    },
    "POSITIVE");
} // namespace app
