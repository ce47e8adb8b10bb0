// The ten Tusscher-Panfilov 2006 epicardial cell (Am J Physiol; CellML PMR
// workspace 604; paper Sec. 2.2.1; docs/ionic-model.md): state, currents,
// one semi-implicit time step, a single-cell driver. The equations are
// written once, as templates in internal::Ttp06Equations, and shared with
// the vectorized Ttp06Kernel. Plain C++17.
#pragma once

#include "solver/ep/ttp06_parameters.h"

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>

namespace solver::ep
{
  /**
   * The 19 TTP06 state variables, V included, in the order and units of
   * ttp06_variables() (CellML PMR workspace 604). Index with the named indices:
   * `state[Ttp06State::Ca_i]`.
   */
  struct Ttp06State
  {
    /// Named indices; a plain enum because it indexes y.
    enum Index : std::size_t
    {
      V,       ///< transmembrane potential [mV]
      m,       ///< I_Na activation [-]
      h,       ///< I_Na fast inactivation [-]
      j,       ///< I_Na slow inactivation [-]
      d,       ///< I_CaL activation [-]
      f,       ///< I_CaL slow voltage inactivation [-]
      f2,      ///< I_CaL fast voltage inactivation [-]
      fCass,   ///< I_CaL Ca_ss-dependent inactivation [-]
      s,       ///< I_to inactivation [-]
      r,       ///< I_to activation [-]
      Xr1,     ///< I_Kr activation [-]
      Xr2,     ///< I_Kr inactivation [-]
      Xs,      ///< I_Ks activation [-]
      Na_i,    ///< intracellular sodium [mM]
      K_i,     ///< intracellular potassium [mM]
      Ca_i,    ///< free cytoplasmic calcium [mM]
      Ca_SR,   ///< free sarcoplasmic-reticulum calcium [mM]
      Ca_ss,   ///< free subspace calcium [mM]
      R_prime, ///< R', fraction of non-refractory RyR channels [-]
    };

    std::array<double, n_ttp06_variables> y;

    /// The standard epicardial initial state (CellML PMR workspace 604).
    static Ttp06State
    initial();

    double
    operator[](const Index i) const
    {
      return y[i];
    }

    double &
    operator[](const Index i)
    {
      return y[i];
    }
  };

  /// The twelve membrane currents [pA/pF] (ten Tusscher & Panfilov 2006).
  template <typename Number = double>
  struct Ttp06Currents
  {
    Number I_Na, I_K1, I_to, I_Kr, I_Ks, I_CaL, I_NaCa, I_NaK, I_pCa, I_pK,
      I_bCa, I_bNa;

    /// I_ion, the sum of the twelve currents (the stimulus excluded).
    Number
    total() const
    {
      return I_K1 + I_to + I_Kr + I_Ks + I_CaL + I_NaK + I_Na + I_bNa + I_NaCa +
             I_bCa + I_pK + I_pCa;
    }
  };

  namespace internal
  {
    /**
     * Combinations of Ttp06Parameters that the equations use, computed once
     * (in ttp06_cell.cc, so that the reference and the kernel see the same
     * rounded values).
     */
    struct Ttp06Coefficients
    {
      explicit Ttp06Coefficients(const Ttp06Parameters &constants);

      Ttp06Parameters parameters;
      double          RT_F;        ///< RT/F [mV]
      double          F_RT;        ///< F/(RT) [1/mV]
      double          sqrt_K_o;    ///< sqrt(K_o/5.4), I_K1 and I_Kr [-]
      double          CaL_factor;  ///< 2 F g_CaL
      double          NaCa_factor; ///< K_NaCa/((K_mNai^3+Na_o^3)(K_mCa+Ca_o))
      double          NaCa_Na_o3;  ///< alpha Na_o^3 [mM^3]
      double          NaK_factor;  ///< P_NaK K_o/(K_o+K_mK) [pA/pF]
      double          Cm_VcF;      ///< C_m/(V_c F) [mM/ms per pA/pF]
      double          Cm_2VcF;     ///< C_m/(2 V_c F)
      double          Cm_2VssF;    ///< C_m/(2 V_ss F)
      double          Vsr_Vc;      ///< V_sr/V_c [-]
      double          Vsr_Vss;     ///< V_sr/V_ss [-]
      double          Vc_Vss;      ///< V_c/V_ss [-]
    };

    /**
     * The TTP06 equations on one cell, templated on the number type. The
     * second parameter only separates instantiations: the kernel, compiled
     * with other flags, instantiates it with a type of its own so that the
     * linker never mixes the two.
     */
    template <typename Number, typename Variant = void>
    struct Ttp06Equations
    {
      using State = std::array<Number, n_ttp06_variables>;

      /// Factors of the currents that depend on V only.
      struct VoltageTerms
      {
        Number exp_CaL;           ///< e^{x}, x = 2(V-15)F/RT
        Number bernoulli;         ///< x/(e^x-1)
        Number exp_gamma;         ///< e^{gamma VF/RT}
        Number exp_gamma1;        ///< e^{(gamma-1)VF/RT}
        Number NaK_rectification; ///< 1/(1+0.1245e^{-0.1u}+0.0353e^{-u})
        Number pK_rectification;  ///< 1/(1+e^{(25-V)/5.98})
      };

      /**
       * x/(e^x-1) given e^x. The I_CaL GHK factor (V-15)/(e^{2(V-15)F/RT}-1)
       * has a removable singularity at V = 15 mV; within |x| < 0.05
       * (|V-15| < 0.67 mV) the Taylor series
       * 1 - x/2 + x^2/12 - x^4/720 + x^6/30240 (truncation < 4e-17) replaces
       * the quotient, whose cancellation error outside is < 3e-15.
       */
      static Number
      bernoulli(const Number x, const Number exp_x)
      {
        using std::abs;
        const Number x2 = x * x;
        const Number series =
          1. - 0.5 * x +
          x2 * (1. / 12. + x2 * (-1. / 720. + x2 * (1. / 30240.)));
        return abs(x) < 0.05 ? series : x / (exp_x - 1.);
      }

      static VoltageTerms
      voltage_terms(const Ttp06Coefficients &c, const Number v)
      {
        using std::exp;
        VoltageTerms t;
        const Number u = v * c.F_RT;
        const Number x = 2. * (v - 15.) * c.F_RT;
        t.exp_CaL      = exp(x);
        t.bernoulli    = bernoulli(x, t.exp_CaL);
        t.exp_gamma    = exp(c.parameters.gamma * u);
        t.exp_gamma1   = exp((c.parameters.gamma - 1.) * u);
        t.NaK_rectification =
          1. / (1. + 0.1245 * exp(-0.1 * u) + 0.0353 * exp(-u));
        t.pK_rectification = 1. / (1. + exp((25. - v) / 5.98));
        return t;
      }

      /// The currents at (V, w), ten Tusscher & Panfilov 2006; V = y[V].
      static Ttp06Currents<Number>
      currents(const Ttp06Coefficients &c,
               const State             &y,
               const VoltageTerms      &t)
      {
        using std::exp;
        using std::log;
        const Ttp06Parameters &p = c.parameters;
        const Number           v = y[Ttp06State::V];
        const Number E_Na        = c.RT_F * log(p.Na_o / y[Ttp06State::Na_i]);
        const Number E_K         = c.RT_F * log(p.K_o / y[Ttp06State::K_i]);
        const Number E_Ks =
          c.RT_F * log((p.K_o + p.p_KNa * p.Na_o) /
                       (y[Ttp06State::K_i] + p.p_KNa * y[Ttp06State::Na_i]));
        const Number E_Ca = 0.5 * c.RT_F * log(p.Ca_o / y[Ttp06State::Ca_i]);

        const Number v_K      = v - E_K;
        const Number alpha_K1 = 0.1 / (1. + exp(0.06 * (v_K - 200.)));
        const Number beta_K1 =
          (3. * exp(0.0002 * (v_K + 100.)) + exp(0.1 * (v_K - 10.))) /
          (1. + exp(-0.5 * v_K));
        const Number x_K1 = alpha_K1 / (alpha_K1 + beta_K1);

        const Number m_gate = y[Ttp06State::m];
        const Number Na_i3 =
          y[Ttp06State::Na_i] * y[Ttp06State::Na_i] * y[Ttp06State::Na_i];

        Ttp06Currents<Number> I;
        I.I_Na = p.g_Na * m_gate * m_gate * m_gate * y[Ttp06State::h] *
                 y[Ttp06State::j] * (v - E_Na);
        I.I_K1 = p.g_K1 * c.sqrt_K_o * x_K1 * v_K;
        I.I_to = p.g_to * y[Ttp06State::r] * y[Ttp06State::s] * v_K;
        I.I_Kr =
          p.g_Kr * c.sqrt_K_o * y[Ttp06State::Xr1] * y[Ttp06State::Xr2] * v_K;
        I.I_Ks  = p.g_Ks * y[Ttp06State::Xs] * y[Ttp06State::Xs] * (v - E_Ks);
        I.I_CaL = c.CaL_factor * y[Ttp06State::d] * y[Ttp06State::f] *
                  y[Ttp06State::f2] * y[Ttp06State::fCass] *
                  (0.25 * y[Ttp06State::Ca_ss] * t.exp_CaL - p.Ca_o) *
                  t.bernoulli;
        I.I_NaCa = c.NaCa_factor *
                   (t.exp_gamma * Na_i3 * p.Ca_o -
                    t.exp_gamma1 * c.NaCa_Na_o3 * y[Ttp06State::Ca_i]) /
                   (1. + p.k_sat * t.exp_gamma1);
        I.I_NaK = c.NaK_factor * y[Ttp06State::Na_i] /
                  (y[Ttp06State::Na_i] + p.K_mNa) * t.NaK_rectification;
        I.I_pCa =
          p.g_pCa * y[Ttp06State::Ca_i] / (y[Ttp06State::Ca_i] + p.K_pCa);
        I.I_pK  = p.g_pK * t.pK_rectification * v_K;
        I.I_bCa = p.g_bCa * (v - E_Ca);
        I.I_bNa = p.g_bNa * (v - E_Na);
        return I;
      }

      /**
       * Rush-Larsen update (docs/ionic-model.md) over a step of @p x = dt/tau:
       * y_inf + (y - y_inf) e^{-x}, evaluated as y e^{-x} + y_inf (1 - e^{-x})
       * with 1 - e^{-x} = -expm1(-x). Both terms are >= 0, so the result has
       * the relative accuracy of exp/expm1 even when y_inf >> y^{n+1} (j and
       * h recovering), where the textbook form loses digits.
       */
      static Number
      rush_larsen(const Number y, const Number y_inf, const Number x)
      {
        using std::exp;
        using std::expm1;
        return y * exp(-x) - y_inf * expm1(-x);
      }

      /**
       * One step of the semi-implicit splitting used by the monodomain IMEX
       * scheme, with V = y[V] = V^n frozen: the gates by Rush-Larsen, R' by
       * the exponential form, the concentrations by forward Euler with the
       * currents at (V^n, w^n) (ten Tusscher & Panfilov 2006;
       * docs/ionic-model.md). V is not changed. @p I_stim [pA/pF] enters
       * dK_i/dt as in CellML.
       * @return I_ion(V^n, w^{n+1}) [pA/pF].
       */
      static Number
      advance(const Ttp06Coefficients &c,
              State                   &y,
              const double             dt,
              const Number             I_stim)
      {
        using std::exp;
        using std::sqrt;
        using S                  = Ttp06State;
        const Ttp06Parameters &p = c.parameters;
        const Number           v = y[S::V];

        // Concentrations and R' from the currents at (V^n, w^n).
        const VoltageTerms          t = voltage_terms(c, v);
        const Ttp06Currents<Number> I = currents(c, y, t);

        const Number Ca_i  = y[S::Ca_i];
        const Number Ca_SR = y[S::Ca_SR];
        const Number Ca_ss = y[S::Ca_ss];
        const Number EC_SR = p.EC / Ca_SR;
        const Number k_casr =
          p.max_sr - (p.max_sr - p.min_sr) / (1. + EC_SR * EC_SR);
        const Number k1     = p.k1_prime / k_casr;
        const Number k2     = p.k2_prime * k_casr;
        const Number Ca_ss2 = Ca_ss * Ca_ss;
        const Number O     = k1 * Ca_ss2 * y[S::R_prime] / (p.k3 + k1 * Ca_ss2);
        const Number i_rel = p.V_rel * O * (Ca_SR - Ca_ss);
        const Number K_up_i = p.K_up / Ca_i;
        const Number i_up   = p.V_maxup / (1. + K_up_i * K_up_i);
        const Number i_leak = p.V_leak * (Ca_SR - Ca_i);
        const Number i_xfer = p.V_xfer * (Ca_ss - Ca_i);

        const Number Ca_i_b = Ca_i + p.K_bufc;
        const Number beta_i =
          1. / (1. + p.Buf_c * p.K_bufc / (Ca_i_b * Ca_i_b));
        const Number Ca_SR_b = Ca_SR + p.K_bufsr;
        const Number beta_sr =
          1. / (1. + p.Buf_sr * p.K_bufsr / (Ca_SR_b * Ca_SR_b));
        const Number Ca_ss_b = Ca_ss + p.K_bufss;
        const Number beta_ss =
          1. / (1. + p.Buf_ss * p.K_bufss / (Ca_ss_b * Ca_ss_b));

        const Number dCa_i =
          beta_i * (-(I.I_bCa + I.I_pCa - 2. * I.I_NaCa) * c.Cm_2VcF +
                    (i_leak - i_up) * c.Vsr_Vc + i_xfer);
        const Number dCa_SR = beta_sr * (i_up - i_rel - i_leak);
        const Number dCa_ss = beta_ss * (-I.I_CaL * c.Cm_2VssF +
                                         i_rel * c.Vsr_Vss - i_xfer * c.Vc_Vss);
        const Number dNa_i =
          -(I.I_Na + I.I_bNa + 3. * I.I_NaK + 3. * I.I_NaCa) * c.Cm_VcF;
        const Number dK_i = -(I.I_K1 + I.I_to + I.I_Kr + I.I_Ks + I.I_pK +
                              I_stim - 2. * I.I_NaK) *
                            c.Cm_VcF;

        // R' relaxes to k4/(k2 Ca_ss + k4) at the rate k2 Ca_ss + k4.
        const Number R_rate = k2 * Ca_ss + p.k4;
        const Number R_new =
          rush_larsen(y[S::R_prime], p.k4 / R_rate, dt * R_rate);

        // Gates, ten Tusscher & Panfilov 2006 (epicardial s).
        const Number m_inf_root = 1. + exp((-56.86 - v) / 9.03);
        const Number m_inf      = 1. / (m_inf_root * m_inf_root);
        const Number alpha_m    = 1. / (1. + exp((-60. - v) / 5.));
        const Number beta_m =
          0.1 / (1. + exp((v + 35.) / 5.)) + 0.1 / (1. + exp((v - 50.) / 200.));
        const Number tau_m = alpha_m * beta_m;

        const Number h_inf_root = 1. + exp((v + 71.55) / 7.43);
        const Number h_inf      = 1. / (h_inf_root * h_inf_root);
        const bool   low        = v < -40.;
        const Number alpha_h    = low ? 0.057 * exp(-(v + 80.) / 6.8) : 0.;
        const Number beta_h =
          low ? 2.7 * exp(0.079 * v) + 3.1e5 * exp(0.3485 * v)
              : 0.77 / (0.13 * (1. + exp(-(v + 10.66) / 11.1)));
        const Number alpha_j =
          low ? (-25428. * exp(0.2444 * v) - 6.948e-6 * exp(-0.04391 * v)) *
                  (v + 37.78) / (1. + exp(0.311 * (v + 79.23)))
              : 0.;
        const Number beta_j =
          low ? 0.02424 * exp(-0.01052 * v) / (1. + exp(-0.1378 * (v + 40.14)))
              : 0.6 * exp(0.057 * v) / (1. + exp(-0.1 * (v + 32.)));

        const Number d_inf   = 1. / (1. + exp((-8. - v) / 7.5));
        const Number alpha_d = 1.4 / (1. + exp((-35. - v) / 13.)) + 0.25;
        const Number beta_d  = 1.4 / (1. + exp((v + 5.) / 5.));
        const Number gamma_d = 1. / (1. + exp((50. - v) / 20.));
        const Number tau_d   = alpha_d * beta_d + gamma_d;

        const Number f_inf = 1. / (1. + exp((v + 20.) / 7.));
        const Number tau_f = 1102.5 * exp(-(v + 27.) * (v + 27.) / 225.) +
                             200. / (1. + exp((13. - v) / 10.)) +
                             180. / (1. + exp((v + 30.) / 10.)) + 20.;

        const Number f2_inf = 0.67 / (1. + exp((v + 35.) / 7.)) + 0.33;
        const Number tau_f2 = 562. * exp(-(v + 27.) * (v + 27.) / 240.) +
                              31. / (1. + exp((25. - v) / 10.)) +
                              80. / (1. + exp((v + 30.) / 10.));

        const Number Ca_ss_ratio = Ca_ss / 0.05;
        const Number fCass_den   = 1. + Ca_ss_ratio * Ca_ss_ratio;
        const Number fCass_inf   = 0.6 / fCass_den + 0.4;
        const Number tau_fCass   = 80. / fCass_den + 2.;

        const Number r_inf = 1. / (1. + exp((20. - v) / 6.));
        const Number tau_r = 9.5 * exp(-(v + 40.) * (v + 40.) / 1800.) + 0.8;

        const Number s_inf = 1. / (1. + exp((v + 20.) / 5.));
        const Number tau_s = 85. * exp(-(v + 45.) * (v + 45.) / 320.) +
                             5. / (1. + exp((v - 20.) / 5.)) + 3.;

        const Number Xr1_inf = 1. / (1. + exp((-26. - v) / 7.));
        const Number tau_Xr1 = 450. / (1. + exp((-45. - v) / 10.)) *
                               (6. / (1. + exp((v + 30.) / 11.5)));

        const Number Xr2_inf = 1. / (1. + exp((v + 88.) / 24.));
        const Number tau_Xr2 = 3. / (1. + exp((-60. - v) / 20.)) *
                               (1.12 / (1. + exp((v - 60.) / 20.)));

        const Number Xs_inf = 1. / (1. + exp((-5. - v) / 14.));
        const Number tau_Xs = 1400. / sqrt(1. + exp((5. - v) / 6.)) *
                                (1. / (1. + exp((v - 35.) / 15.))) +
                              80.;

        y[S::m]     = rush_larsen(y[S::m], m_inf, dt / tau_m);
        y[S::h]     = rush_larsen(y[S::h], h_inf, dt * (alpha_h + beta_h));
        y[S::j]     = rush_larsen(y[S::j], h_inf, dt * (alpha_j + beta_j));
        y[S::d]     = rush_larsen(y[S::d], d_inf, dt / tau_d);
        y[S::f]     = rush_larsen(y[S::f], f_inf, dt / tau_f);
        y[S::f2]    = rush_larsen(y[S::f2], f2_inf, dt / tau_f2);
        y[S::fCass] = rush_larsen(y[S::fCass], fCass_inf, dt / tau_fCass);
        y[S::s]     = rush_larsen(y[S::s], s_inf, dt / tau_s);
        y[S::r]     = rush_larsen(y[S::r], r_inf, dt / tau_r);
        y[S::Xr1]   = rush_larsen(y[S::Xr1], Xr1_inf, dt / tau_Xr1);
        y[S::Xr2]   = rush_larsen(y[S::Xr2], Xr2_inf, dt / tau_Xr2);
        y[S::Xs]    = rush_larsen(y[S::Xs], Xs_inf, dt / tau_Xs);

        y[S::Na_i] += dt * dNa_i;
        y[S::K_i] += dt * dK_i;
        y[S::Ca_i] += dt * dCa_i;
        y[S::Ca_SR] += dt * dCa_SR;
        y[S::Ca_ss] += dt * dCa_ss;
        y[S::R_prime] = R_new;

        return currents(c, y, t).total();
      }
    };
  } // namespace internal

  /**
   * The TTP06 epicardial cell (ten Tusscher & Panfilov 2006, Am J Physiol;
   * equations as in CellML PMR workspace 604), scalar reference
   * implementation.
   */
  class Ttp06Cell
  {
  public:
    explicit Ttp06Cell(const Ttp06Parameters &parameters = Ttp06Parameters());

    const Ttp06Parameters &
    parameters() const
    {
      return coefficients_.parameters;
    }

    /// The twelve currents at (V, w) = @p state [pA/pF] (ten Tusscher &
    /// Panfilov 2006).
    Ttp06Currents<double>
    currents(const Ttp06State &state) const;

    /**
     * One step of length @p dt [ms] of the ionic variables w with V = V^n =
     * state[V] frozen (V itself is not changed): gates and R' by Rush-Larsen,
     * concentrations by forward Euler with the currents at (V^n, w^n).
     * @param[in] I_stim stimulus current [pA/pF], enters dK_i/dt (CellML).
     * @return I_ion(V^n, w^{n+1}) [pA/pF = mV/ms for C_m = 1 uF/cm^2], the
     *   reaction term of the monodomain IMEX step.
     */
    double
    advance(Ttp06State &state, double dt, double I_stim = 0.) const;

  private:
    internal::Ttp06Coefficients coefficients_;
  };

  /// Single-cell pacing protocol (stimulus of CellML PMR workspace 604).
  struct Ttp06Protocol
  {
    double       dt                 = 0.05; ///< time step [ms]
    double       period             = 800.; ///< basic cycle length [ms]
    unsigned int n_beats            = 1000; ///< number of beats
    double       stimulus_amplitude = -52.; ///< I_stim [pA/pF]
    double       stimulus_duration  = 1.;   ///< from each beat's start [ms]
  };

  /// Action-potential and calcium biomarkers of one beat.
  struct Ttp06BeatBiomarkers
  {
    double resting_potential;     ///< V at the stimulus onset [mV]
    double peak_potential;        ///< max V [mV]
    double max_upstroke_velocity; ///< max dV/dt [mV/ms]
    double activation_time;       ///< time of max dV/dt in the beat [ms]
    double apd90;                 ///< from max dV/dt to 90% repolarization [ms]
    double diastolic_Ca_i;        ///< Ca_i at the stimulus onset [mM]
    double peak_Ca_i;             ///< max Ca_i [mM]
  };

  /// The state after the last beat and that beat's biomarkers.
  struct Ttp06SingleCellResult
  {
    Ttp06State          final_state;
    Ttp06BeatBiomarkers last_beat;
  };

  /**
   * Paces one cell: each step calls Ttp06Cell::advance() and then moves V by
   * forward Euler, V^{n+1} = V^n - dt (I_ion(V^n, w^{n+1}) + I_stim), with
   * I_stim = stimulus_amplitude during the first stimulus_duration ms of
   * every beat.
   * @param[in] observer called after every step with (t [ms], state), if set.
   */
  Ttp06SingleCellResult
  simulate_single_cell(
    const Ttp06Cell                                       &cell,
    const Ttp06Protocol                                   &protocol,
    const Ttp06State                                      &initial_state,
    const std::function<void(double, const Ttp06State &)> &observer = {});
} // namespace solver::ep
