// Surface-integral cavity volume on the mesh's geometry (trilinear by
// default) and the displacement of its FE space.
#include "solver/geometry/cavity_volume.h"

#include "solver/core/input_error.h"
#include "solver/core/units.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/fe_values_extractors.h>
#include <deal.II/fe/mapping_q1.h>

#include <map>
#include <set>

namespace solver::geometry
{
  CavityVolume::CavityVolume(std::set<dealii::types::boundary_id> endocardium,
                             const CavityLid                     &lid,
                             const dealii::Mapping<3>            &mapping)
      : endocardium_(std::move(endocardium))
      , lid_(lid)
      , mapping_(&mapping)
  {
  }

  double
  CavityVolume::reference(
    const dealii::parallel::distributed::Triangulation<3> &triangulation) const
  {
    dealii::DoFHandler<3> dof_handler(triangulation);
    dof_handler.distribute_dofs(dealii::FESystem<3>(dealii::FE_Q<3>(1), 3));
    dealii::IndexSet relevant;
    dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
    dealii::TrilinosWrappers::MPI::Vector zero(
      dof_handler.locally_owned_dofs(),
      relevant,
      triangulation.get_communicator());
    return displaced(dof_handler, zero);
  }

  double
  CavityVolume::displaced(
    const dealii::DoFHandler<3>                 &dof_handler,
    const dealii::TrilinosWrappers::MPI::Vector &displacement) const
  {
    return integrate(dof_handler, displacement, nullptr);
  }

  double
  CavityVolume::displaced_with_gradient(
    const dealii::DoFHandler<3>                 &dof_handler,
    const dealii::TrilinosWrappers::MPI::Vector &displacement,
    dealii::TrilinosWrappers::MPI::Vector       &gradient) const
  {
    return integrate(dof_handler, displacement, &gradient);
  }

  double
  CavityVolume::integrate(
    const dealii::DoFHandler<3>                 &dof_handler,
    const dealii::TrilinosWrappers::MPI::Vector &displacement,
    dealii::TrilinosWrappers::MPI::Vector       *gradient) const
  {
    const auto             &fe = dof_handler.get_fe();
    const dealii::QGauss<2> quadrature(fe.degree + 1);
    dealii::FEFaceValues<3> fe_face(*mapping_,
                                    fe,
                                    quadrature,
                                    dealii::update_values |
                                      dealii::update_gradients |
                                      dealii::update_quadrature_points |
                                      dealii::update_normal_vectors |
                                      dealii::update_JxW_values);
    const unsigned          n_dofs = fe.n_dofs_per_cell();
    std::vector<double>     local_u(n_dofs);
    std::vector<unsigned>   component(n_dofs);
    for (unsigned i = 0; i < n_dofs; ++i)
      component[i] = fe.system_to_component_index(i).first;
    std::vector<dealii::types::global_dof_index> dofs(n_dofs);
    std::vector<dealii::Tensor<1, 3>>            g(n_dofs);
    dealii::Vector<double>                       local_gradient(n_dofs);
    const dealii::Tensor<1, 3>                  &h = lid_.normal;
    if (gradient != nullptr)
      {
        // Writable off-rank entries: faces of owned cells touch ghost dofs.
        dealii::IndexSet relevant;
        dealii::DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
        gradient->reinit(dof_handler.locally_owned_dofs(),
                         relevant,
                         dof_handler.get_communicator(),
                         true);
      }

    double local = 0;
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && endocardium_.count(face->boundary_id()))
            {
              fe_face.reinit(cell, face);
              cell->get_dof_values(displacement,
                                   local_u.begin(),
                                   local_u.end());
              cell->get_dof_indices(dofs);
              local_gradient = 0;
              for (unsigned q = 0; q < quadrature.size(); ++q)
                {
                  dealii::Tensor<2, 3> F = dealii::unit_symmetric_tensor<3>();
                  dealii::Tensor<1, 3> d;
                  for (unsigned i = 0; i < n_dofs; ++i)
                    {
                      g[i] = fe_face.shape_grad_component(i, q, component[i]);
                      F[component[i]] += local_u[i] * g[i];
                      d[component[i]] +=
                        local_u[i] *
                        fe_face.shape_value_component(i, q, component[i]);
                    }
                  const double               J  = dealii::determinant(F);
                  const dealii::Tensor<2, 3> G  = transpose(invert(F));
                  const dealii::Tensor<1, 3> GN = G * fe_face.normal_vector(q);
                  const dealii::Tensor<1, 3> c  = J * GN;
                  const double               height =
                    h * (fe_face.quadrature_point(q) + d - lid_.point);
                  const double dx = fe_face.JxW(q);
                  local -= height * (h * c) * dx;
                  if (gradient == nullptr)
                    continue;
                  for (unsigned i = 0; i < n_dofs; ++i)
                    {
                      const unsigned a = component[i];
                      const double Ni  = fe_face.shape_value_component(i, q, a);
                      const dealii::Tensor<1, 3> dc =
                        J * ((G[a] * g[i]) * GN - GN[a] * (G * g[i]));
                      local_gradient(i) -=
                        (h[a] * Ni * (h * c) + height * (h * dc)) * dx;
                    }
                }
              if (gradient != nullptr)
                gradient->add(dofs, local_gradient);
            }
    if (gradient != nullptr)
      gradient->compress(dealii::VectorOperation::add);
    return dealii::Utilities::MPI::sum(local, dof_handler.get_communicator());
  }

  CavityLid
  CavityVolume::lid_or_from_base(
    const std::optional<std::array<double, 6>>            &given,
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const std::set<dealii::types::boundary_id>            &endocardium,
    const dealii::types::boundary_id                       base)
  {
    if (!given)
      return lid_from_base(triangulation, endocardium, base);
    const auto          &g = *given;
    dealii::Tensor<1, 3> h;
    for (unsigned d = 0; d < 3; ++d)
      h[d] = g[3 + d];
    return {dealii::Point<3>(core::metre_per_millimetre * g[0],
                             core::metre_per_millimetre * g[1],
                             core::metre_per_millimetre * g[2]),
            h / h.norm()};
  }

  CavityLid
  CavityVolume::lid_from_base(
    const dealii::parallel::distributed::Triangulation<3> &triangulation,
    const std::set<dealii::types::boundary_id>            &endocardium,
    const dealii::types::boundary_id                       base)
  {
    const MPI_Comm     comm = triangulation.get_communicator();
    std::set<unsigned> base_vertices;
    dealii::Point<3>   centre, base_centre;
    double             n_cells = 0, n_base = 0;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          centre += cell->center();
          ++n_cells;
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary() && face->boundary_id() == base)
              {
                base_centre += face->center();
                ++n_base;
                for (unsigned v = 0; v < 4; ++v)
                  base_vertices.insert(face->vertex_index(v));
              }
        }
    n_cells = dealii::Utilities::MPI::sum(n_cells, comm);
    n_base  = dealii::Utilities::MPI::sum(n_base, comm);
    if (n_base == 0)
      throw core::InputError("geometry/base group",
                             "the mesh has no basal faces");
    const dealii::Tensor<1, 3> outward =
      dealii::Utilities::MPI::sum(dealii::Tensor<1, 3>(base_centre), comm) /
        n_base -
      dealii::Utilities::MPI::sum(dealii::Tensor<1, 3>(centre), comm) / n_cells;

    // The sign of a face's vertex-order normal varies: align each with the
    // direction from the myocardium's centre to the base.
    dealii::Tensor<1, 3> aligned;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && face->boundary_id() == base)
            {
              const auto n =
                dealii::cross_product_3d(face->vertex(1) - face->vertex(0),
                                         face->vertex(2) - face->vertex(0));
              aligned += (n * outward < 0 ? -1.0 : 1.0) * n;
            }
    aligned = dealii::Utilities::MPI::sum(aligned, comm);

    dealii::Tensor<1, 3> ring_sum;
    double               n_ring = 0;
    std::set<unsigned>   counted;
    for (const auto &cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &face : cell->face_iterators())
          if (face->at_boundary() && endocardium.count(face->boundary_id()))
            for (unsigned v = 0; v < 4; ++v)
              if (base_vertices.count(face->vertex_index(v)) &&
                  counted.insert(face->vertex_index(v)).second)
                ring_sum += face->vertex(v), ++n_ring;
    ring_sum = dealii::Utilities::MPI::sum(ring_sum, comm);
    n_ring   = dealii::Utilities::MPI::sum(n_ring, comm);
    if (n_ring == 0)
      throw core::InputError("geometry/base group",
                             "an endocardium does not reach the base");
    return {dealii::Point<3>(ring_sum / n_ring), aligned / aligned.norm()};
  }
} // namespace solver::geometry
