// Heart valves as non-ideal diodes (Regazzoni et al. 2022, J Comput Phys;
// paper Sec. 2.2.4; docs/circulation.md).
#pragma once

namespace solver::circulation
{
  /// How the valve resistance switches between R_min and R_max.
  enum class ValveLaw
  {
    /// R = R_min when p_upstream > p_downstream, R_max otherwise.
    sharp,
    /// Log-space blend of R_min and R_max through a smoothed Heaviside.
    smooth
  };

  struct ValveParameters
  {
    ValveLaw law;
    double   minimum_resistance; ///< R_min, open valve [mmHg s/mL]
    double   maximum_resistance; ///< R_max, closed valve [mmHg s/mL]
    double smoothing_steepness;  ///< k of H(x) = 1/2 + atan(k pi x)/pi [1/mmHg]
  };

  /**
   * Non-ideal diode \f$ Q = (p_1 - p_2)/R(p_1, p_2) \f$ with, for the sharp
   * law, \f$ R = R_{min} \f$ if \f$ p_1 > p_2 \f$ and \f$ R_{max} \f$
   * otherwise; for the smooth law
   * \f$ \log_{10} R = \log_{10} R_{min} + (\log_{10} R_{max} -
   * \log_{10} R_{min})\,H(p_2 - p_1) \f$,
   * \f$ H(x) = \tfrac12 + \arctan(k\pi x)/\pi \f$.
   */
  class Valve
  {
  public:
    explicit Valve(const ValveParameters &parameters);

    /// Resistance [mmHg s/mL] for upstream pressure @p p_upstream and
    /// downstream pressure @p p_downstream [mmHg].
    double
    resistance(double p_upstream, double p_downstream) const;

    /// Forward flow [mL/s] from upstream to downstream.
    double
    flow(double p_upstream, double p_downstream) const;

  private:
    ValveParameters parameters_;
    double          log_minimum_resistance_;
    double          log_resistance_range_;
  };
} // namespace solver::circulation
