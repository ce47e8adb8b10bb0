// EDV, ESV, SV, EF and peak pressure of one beat.
#include "solver/analysis/ventricle_biomarkers.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace solver::analysis
{
  VentricleBiomarkers
  measure_beat(const std::vector<double> &volume,
               const std::vector<double> &pressure)
  {
    assert(!volume.empty() && volume.size() == pressure.size());
    const auto [v_min, v_max] =
      std::minmax_element(volume.begin(), volume.end());
    VentricleBiomarkers result{};
    result.end_diastolic_volume = *v_max;
    result.end_systolic_volume  = *v_min;
    result.stroke_volume        = *v_max - *v_min;
    result.ejection_fraction = *v_max > 0 ? result.stroke_volume / *v_max : 0;
    result.peak_pressure = *std::max_element(pressure.begin(), pressure.end());
    return result;
  }

  double
  pressure_alternation(const std::vector<double> &pressure,
                       const std::vector<bool>   &open)
  {
    assert(pressure.size() == open.size());
    constexpr std::size_t max_gap = 2;
    // The longest phase [first, last], short closures bridged.
    std::size_t first = 0, last = 0, start = 0, previous = 0;
    bool        found = false, in_run = false;
    for (std::size_t k = 0; k < open.size(); ++k)
      if (open[k])
        {
          if (!in_run || k - previous - 1 > max_gap)
            start = k;
          in_run   = true;
          previous = k;
          if (!found || k - start > last - first)
            {
              first = start;
              last  = k;
              found = true;
            }
        }
    double largest = 0;
    if (!found)
      return largest;
    const auto second_difference = [&pressure](const std::size_t k) {
      return pressure[k + 1] - 2 * pressure[k] + pressure[k - 1];
    };
    for (std::size_t k = first + 1; k + 2 <= last; ++k)
      {
        const double s = second_difference(k), t = second_difference(k + 1);
        if (s * t < 0)
          largest = std::max(largest, std::min(std::abs(s), std::abs(t)) / 2);
      }
    return largest;
  }

  double
  relative_change(const double a, const double b)
  {
    return std::abs(b - a) / std::abs(a);
  }
} // namespace solver::analysis
