#include "solver/coupling/point_transfer.h"

#include <deal.II/fe/fe.h>

#include <stdexcept>

namespace solver::coupling
{
  using CellData = dealii::Utilities::MPI::RemotePointEvaluation<3>::CellData;

  PointTransfer::PointTransfer(const dealii::DoFHandler<3>         &source,
                               const std::vector<dealii::Point<3>> &points)
      : mapping_(1)
      , evaluation_(1e-8)
      , dofs_per_cell_(source.get_fe().n_dofs_per_cell())
  {
    if (source.get_fe().n_components() != 1)
      throw std::logic_error("PointTransfer needs a scalar finite element");
    evaluation_.reinit(points, source.get_triangulation(), mapping_);
    if (!evaluation_.all_points_found())
      throw std::runtime_error(
        "intergrid transfer: a point of the target mesh lies outside the "
        "source mesh (the meshes must cover the same domain)");

    // The evaluation's cell data is visible only inside an evaluation: one
    // evaluation of nothing (collective) reads it.
    const dealii::FiniteElement<3> &fe = source.get_fe();
    std::vector<char>               output, buffer;
    evaluation_.evaluate_and_process<char>(
      output,
      buffer,
      [&](const dealii::ArrayView<char> &, const CellData &cell_data) {
        const unsigned n = dofs_per_cell_;
        cell_dofs_.resize(cell_data.cells.size() * n);
        cell_points_ = cell_data.reference_point_ptrs;
        shape_values_.resize(cell_data.reference_point_values.size() * n);
        std::vector<dealii::types::global_dof_index> dofs(n);
        for (unsigned c = 0; c < cell_data.cells.size(); ++c)
          {
            const dealii::DoFHandler<3>::active_cell_iterator cell(
              &source.get_triangulation(),
              cell_data.cells[c].first,
              cell_data.cells[c].second,
              &source);
            cell->get_dof_indices(dofs);
            std::copy(dofs.begin(), dofs.end(), cell_dofs_.begin() + c * n);
          }
        for (unsigned k = 0; k < cell_data.reference_point_values.size(); ++k)
          for (unsigned i = 0; i < n; ++i)
            shape_values_[k * n + i] =
              fe.shape_value(i, cell_data.reference_point_values[k]);
      });
  }

  std::vector<double>
  PointTransfer::values(const Vector &field) const
  {
    const std::vector<std::array<double, 1>> one =
      values<1>(std::array<const Vector *, 1>{{&field}});
    std::vector<double> result(one.size());
    for (unsigned k = 0; k < one.size(); ++k)
      result[k] = one[k][0];
    return result;
  }

  template <std::size_t N>
  std::vector<std::array<double, N>>
  PointTransfer::values(const std::array<const Vector *, N> &fields) const
  {
    using Values          = std::array<double, N>;
    const unsigned      n = dofs_per_cell_;
    std::vector<Values> at_points, buffer;
    evaluation_.evaluate_and_process<Values>(
      at_points,
      buffer,
      [&](const dealii::ArrayView<Values> &result, const CellData &) {
        // The fields' local storage, addressed through their maps (the
        // cells are owned here, so their dofs are owned or ghosts).
        std::array<const double *, N> local;
        for (unsigned f = 0; f < N; ++f)
          local[f] = (*fields[f]).trilinos_vector()[0];
        const Epetra_BlockMap &map = fields[0]->trilinos_vector().Map();
        for (unsigned f = 1; f < N; ++f)
          if (!fields[f]->trilinos_vector().Map().SameAs(map))
            throw std::logic_error(
              "PointTransfer: the fields must share their parallel layout");
        std::vector<Values> at_dofs(n);
        for (unsigned c = 0; c + 1 < cell_points_.size(); ++c)
          {
            for (unsigned i = 0; i < n; ++i)
              {
                const int lid =
                  map.LID(static_cast<long long>(cell_dofs_[c * n + i]));
                if (lid < 0)
                  throw std::logic_error(
                    "PointTransfer: the field is not ghosted");
                for (unsigned f = 0; f < N; ++f)
                  at_dofs[i][f] = local[f][lid];
              }
            for (unsigned k = cell_points_[c]; k < cell_points_[c + 1]; ++k)
              {
                Values        sum{};
                const double *phi = &shape_values_[k * n];
                for (unsigned i = 0; i < n; ++i)
                  for (unsigned f = 0; f < N; ++f)
                    sum[f] += phi[i] * at_dofs[i][f];
                result[k] = sum;
              }
          }
      });
    if (evaluation_.is_map_unique())
      return at_points;

    // A point in several cells: the mean of their values.
    const std::vector<unsigned int> &ptrs = evaluation_.get_point_ptrs();
    std::vector<Values>              mean(ptrs.size() - 1, Values{});
    for (unsigned k = 0; k + 1 < ptrs.size(); ++k)
      {
        for (unsigned e = ptrs[k]; e < ptrs[k + 1]; ++e)
          for (unsigned f = 0; f < N; ++f)
            mean[k][f] += at_points[e][f];
        if (ptrs[k + 1] > ptrs[k])
          for (unsigned f = 0; f < N; ++f)
            mean[k][f] /= ptrs[k + 1] - ptrs[k];
      }
    return mean;
  }

  template std::vector<std::array<double, 1>>
  PointTransfer::values<1>(const std::array<const Vector *, 1> &) const;
  template std::vector<std::array<double, 9>>
  PointTransfer::values<9>(const std::array<const Vector *, 9> &) const;
} // namespace solver::coupling
