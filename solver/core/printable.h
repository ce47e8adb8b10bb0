// Text from the user made safe to echo in a one-line message.
#pragma once

#include <cstddef>
#include <string>

namespace solver::core
{
  /// @p text fit for one line of a terminal: control bytes written as \xNN
  /// (input must not end the line, move the cursor or colour the terminal)
  /// and anything beyond @p limit bytes cut, saying how much was. Every
  /// InputError's message passes through it.
  std::string
  printable(const std::string &text, std::size_t limit = 1000);
} // namespace solver::core
