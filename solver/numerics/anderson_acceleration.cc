// Anderson acceleration by a small least-squares problem.
#include "solver/numerics/anderson_acceleration.h"

#include <cassert>
#include <cmath>

namespace solver::numerics
{
  namespace
  {
    double
    dot(const std::vector<double> &a, const std::vector<double> &b)
    {
      double sum = 0;
      for (std::size_t i = 0; i < a.size(); ++i)
        sum += a[i] * b[i];
      return sum;
    }
  } // namespace

  AndersonAcceleration::AndersonAcceleration(const unsigned depth)
      : depth_(depth)
  {
  }

  void
  AndersonAcceleration::restart()
  {
    previous_f_.clear();
    previous_g_.clear();
    dF_.clear();
    dG_.clear();
  }

  std::vector<double>
  AndersonAcceleration::next(const std::vector<double> &x,
                             const std::vector<double> &g)
  {
    assert(x.size() == g.size());
    const std::size_t   n = x.size();
    std::vector<double> f(n);
    for (std::size_t i = 0; i < n; ++i)
      f[i] = g[i] - x[i];
    if (depth_ > 0 && !previous_f_.empty())
      {
        std::vector<double> df(n), dg(n);
        for (std::size_t i = 0; i < n; ++i)
          {
            df[i] = f[i] - previous_f_[i];
            dg[i] = g[i] - previous_g_[i];
          }
        dF_.push_back(std::move(df));
        dG_.push_back(std::move(dg));
        if (dF_.size() > depth_)
          {
            dF_.pop_front();
            dG_.pop_front();
          }
      }
    previous_f_ = f;
    previous_g_ = g;

    // Modified Gram-Schmidt on the columns of dF, newest first: Q R = dF
    // over the kept columns, then gamma = R^{-1} Q^T f.
    std::vector<std::vector<double>> q;
    std::vector<std::vector<double>> r; // r[j][i], i <= j: column j of R
    std::vector<unsigned>            kept;
    for (int j = int(dF_.size()) - 1; j >= 0; --j)
      {
        std::vector<double> v      = dF_[j];
        const double        norm_0 = std::sqrt(dot(v, v));
        std::vector<double> column;
        for (const auto &qi : q)
          {
            const double c = dot(qi, v);
            for (std::size_t i = 0; i < n; ++i)
              v[i] -= c * qi[i];
            column.push_back(c);
          }
        const double norm = std::sqrt(dot(v, v));
        if (!(norm > 1e-10 * norm_0))
          continue;
        for (double &vi : v)
          vi /= norm;
        column.push_back(norm);
        q.push_back(std::move(v));
        r.push_back(std::move(column));
        kept.push_back(unsigned(j));
      }
    last_columns_ = unsigned(q.size());

    std::vector<double> next_x(g);
    if (q.empty())
      return next_x;
    const std::size_t   m = q.size();
    std::vector<double> gamma(m);
    for (std::size_t i = 0; i < m; ++i)
      gamma[i] = dot(q[i], f);
    for (int i = int(m) - 1; i >= 0; --i) // back substitution, R upper
      {
        for (std::size_t j = i + 1; j < m; ++j)
          gamma[i] -= r[j][i] * gamma[j];
        gamma[i] /= r[i][i];
      }
    for (std::size_t j = 0; j < m; ++j)
      for (std::size_t i = 0; i < n; ++i)
        next_x[i] -= gamma[j] * dG_[kept[j]][i];
    return next_x;
  }
} // namespace solver::numerics
