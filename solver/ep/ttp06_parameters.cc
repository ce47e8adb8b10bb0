// TTP06 epicardial initial state and the parameter listing.
#include "solver/ep/ttp06_parameters.h"

namespace solver::ep
{
  const std::array<Ttp06VariableInfo, n_ttp06_variables> &
  ttp06_variables()
  {
    // CellML PMR workspace 604, ten_tusscher_model_2006_epi (initial state).
    static const std::array<Ttp06VariableInfo, n_ttp06_variables> variables{{
      {"V", "mV", -85.23},      {"m", "-", 0.00172},
      {"h", "-", 0.7444},       {"j", "-", 0.7045},
      {"d", "-", 3.373e-5},     {"f", "-", 0.7888},
      {"f2", "-", 0.9755},      {"fCass", "-", 0.9953},
      {"s", "-", 0.999998},     {"r", "-", 2.42e-8},
      {"Xr1", "-", 0.00621},    {"Xr2", "-", 0.4712},
      {"Xs", "-", 0.0095},      {"Na_i", "mM", 8.604},
      {"K_i", "mM", 136.89},    {"Ca_i", "mM", 0.000126},
      {"Ca_SR", "mM", 3.64},    {"Ca_ss", "mM", 0.00036},
      {"R_prime", "-", 0.9073},
    }};
    return variables;
  }

  std::vector<std::pair<std::string, double>>
  Ttp06Parameters::entries() const
  {
    return {{"gas_constant", gas_constant},
            {"temperature", temperature},
            {"faraday", faraday},
            {"capacitance", capacitance},
            {"volume_cytosol", volume_cytosol},
            {"volume_sr", volume_sr},
            {"volume_ss", volume_ss},
            {"K_o", K_o},
            {"Na_o", Na_o},
            {"Ca_o", Ca_o},
            {"g_Na", g_Na},
            {"g_K1", g_K1},
            {"g_to", g_to},
            {"g_Kr", g_Kr},
            {"g_Ks", g_Ks},
            {"g_CaL", g_CaL},
            {"g_bNa", g_bNa},
            {"g_bCa", g_bCa},
            {"g_pK", g_pK},
            {"g_pCa", g_pCa},
            {"K_pCa", K_pCa},
            {"p_KNa", p_KNa},
            {"P_NaK", P_NaK},
            {"K_mK", K_mK},
            {"K_mNa", K_mNa},
            {"K_NaCa", K_NaCa},
            {"k_sat", k_sat},
            {"alpha", alpha},
            {"gamma", gamma},
            {"K_mCa", K_mCa},
            {"K_mNai", K_mNai},
            {"V_rel", V_rel},
            {"V_xfer", V_xfer},
            {"V_leak", V_leak},
            {"V_maxup", V_maxup},
            {"K_up", K_up},
            {"k1_prime", k1_prime},
            {"k2_prime", k2_prime},
            {"k3", k3},
            {"k4", k4},
            {"EC", EC},
            {"max_sr", max_sr},
            {"min_sr", min_sr},
            {"Buf_c", Buf_c},
            {"K_bufc", K_bufc},
            {"Buf_sr", Buf_sr},
            {"K_bufsr", K_bufsr},
            {"Buf_ss", Buf_ss},
            {"K_bufss", K_bufss}};
  }
} // namespace solver::ep
