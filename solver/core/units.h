// Unit conversions shared by the modules: the 3D model works in SI (Pa, m,
// s), the circulation and the reports in mmHg and mL.
//
// Naming: `<unit a>_per_<unit b>` is the number of units a in one unit b, so
// that a quantity x in unit b is `<unit a>_per_<unit b> * x` in unit a, and a
// quantity y in unit a is `y / <unit a>_per_<unit b>` in unit b. Units are
// spelled out in the singular (metre, litre, second, molar, pascal; mmhg for
// the millimetre of mercury). Both directions of a pair are defined, each as
// its own decimal literal (1e-3, not 1 / 1e3), so that an expression written
// with a literal keeps its exact value when the literal gets a name.
#pragma once

namespace solver::core
{
  /// The conventional millimetre of mercury (13.5951 g/cm^3 x g_n x 1 mm),
  /// not the torr (101325 / 760 Pa).
  constexpr double pascal_per_mmhg = 133.322387415;

  /// @name Pressure and stress
  /// @{
  constexpr double kilopascal_per_pascal = 1e-3;
  constexpr double pascal_per_kilopascal = 1e3;
  /// @}

  /// @name Length
  /// @{
  constexpr double millimetre_per_metre = 1e3;
  constexpr double metre_per_millimetre = 1e-3;
  /// @}

  /// @name Area
  /// @{
  constexpr double square_centimetre_per_square_metre = 1e4;
  /// @}

  /// @name Volume
  /// @{
  constexpr double millilitre_per_cubic_metre = 1e6;
  constexpr double cubic_metre_per_millilitre = 1e-6;
  /// @}

  /// @name Time
  /// @{
  constexpr double millisecond_per_second = 1e3;
  constexpr double second_per_millisecond = 1e-3;
  /// @}

  /// @name Concentration
  /// @{
  constexpr double micromolar_per_millimolar = 1e3;
  constexpr double millimolar_per_micromolar = 1e-3;
  /// @}
} // namespace solver::core
