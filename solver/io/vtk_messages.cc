// A vtkOutputWindow that keeps VTK's text instead of printing it, and
// vtkLogger's stderr output switched off (heartloop logs nothing through it).
#include "solver/io/vtk_messages.h"

#include <vtkLogger.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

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

    /// The window VTK wrote to before, restored by the destructor.
    vtkSmartPointer<vtkOutputWindow>  previous;
    vtkSmartPointer<CollectingWindow> window;
  } // namespace

  VtkMessages::VtkMessages()
  {
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    previous = vtkOutputWindow::GetInstance();
    window   = vtkSmartPointer<CollectingWindow>::New();
    vtkOutputWindow::SetInstance(window);
  }

  VtkMessages::~VtkMessages()
  {
    vtkOutputWindow::SetInstance(previous);
    window = nullptr;
  }

  std::string
  VtkMessages::first() const
  {
    // "ERROR: In <file>, line <n>\n<class> (0x...): <message>\n\n".
    std::istringstream lines(window->collected);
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
} // namespace solver::io
