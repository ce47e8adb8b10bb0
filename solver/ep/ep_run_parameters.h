// Subsection "ep run": what `heartloop ep` simulates and writes, besides the
// model entries of subsection "electrophysiology".
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace solver::ep
{
  struct EpRunParameters
  {
    double duration; ///< [ms]; 0: one heartbeat (time/heartbeat period)
    unsigned
         prepacing_beats; ///< single-cell beats before the run (paper: 1000)
    bool frames;          ///< PNG frames of V and Ca_i at every output step
    std::string cell_cache_folder; ///< where prepaced cell states are kept

    static void
    declare(dealii::ParameterHandler &prm);
    void
    parse(dealii::ParameterHandler &prm);
  };

  /// $XDG_CACHE_HOME/heartloop, else ~/.cache/heartloop, else
  /// .heartloop-cache: where cached cells and calibrations go by default.
  std::string
  default_cache_folder();
} // namespace solver::ep
