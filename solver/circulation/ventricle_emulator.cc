#include "solver/circulation/ventricle_emulator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace solver::circulation
{
  namespace
  {
    constexpr unsigned n_activation_points = 1001;

    /// t mod T in [0, T).
    double
    phase(const double t, const double period)
    {
      const double r = std::fmod(t, period);
      return r < 0 ? r + period : r;
    }

    /// Least squares y = a + b x; false if the x are all equal.
    bool
    fit_line(const std::vector<double> &x,
             const std::vector<double> &y,
             double                    &a,
             double                    &b)
    {
      const double n  = x.size();
      double       sx = 0, sy = 0;
      for (std::size_t i = 0; i < x.size(); ++i)
        {
          sx += x[i];
          sy += y[i];
        }
      const double mx = sx / n, my = sy / n;
      double       sxx = 0, sxy = 0;
      for (std::size_t i = 0; i < x.size(); ++i)
        {
          sxx += (x[i] - mx) * (x[i] - mx);
          sxy += (x[i] - mx) * (y[i] - my);
        }
      if (!(sxx > 1e-14 * std::max(1.0, mx * mx)))
        return false;
      b = sxy / sxx;
      a = my - b * mx;
      return true;
    }
  } // namespace

  VentricleEmulator::VentricleEmulator(const double        v0,
                                       const double        v30,
                                       const double        e_es,
                                       const double        v0_es,
                                       std::vector<double> activation,
                                       const double        period)
      : v0_(v0)
      , v30_(v30)
      , e_es_(e_es)
      , v0_es_(v0_es)
      , activation_(std::move(activation))
      , period_(period)
  {
    if (activation_.size() != n_activation_points)
      throw std::invalid_argument("VentricleEmulator: the activation needs " +
                                  std::to_string(n_activation_points) +
                                  " points");
  }

  VentricleEmulator
  VentricleEmulator::fit(const std::vector<PressureVolumeSample> &samples,
                         const double                             period,
                         const Options                           &options)
  {
    if (samples.empty() ||
        samples.back().time - samples.front().time < period * (1 - 1e-9))
      throw std::invalid_argument(
        "VentricleEmulator::fit: the samples span less than one heartbeat");

    // 1. EDPV: V = V_0 (1 - x) + V_30 x, x = (p / A_n)^(1 / B_n).
    std::vector<double> x, v;
    const auto          add_diastolic = [&](const PressureVolumeSample &s) {
      if (s.pressure > 0)
        {
          x.push_back(std::pow(s.pressure / klotz_an, 1 / klotz_bn));
          v.push_back(s.volume);
        }
    };
    for (const auto &s : samples)
      if (phase(s.time, period) >=
          (1 - options.end_diastolic_fraction) * period - 1e-12)
        add_diastolic(s);
    for (const auto &s : options.inflation)
      add_diastolic(s);
    double v0 = 0, slope = 0;
    if (x.size() < 2 || !fit_line(x, v, v0, slope))
      throw std::invalid_argument(
        "VentricleEmulator::fit: fewer than two distinct end-diastolic "
        "pressures");
    if (!(slope > 0))
      throw std::invalid_argument(
        "VentricleEmulator::fit: the end-diastolic points do not determine "
        "the EDPV (V_30 <= V_0: the volumes do not grow with the pressure)");
    const double v30 = v0 + slope; // x = 1 at p = A_n

    // 2. ESPV: per beat and E_base, the sample maximizing p / E_base - V.
    const double        start = samples.front().time;
    std::vector<double> es_volume, es_pressure;
    const unsigned      n_beats = static_cast<unsigned>(
      std::floor((samples.back().time - start) / period + 1e-9));
    for (unsigned beat = 0; beat < n_beats; ++beat)
      for (unsigned j = 0; j < 10; ++j)
        {
          const double e_base = 2 + j / 9.0;
          double       best   = -1e300;
          std::size_t  chosen = samples.size();
          for (std::size_t i = 0; i < samples.size(); ++i)
            {
              const double t = samples[i].time - start;
              if (t < beat * period - 1e-12 || t > (beat + 1) * period + 1e-12)
                continue;
              const double merit =
                samples[i].pressure / e_base - samples[i].volume;
              if (merit > best)
                {
                  best   = merit;
                  chosen = i;
                }
            }
          es_volume.push_back(samples[chosen].volume);
          es_pressure.push_back(samples[chosen].pressure);
        }
    // A slope outside (0, 10] mmHg/mL, or a V_0^ES above the end-systolic
    // volumes, is not an ESPV (clustered points of one or two beats).
    double     intercept = 0, e_es = 0, v0_es = 0;
    const auto v_min = *std::min_element(es_volume.begin(), es_volume.end());
    if (fit_line(es_volume, es_pressure, intercept, e_es) && e_es > 0 &&
        e_es <= 10 && -intercept / e_es < v_min)
      v0_es = -intercept / e_es;
    else
      {
        // Through the origin, the slope the largest p / V of all samples:
        // ESPV >= p everywhere (phi <= 1).
        v0_es = 0;
        e_es  = 0;
        for (const auto &s : samples)
          if (s.volume > 0)
            e_es = std::max(e_es, s.pressure / s.volume);
      }

    // 3. phi(t) on the last beat.
    VentricleEmulator                 emulator(v0,
                               v30,
                               e_es,
                               v0_es,
                               std::vector<double>(n_activation_points, 0.0),
                               period);
    std::vector<PressureVolumeSample> last;
    const double last_start = start + (n_beats - 1) * period;
    for (const auto &s : samples)
      if (s.time >= last_start - 1e-12 && s.time <= last_start + period + 1e-12)
        last.push_back(s);
    for (unsigned k = 0; k < n_activation_points; ++k)
      {
        const double t = last_start + period * k / (n_activation_points - 1);
        const auto   after =
          std::lower_bound(last.begin(),
                           last.end(),
                           t,
                           [](const PressureVolumeSample &s, double time) {
                             return s.time < time;
                           });
        PressureVolumeSample s = after == last.end() ? last.back() : *after;
        if (after != last.begin() && after != last.end() && after->time > t)
          {
            const auto  &a = *(after - 1);
            const double w = (t - a.time) / (after->time - a.time);
            s.volume       = (1 - w) * a.volume + w * after->volume;
            s.pressure     = (1 - w) * a.pressure + w * after->pressure;
          }
        const double ed = emulator.end_diastolic_pressure(s.volume);
        const double es = emulator.end_systolic_pressure(s.volume);
        const double phi =
          std::abs(es - ed) > 1e-9 ? (s.pressure - ed) / (es - ed) : 0.0;
        emulator.activation_[k] = std::clamp(phi, 0.0, 1.0);
      }
    return emulator;
  }

  double
  VentricleEmulator::end_diastolic_pressure(const double volume) const
  {
    const double x = (volume - v0_) / (v30_ - v0_);
    return x > 0 ? klotz_an * std::pow(x, klotz_bn) : 0.0;
  }

  double
  VentricleEmulator::end_systolic_pressure(const double volume) const
  {
    return e_es_ * (volume - v0_es_);
  }

  double
  VentricleEmulator::activation(const double t) const
  {
    const double s = phase(t, period_) / period_ * (n_activation_points - 1);
    const auto   k =
      std::min<unsigned>(static_cast<unsigned>(s), n_activation_points - 2);
    const double w = s - k;
    return (1 - w) * activation_[k] + w * activation_[k + 1];
  }

  double
  VentricleEmulator::pressure(const double t, const double volume) const
  {
    const double phi = activation(t);
    return (1 - phi) * end_diastolic_pressure(volume) +
           phi * end_systolic_pressure(volume);
  }
} // namespace solver::circulation
