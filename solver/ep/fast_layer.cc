// The fast endocardial layer at the nodes.
#include "solver/ep/fast_layer.h"

#include "solver/geometry/boundary_ids.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>

namespace solver::ep
{
  FastLayer::FastLayer(const fibers::FiberField &fibers, const double threshold)
      : fibers_(fibers)
  {
    const dealii::DoFHandler<3> &dofs  = *fibers.dof_handler;
    const dealii::IndexSet      &owned = dofs.locally_owned_dofs();
    dealii::IndexSet             relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(dofs, relevant);
    const MPI_Comm communicator = dofs.get_communicator();
    Vector         values(owned, communicator);
    for (const auto dof : owned)
      values[dof] = fibers.phi_fast[dof] <= threshold ? 1.0 : 0.0;
    values.compress(dealii::VectorOperation::insert);
    indicator_.reinit(owned, relevant, communicator);
    indicator_ = values;
  }

  FastLayer::Extent
  FastLayer::extent() const
  {
    namespace id                      = geometry::boundary_id;
    const dealii::DoFHandler<3> &dofs = *fibers_.dof_handler;
    const dealii::QGauss<3>      quadrature(2);
    const dealii::QGauss<2>      face_quadrature(2);
    dealii::FEValues<3>          values(dealii::StaticMappingQ1<3>::mapping,
                               dofs.get_fe(),
                               quadrature,
                               dealii::update_values |
                                 dealii::update_JxW_values);
    dealii::FEFaceValues<3> face_values(dealii::StaticMappingQ1<3>::mapping,
                                        dofs.get_fe(),
                                        face_quadrature,
                                        dealii::update_JxW_values);
    std::vector<double>     chi(quadrature.size());
    std::vector<dealii::types::global_dof_index> cell_dofs(
      dofs.get_fe().n_dofs_per_cell());
    std::vector<dealii::types::global_dof_index> face_dofs(
      dofs.get_fe().n_dofs_per_face());

    Extent extent;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(cell_dofs);
          double xi_hat = 0;
          for (const auto dof : cell_dofs)
            xi_hat += fibers_.xi_hat[dof] / cell_dofs.size();
          const unsigned k = xi_hat >= 0.5 ? 0 : 1;
          values.reinit(cell);
          values.get_function_values(indicator_, chi);
          for (unsigned q = 0; q < quadrature.size(); ++q)
            extent.volume[k] += chi[q] * values.JxW(q);
          for (const unsigned f : cell->face_indices())
            {
              if (!cell->at_boundary(f))
                continue;
              const auto boundary = cell->face(f)->boundary_id();
              const int  ventricle =
                boundary == id::lv_endocardium ? 0
                 : boundary == id::rv_endocardium_free_wall ||
                    boundary == id::rv_endocardium_septum
                   ? 1
                   : -1;
              if (ventricle < 0)
                continue;
              face_values.reinit(cell, f);
              for (unsigned q = 0; q < face_quadrature.size(); ++q)
                extent.endocardial_area[ventricle] += face_values.JxW(q);
              cell->face(f)->get_dof_indices(face_dofs);
              bool covered = true;
              for (const auto dof : face_dofs)
                covered = covered && indicator_[dof] == 1.0;
              ++extent.endocardial_faces;
              extent.covered_faces += covered ? 1 : 0;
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
    extent.endocardial_faces =
      dealii::Utilities::MPI::sum(extent.endocardial_faces, communicator);
    extent.covered_faces =
      dealii::Utilities::MPI::sum(extent.covered_faces, communicator);
    return extent;
  }
} // namespace solver::ep
