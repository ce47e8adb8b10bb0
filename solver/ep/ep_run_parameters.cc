// Declaration and parsing of subsection "ep run".
#include "solver/ep/ep_run_parameters.h"

#include <cstdlib>

namespace solver::ep
{
  void
  EpRunParameters::declare(dealii::ParameterHandler &prm)
  {
    using namespace dealii::Patterns;
    prm.enter_subsection("ep run");
    prm.declare_entry(
      "duration",
      "0",
      Double(0, 1e6),
      "[ms] simulated time of `heartloop ep`; 0: one heartbeat");
    prm.declare_entry("prepacing beats",
                      "1000",
                      Integer(0, 100000),
                      "[-] beats of the single TTP06 cell at the heartbeat "
                      "period before the run (paper Sec. 4); "
                      "the state is cached");
    prm.declare_entry(
      "frames",
      "true",
      Bool(),
      "write images/potential_NNNN.png and images/calcium_NNNN.png");
    prm.declare_entry("cell cache folder",
                      "",
                      Anything(),
                      "folder of cached prepaced cell states; empty: "
                      "$XDG_CACHE_HOME/heartloop or "
                      "~/.cache/heartloop");
    prm.leave_subsection();
  }

  void
  EpRunParameters::parse(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("ep run");
    duration          = prm.get_double("duration");
    prepacing_beats   = prm.get_integer("prepacing beats");
    frames            = prm.get_bool("frames");
    cell_cache_folder = prm.get("cell cache folder");
    prm.leave_subsection();
    if (cell_cache_folder.empty())
      cell_cache_folder = default_cache_folder();
  }

  std::string
  default_cache_folder()
  {
    const char *xdg  = std::getenv("XDG_CACHE_HOME");
    const char *home = std::getenv("HOME");
    return xdg != nullptr && *xdg != '\0' ? std::string(xdg) + "/heartloop"
           : home != nullptr ? std::string(home) + "/.cache/heartloop"
                             : std::string(".heartloop-cache");
  }
} // namespace solver::ep
