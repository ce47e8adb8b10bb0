// VTK's own messages kept off the terminal: VTK prints its errors as
// several coloured lines with object addresses, which a user cannot act on.
// While a VtkMessages lives they are collected instead, and the reader that
// failed puts the first into the one line of its own error.
#pragma once

#include <string>

class vtkOutputWindow;

namespace solver::io
{
  class VtkMessages
  {
  public:
    /// Collects VTK's errors and warnings from here on (until destroyed,
    /// when VTK's previous output window is back).
    VtkMessages();
    ~VtkMessages();
    VtkMessages(const VtkMessages &) = delete;
    VtkMessages &
    operator=(const VtkMessages &) = delete;

    /// VTK's first message since construction on one line, without the
    /// source location and object address; "" if VTK said nothing.
    std::string
    first() const;

    /// @p what, followed by VTK's first message in parentheses if any.
    std::string
    explain(const std::string &what) const;

  private:
    vtkOutputWindow *previous_;
    vtkOutputWindow *window_;
  };
} // namespace solver::io
