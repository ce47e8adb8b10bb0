// One-line formatting of input errors: "file:line: entry 'x': message".
#include "solver/core/input_error.h"

#include "solver/core/printable.h"

#include <cstdio>

namespace solver::core
{
  namespace
  {
    std::string
    format(const std::string &file,
           const unsigned     line,
           const std::string &entry,
           const std::string &message)
    {
      std::string text = file.empty() ? "" : file;
      if (!file.empty() && line > 0)
        text += ":" + std::to_string(line);
      if (!text.empty())
        text += ": ";
      if (!entry.empty())
        text += "entry '" + printable(entry, 200) + "': ";
      return printable(text + message);
    }
  } // namespace

  std::string
  printable(const std::string &text, const std::size_t limit)
  {
    std::string result;
    for (std::size_t i = 0; i < text.size(); ++i)
      {
        if (result.size() >= limit)
          return result + "... (" + std::to_string(text.size() - i) +
                 " more bytes)";
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7f)
          {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
            result += escaped;
          }
        else
          result += text[i];
      }
    return result;
  }

  InputError::InputError(std::string    file,
                         const unsigned line,
                         std::string    entry,
                         std::string    message)
      : std::runtime_error(format(file, line, entry, message))
      , file_(std::move(file))
      , line_(line)
      , entry_(std::move(entry))
      , message_(std::move(message))
  {
  }

  InputError::InputError(std::string entry, std::string message)
      : InputError("", 0, std::move(entry), std::move(message))
  {
  }

  InputError
  InputError::located_at(const std::string &file, const unsigned line) const
  {
    return InputError(file, line, entry_, message_);
  }
} // namespace solver::core
