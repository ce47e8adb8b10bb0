// The many-point RDQ18-ANN: structure-of-arrays states, forward Euler.
// Compiled with -O3 -march=native -fno-math-errno (CMakeLists.txt): the loop
// in advance() vectorizes over the points, calling glibc's libmvec tanh.
#include "solver/activation/active_force_model.h"

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

// glibc declares the vector variants only under -ffast-math, which would also
// reassociate the arithmetic; declare tanh's here instead (as ttp06_kernel.cc
// does for exp and log).
extern "C"
{
  double
  tanh(double) noexcept __attribute__((simd("notinbranch")));
}

namespace solver::activation
{
  namespace
  {
    /// Tags the vectorized instantiation of Rdq18Ann::evaluate(), compiled
    /// with other flags than the default one, as internal to this file.
    struct Vectorized
    {
    };
  } // namespace

  ActiveForceModel::ActiveForceModel(const Rdq18Ann             &network,
                                     const ActivationParameters &parameters,
                                     const unsigned              n_points)
      : network_(network)
      , maximum_tension_(parameters.maximum_tension)
      , contractility_ratio_(parameters.contractility_ratio)
      , reference_sarcomere_length_(parameters.reference_sarcomere_length)
      , s1_(n_points, network.initial_state()[0])
      , s2_(n_points, network.initial_state()[1])
  {
  }

  Rdq18Ann::State
  ActiveForceModel::steady_state(const Rdq18Ann &network,
                                 const double    calcium,
                                 const double    sarcomere_length)
  {
    constexpr double   dt        = 1e-3;  // [s]
    constexpr double   tolerance = 1e-12; // [1/s]
    constexpr unsigned max_steps = 1000000;
    Rdq18Ann::State    s         = network.initial_state();
    for (unsigned step = 0; step < max_steps; ++step)
      {
        const Rdq18Ann::State ds_dt =
          network.evaluate<double, Vectorized>(s, calcium, sarcomere_length);
        if (std::hypot(ds_dt[0], ds_dt[1]) < tolerance)
          return s;
        s[0] += dt * ds_dt[0];
        s[1] += dt * ds_dt[1];
      }
    throw std::runtime_error(
      "RDQ18-ANN: no steady state within 1000 s at Ca = " +
      std::to_string(calcium) +
      " uM, SL = " + std::to_string(sarcomere_length) + " um");
  }

  void
  ActiveForceModel::initialize(const double calcium,
                               const double sarcomere_length)
  {
    // The inputs are uniform, so one point's equilibrium serves them all.
    const Rdq18Ann::State s = steady_state(network_, calcium, sarcomere_length);
    std::fill(s1_.begin(), s1_.end(), s[0]);
    std::fill(s2_.begin(), s2_.end(), s[1]);
  }

  void
  ActiveForceModel::advance(const double               dt,
                            const std::vector<double> &calcium,
                            const std::vector<double> &sarcomere_length)
  {
    AssertDimension(calcium.size(), s1_.size());
    AssertDimension(sarcomere_length.size(), s1_.size());
    Assert(dt > 0, dealii::ExcMessage("the time step must be positive"));
    // A local copy of the weights: the compiler then knows the state
    // updates cannot change them, and keeps them in registers.
    const Rdq18Ann      network = network_;
    const std::size_t   n       = s1_.size();
    double *const       s1      = s1_.data();
    double *const       s2      = s2_.data();
    const double *const ca      = calcium.data();
    const double *const sl      = sarcomere_length.data();
    // Points are independent and the arrays distinct.
#pragma GCC ivdep
    for (std::size_t i = 0; i < n; ++i)
      {
        Rdq18Ann::State s;
        s[0] = s1[i];
        s[1] = s2[i];
        const Rdq18Ann::State ds_dt =
          network.evaluate<double, Vectorized>(s, ca[i], sl[i]);
        s1[i] = s[0] + dt * ds_dt[0];
        s2[i] = s[1] + dt * ds_dt[1];
      }
  }

  double
  ActiveForceModel::active_tension(const unsigned i, const double xi_hat) const
  {
    AssertIndexRange(i, s1_.size());
    return maximum_tension_ * s1_[i] *
           (xi_hat + contractility_ratio_ * (1 - xi_hat));
  }

  double
  ActiveForceModel::sarcomere_length(const double I4f) const
  {
    Assert(I4f > 0, dealii::ExcMessage("I_4f must be positive"));
    return reference_sarcomere_length_ * std::sqrt(I4f);
  }

  const std::vector<double> &
  ActiveForceModel::state(const unsigned component) const
  {
    AssertIndexRange(component, Rdq18Ann::n_states);
    return component == 0 ? s1_ : s2_;
  }

  void
  ActiveForceModel::set_state(const unsigned             component,
                              const std::vector<double> &values)
  {
    AssertThrow(component < Rdq18Ann::n_states,
                dealii::ExcIndexRange(component, 0, Rdq18Ann::n_states));
    AssertThrow(values.size() == s1_.size(),
                dealii::ExcDimensionMismatch(values.size(), s1_.size()));
    (component == 0 ? s1_ : s2_) = values;
  }
} // namespace solver::activation
