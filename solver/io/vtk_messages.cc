// A vtkOutputWindow that keeps VTK's text instead of printing it, and
// vtkLogger's stderr output switched off (heartloop logs nothing through it).
#include "solver/io/vtk_messages.h"

#include <vtkLogger.h>
#include <vtkOutputWindow.h>

#include <regex>
#include <sstream>

namespace solver::io
{
  namespace
  {
    class CollectingWindow : public vtkOutputWindow
    {
    public:
      /// What vtkStandardNewMacro would write (the macros end without a
      /// semicolon, which neither -Wpedantic nor clang-format accepts).
      static CollectingWindow *
      New()
      {
        auto *window = new CollectingWindow;
        window->InitializeObjectBase();
        return window;
      }

      void
      DisplayText(const char *text) override
      {
        if (text != nullptr && collected.empty())
          collected = text;
      }

      std::string collected;
    };

  } // namespace

  VtkMessages::VtkMessages()
      : previous_(vtkOutputWindow::GetInstance())
      , window_(CollectingWindow::New())
  {
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    previous_->Register(nullptr);
    vtkOutputWindow::SetInstance(window_);
  }

  VtkMessages::~VtkMessages()
  {
    vtkOutputWindow::SetInstance(previous_);
    previous_->UnRegister(nullptr);
    window_->Delete();
  }

  std::string
  VtkMessages::first() const
  {
    // "ERROR: In <file>, line <n>\n<class> (0x...): <message>\n\n".
    std::istringstream lines(
      static_cast<CollectingWindow *>(window_)->collected);
    for (std::string line; std::getline(lines, line);)
      {
        if (line.empty() || line.rfind("ERROR: In ", 0) == 0 ||
            line.rfind("Warning: In ", 0) == 0)
          continue;
        line =
          std::regex_replace(line, std::regex(" \\(0x[0-9a-fA-F]+\\)"), "");
        return line.size() > 200 ? line.substr(0, 200) + "..." : line;
      }
    return "";
  }

  std::string
  VtkMessages::explain(const std::string &what) const
  {
    const std::string message = first();
    return message.empty() ? what : what + " (" + message + ")";
  }
} // namespace solver::io
