// Time-varying elastance of a heart chamber with cosine activation
// (Regazzoni et al. 2022, J Comput Phys; paper Sec. 2.2.4;
// docs/circulation.md).
#pragma once

namespace solver::circulation
{
  /// Parameters of one time-varying-elastance chamber. Times are fractions of
  /// the heartbeat period, as in the paper's Table A.2.
  struct ChamberParameters
  {
    double active_elastance;     ///< E_A, amplitude above baseline [mmHg/mL]
    double passive_elastance;    ///< E_B, baseline [mmHg/mL]
    double contraction_onset;    ///< t_C [fraction of T_hb]
    double contraction_duration; ///< T_C [fraction of T_hb]
    double relaxation_duration;  ///< T_R [fraction of T_hb]
    double resting_volume;       ///< V_0 [mL]
  };

  /**
   * Chamber law \f$ p(t,V) = E(t)\,(V - V_0) \f$ with
   * \f$ E(t) = E_A\,e(t) + E_B \f$ and the periodic cosine activation
   * \f[
   *  e(t) = \tfrac12\bigl[1-\cos(\pi\,s_C/T_C)\bigr]\,[0\le s_C<T_C]
   *       + \tfrac12\bigl[1+\cos(\pi\,s_R/T_R)\bigr]\,[0\le s_R<T_R],
   * \f]
   * \f$ s_C = \mathrm{mod}(t-t_C, T_{hb}) \f$,
   * \f$ s_R = \mathrm{mod}(s_C-T_C, T_{hb}) \f$, clipped to [0, 1].
   * The modulo lets relaxation wrap past the end of the beat.
   */
  class ChamberElastance
  {
  public:
    /// @param[in] heartbeat_period T_hb [s].
    ChamberElastance(const ChamberParameters &parameters,
                     double                   heartbeat_period);

    /// Activation e(t) in [0, 1] at time @p t [s].
    double
    activation(double t) const;

    /// Elastance E(t) [mmHg/mL].
    double
    elastance(double t) const;

    /// Pressure p(t, V) [mmHg] at volume @p volume [mL].
    double
    pressure(double t, double volume) const;

    /// Resting volume V_0 [mL].
    double
    resting_volume() const
    {
      return parameters_.resting_volume;
    }

  private:
    ChamberParameters parameters_;
    double            period_;
    double            contraction_onset_;    // [s]
    double            contraction_duration_; // [s]
    double            relaxation_duration_;  // [s]
  };
} // namespace solver::circulation
