// Pressure-volume biomarkers of one heartbeat of one chamber: EDV, ESV, SV,
// EF and peak pressure (the quantities of the paper's Table 1).
#pragma once

#include <vector>

namespace solver::analysis
{
  struct VentricleBiomarkers
  {
    double end_diastolic_volume; ///< EDV = max V over the beat [mL]
    double end_systolic_volume;  ///< ESV = min V over the beat [mL]
    double stroke_volume;        ///< SV = EDV - ESV [mL]
    double ejection_fraction;    ///< EF = SV / EDV [-]
    double peak_pressure;        ///< max p over the beat [mmHg]
  };

  /**
   * Biomarkers from the samples of one heartbeat. EDV and ESV are the
   * extreme volumes of the beat, which for a beating ventricle are the
   * volumes at mitral (tricuspid) and aortic (pulmonary) valve closure.
   *
   * @param[in] volume [mL], @param[in] pressure [mmHg]: same length, >= 1.
   */
  VentricleBiomarkers
  measure_beat(const std::vector<double> &volume,
               const std::vector<double> &pressure);

  /**
   * The step-to-step alternation of a pressure trace (the sawtooth of a
   * lagging coupling) in a valve phase. The phase: the longest run of
   * samples where @p open is true, closures of at most two samples bridged
   * (a sawtooth makes the valve flicker). Inside it, with the second
   * differences s_k = p_{k+1} - 2 p_k + p_{k-1}: where two consecutive ones
   * change sign, min(|s_k|, |s_{k+1}|) / 2; the largest of those [mmHg].
   * A zigzag p_k = q_k + (-1)^k a on a smooth q gives its peak-to-peak 2a;
   * a smooth trace O(Delta t^2) and more only at a kink. 0 without a phase.
   */
  double
  pressure_alternation(const std::vector<double> &pressure,
                       const std::vector<bool>   &open);

  /// |b - a| / |a|, the beat-to-beat change used for the limit cycle.
  double
  relative_change(double a, double b);
} // namespace solver::analysis
