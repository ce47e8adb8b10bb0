// Constants and standard initial state of the ten Tusscher-Panfilov 2006
// (TTP06) epicardial cell (Am J Physiol 2006; CellML PMR workspace 604).
// Plain C++17.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace solver::ep
{
  /// Number of state variables, V included.
  constexpr std::size_t n_ttp06_variables = 19;

  /// Name, unit and standard epicardial initial value of one state variable.
  struct Ttp06VariableInfo
  {
    const char *name;
    const char *unit;
    double      initial_value;
  };

  /**
   * The 19 variables in the order of Ttp06State::Index (V, the gates m, h,
   * j, d, f, f2, fCass, s, r, Xr1, Xr2, Xs, then Na_i, K_i, Ca_i, Ca_SR,
   * Ca_ss, R'), with the standard epicardial
   * initial state of CellML (PMR workspace 604).
   */
  const std::array<Ttp06VariableInfo, n_ttp06_variables> &
  ttp06_variables();

  /**
   * Constants of the TTP06 model, epicardial defaults (ten Tusscher &
   * Panfilov 2006, Table 1; CellML PMR workspace 604). Units as in the
   * authors' code and CellML: time ms, V mV, concentrations mM, currents
   * pA/pF, capacitance uF, volumes uL (so that C_m/(V_c F) converts pA/pF
   * into mM/ms).
   */
  struct Ttp06Parameters
  {
    // Physical constants and cell geometry.
    double gas_constant   = 8314.472;   ///< R [mJ/(mol K)]
    double temperature    = 310.0;      ///< T [K]
    double faraday        = 96485.3415; ///< F [C/mol]
    double capacitance    = 0.185;      ///< C_m [uF]
    double volume_cytosol = 0.016404;   ///< V_c [uL]
    double volume_sr      = 0.001094;   ///< V_sr [uL]
    double volume_ss      = 0.00005468; ///< V_ss [uL]

    // External concentrations.
    double K_o  = 5.4;   ///< [mM]
    double Na_o = 140.0; ///< [mM]
    double Ca_o = 2.0;   ///< [mM]

    // Conductances (epicardium: g_to = 0.294, g_Ks = 0.392).
    double g_Na  = 14.838;  ///< [nS/pF]
    double g_K1  = 5.405;   ///< [nS/pF]
    double g_to  = 0.294;   ///< [nS/pF]
    double g_Kr  = 0.153;   ///< [nS/pF]
    double g_Ks  = 0.392;   ///< [nS/pF]
    double g_CaL = 3.98e-5; ///< [cm/(ms uF)]
    double g_bNa = 2.9e-4;  ///< [nS/pF]
    double g_bCa = 5.92e-4; ///< [nS/pF]
    double g_pK  = 0.0146;  ///< [nS/pF]
    double g_pCa = 0.1238;  ///< [pA/pF]
    double K_pCa = 5e-4;    ///< [mM]
    double p_KNa = 0.03;    ///< relative Na permeability of I_Ks [-]

    // Na/K pump.
    double P_NaK = 2.724; ///< [pA/pF]
    double K_mK  = 1.0;   ///< [mM]
    double K_mNa = 40.0;  ///< [mM]

    // Na/Ca exchanger.
    double K_NaCa = 1000.0; ///< [pA/pF]
    double k_sat  = 0.1;    ///< [-]
    double alpha  = 2.5;    ///< [-]
    double gamma  = 0.35;   ///< [-]
    double K_mCa  = 1.38;   ///< [mM]
    double K_mNai = 87.5;   ///< [mM]

    // Calcium handling.
    double V_rel    = 0.102;    ///< [1/ms]
    double V_xfer   = 0.0038;   ///< [1/ms]
    double V_leak   = 3.6e-4;   ///< [1/ms]
    double V_maxup  = 0.006375; ///< [mM/ms]
    double K_up     = 2.5e-4;   ///< [mM]
    double k1_prime = 0.15;     ///< k1' [1/(mM^2 ms)]
    double k2_prime = 0.045;    ///< k2' [1/(mM ms)]
    double k3       = 0.06;     ///< [1/ms]
    double k4       = 0.005;    ///< [1/ms]
    double EC       = 1.5;      ///< [mM]
    double max_sr   = 2.5;      ///< [-]
    double min_sr   = 1.0;      ///< [-]

    // Buffers.
    double Buf_c   = 0.2;    ///< [mM]
    double K_bufc  = 0.001;  ///< [mM]
    double Buf_sr  = 10.0;   ///< [mM]
    double K_bufsr = 0.3;    ///< [mM]
    double Buf_ss  = 0.4;    ///< [mM]
    double K_bufss = 2.5e-4; ///< [mM]

    /// All constants as (name, value) pairs, in declaration order: for
    /// hashing the single-cell cache key and for writing it.
    std::vector<std::pair<std::string, double>>
    entries() const;
  };
} // namespace solver::ep
