// A 0D emulator of a ventricle built from the pressure-volume samples of
// 3D-0D heartbeats (Regazzoni & Quarteroni 2021, Comput Biol Med;
// docs/coupling.md): it stands in for the 3D ventricle while the circulation
// runs to its limit cycle (paper Sec. 3.3, the 3D-0D-3D procedure).
#pragma once

#include "solver/circulation/ventricle_model.h"

#include <vector>

namespace solver::circulation
{
  /// One sample of a ventricle: time [s], volume [mL], pressure [mmHg].
  struct PressureVolumeSample
  {
    double time, volume, pressure;
  };

  /**
   * p = P(V, t) = (1 - phi(t)) EDPV(V) + phi(t) ESPV(V), with
   * - EDPV(V) = A_n ((V - V_0) / (V_30 - V_0))^B_n, the Klotz curve
   *   (A_n = 28.2 mmHg, B_n = 2.79; 0 below V_0);
   * - ESPV(V) = E_ES (V - V_0^ES), the end-systolic line;
   * - phi(t) the activation, periodic with the heartbeat period, tabulated
   *   on 1001 points of [0, T_hb] and interpolated linearly.
   *
   * fit() builds it from samples: V_0 and V_30 by linear least squares on
   * the end-diastolic points (V = V_0 (1 - x) + V_30 x with
   * x = (p / A_n)^(1 / B_n): the Klotz curve solved for V, so the fit is
   * linear; a residual in volume, not in pressure); the end-systolic points
   * are, per beat and per E_base in linspace(2, 3, 10) mmHg/mL, the sample
   * that maximizes p / E_base - V, and the line through them is a least
   * squares fit; if E_ES falls outside (0, 10] mmHg/mL or V_0^ES above
   * the end-systolic volumes, V_0^ES = 0 and E_ES = max p / V over the
   * samples (the source's fallback fixes V_0^ES = V_0 of the EDPV; the 3D
   * ventricle ejects below its unloaded volume, which makes that slope
   * negative); phi(t) = (p - EDPV(V)) / (ESPV(V) -
   * EDPV(V)) on the last beat, clamped to [0, 1].
   */
  class VentricleEmulator : public VentricleModel
  {
  public:
    static constexpr double klotz_an = 28.2; ///< A_n [mmHg]
    static constexpr double klotz_bn = 2.79; ///< B_n [-]

    struct Options
    {
      /// End-diastolic points: the samples with t mod T_hb in this
      /// fraction of the beat at its end, [(1 - f) T_hb, T_hb].
      double end_diastolic_fraction = 1.0 / 8;
      /// Further end-diastolic points (a simulated quasi-static inflation),
      /// used by the EDPV fit only.
      std::vector<PressureVolumeSample> inflation;
    };

    /// The curves directly (tests, an emulator from a file).
    VentricleEmulator(double              v0,
                      double              v30,
                      double              end_systolic_elastance,
                      double              end_systolic_v0,
                      std::vector<double> activation,
                      double              heartbeat_period);

    /**
     * Fits the emulator to @p samples of one or more whole beats, t = 0 at
     * the start of the first (any offset a multiple of T_hb).
     * @throws std::invalid_argument if fewer than two distinct end-diastolic
     *   points or fewer than one beat are given, or if the volumes of the
     *   end-diastolic points do not grow with their pressures.
     */
    static VentricleEmulator
    fit(const std::vector<PressureVolumeSample> &samples,
        double                                   heartbeat_period,
        const Options                           &options);

    double
    pressure(double t, double volume) const override;

    double
    end_diastolic_pressure(double volume) const; ///< EDPV(V) [mmHg]
    double
    end_systolic_pressure(double volume) const; ///< ESPV(V) [mmHg]
    double
    activation(double t) const; ///< phi(t) [-]

    double
    v0() const
    {
      return v0_;
    }
    double
    v30() const
    {
      return v30_;
    }
    double
    end_systolic_elastance() const
    {
      return e_es_;
    }
    double
    end_systolic_v0() const
    {
      return v0_es_;
    }

  private:
    double              v0_, v30_, e_es_, v0_es_;
    std::vector<double> activation_; ///< on 1001 points of [0, T_hb]
    double              period_;
  };
} // namespace solver::circulation
