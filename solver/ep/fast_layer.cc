// The fast endocardial layer as a volume fraction per cell.
#include "solver/ep/fast_layer.h"

#include "solver/geometry/boundary_ids.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>

#include <algorithm>
#include <cmath>

namespace solver::ep
{
  double
  sublevel_fraction(const std::array<double, 8> &vertex_values,
                    const double                 threshold)
  {
    const auto [low, high] =
      std::minmax_element(vertex_values.begin(), vertex_values.end());
    if (*high <= threshold)
      return 1;
    if (*low > threshold)
      return 0;
    // Lines along the direction in which the function changes most (bit
    // `along` of the vertex index), where the sublevel set is exact; the
    // other two are integrated.
    std::array<double, 3> change{{0, 0, 0}};
    for (unsigned d = 0; d < 3; ++d)
      for (unsigned v = 0; v < 8; ++v)
        if (!(v & (1u << d)))
          change[d] +=
            std::abs(vertex_values[v | (1u << d)] - vertex_values[v]);
    const unsigned along =
      std::max_element(change.begin(), change.end()) - change.begin();
    const unsigned across_1 = (along + 1) % 3, across_2 = (along + 2) % 3;
    const auto     value =
      [&](const unsigned a, const unsigned b, const unsigned c) {
        return vertex_values[(a << along) | (b << across_1) | (c << across_2)];
      };

    static const dealii::QGauss<1> gauss(8);
    double                         fraction = 0;
    for (unsigned j = 0; j < gauss.size(); ++j)
      for (unsigned k = 0; k < gauss.size(); ++k)
        {
          const double y = gauss.point(j)[0], z = gauss.point(k)[0];
          const auto   bilinear = [&](const unsigned a) {
            return (1 - y) * (1 - z) * value(a, 0, 0) +
                   y * (1 - z) * value(a, 1, 0) + (1 - y) * z * value(a, 0, 1) +
                   y * z * value(a, 1, 1);
          };
          const double at_0 = bilinear(0), at_1 = bilinear(1);
          double       length;
          if (at_1 == at_0)
            length = at_0 <= threshold ? 1 : 0;
          else
            {
              const double s =
                std::clamp((threshold - at_0) / (at_1 - at_0), 0.0, 1.0);
              length = at_1 > at_0 ? s : 1 - s;
            }
          fraction += gauss.weight(j) * gauss.weight(k) * length;
        }
    return fraction;
  }

  FastLayer::FastLayer(const fibers::FiberField &fibers, const double threshold)
      : fibers_(fibers)
  {
    const dealii::DoFHandler<3> &dofs = *fibers.dof_handler;
    AssertThrow(dofs.get_fe().n_dofs_per_cell() == 8,
                dealii::ExcMessage("FastLayer needs phi_fast on Q1 hexahedra"));
    fraction_.assign(dofs.get_triangulation().n_active_cells(), 0.0);
    std::vector<dealii::types::global_dof_index> cell_dofs(8);
    std::array<double, 8>                        phi;
    // Owned and ghost cells: the assembly of owned rows needs both.
    for (const auto &cell : dofs.active_cell_iterators())
      if (!cell->is_artificial())
        {
          // FE_Q(1) numbers its dofs as the vertices, lexicographically.
          cell->get_dof_indices(cell_dofs);
          for (unsigned v = 0; v < 8; ++v)
            phi[v] = fibers.phi_fast[cell_dofs[v]];
          fraction_[cell->active_cell_index()] =
            sublevel_fraction(phi, threshold);
        }
  }

  FastLayer::Extent
  FastLayer::extent() const
  {
    const dealii::DoFHandler<3> &dofs = *fibers_.dof_handler;
    const dealii::QGauss<2>      face_quadrature(2);
    dealii::FEFaceValues<3> face_values(dealii::StaticMappingQ1<3>::mapping,
                                        dofs.get_fe(),
                                        face_quadrature,
                                        dealii::update_JxW_values);
    std::vector<dealii::types::global_dof_index> cell_dofs(
      dofs.get_fe().n_dofs_per_cell());

    Extent extent;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const double theta = fraction_[cell->active_cell_index()];
          cell->get_dof_indices(cell_dofs);
          double xi_hat = 0;
          for (const auto dof : cell_dofs)
            xi_hat += fibers_.xi_hat[dof] / cell_dofs.size();
          const unsigned k = xi_hat >= 0.5 ? 0 : 1;
          extent.volume[k] += theta * cell->measure();
          extent.cells += theta > 0 ? 1 : 0;
          for (const unsigned f : cell->face_indices())
            {
              if (!cell->at_boundary(f))
                continue;
              const int ventricle =
                geometry::endocardium_ventricle(cell->face(f)->boundary_id());
              if (ventricle < 0)
                continue;
              face_values.reinit(cell, f);
              for (unsigned q = 0; q < face_quadrature.size(); ++q)
                extent.endocardial_area[ventricle] += face_values.JxW(q);
              ++extent.endocardial_faces;
              extent.covered_faces += theta > 0 ? 1 : 0;
            }
        }
    const MPI_Comm communicator = dofs.get_communicator();
    for (unsigned k = 0; k < 2; ++k)
      {
        extent.volume[k] =
          dealii::Utilities::MPI::sum(extent.volume[k], communicator);
        extent.endocardial_area[k] =
          dealii::Utilities::MPI::sum(extent.endocardial_area[k], communicator);
        extent.thickness[k] = extent.endocardial_area[k] > 0
                                ? extent.volume[k] / extent.endocardial_area[k]
                                : 0;
      }
    for (unsigned long *count :
         {&extent.endocardial_faces, &extent.covered_faces, &extent.cells})
      *count = dealii::Utilities::MPI::sum(*count, communicator);
    return extent;
  }
} // namespace solver::ep
