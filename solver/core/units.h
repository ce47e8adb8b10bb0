// Unit conversions shared by the modules: the 3D model works in SI (Pa, m,
// s), the circulation and the reports in mmHg and mL.
#pragma once

namespace solver::core
{
  /// The conventional millimetre of mercury (13.5951 g/cm^3 x g_n x 1 mm),
  /// not the torr (101325 / 760 Pa).
  constexpr double pascal_per_mmhg = 133.322387415;
} // namespace solver::core
