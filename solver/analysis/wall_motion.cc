// LFS, WT and the stress statistics of the deformed biventricle.
#include "solver/analysis/wall_motion.h"

#include "solver/core/units.h"
#include "solver/geometry/boundary_ids.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>

#include <cmath>
#include <limits>

namespace solver::analysis
{
  namespace
  {
    namespace id = geometry::boundary_id;
    using core::metre_per_millimetre;
    using core::pascal_per_kilopascal;

    /// Face tags of the slice.
    enum : std::uint8_t
    {
      outside            = 0,
      endocardium        = 1,
      epicardium         = 2,
      septal_endocardium = 3 // for the axis only
    };
  } // namespace

  WallMotion::WallMotion(const mechanics::MechanicsSolver &mechanics)
      : mechanics_(mechanics)
  {
    const auto    &dofs = mechanics.dof_handler();
    const MPI_Comm comm = dofs.get_communicator();

    // The LV endocardial apex: the lowest vertex of that surface.
    double apex_z = std::numeric_limits<double>::max();
    double base_z = 0, base_area = 0;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const auto boundary = cell->face(f)->boundary_id();
              if (boundary == id::base)
                {
                  base_z +=
                    cell->face(f)->center()[2] * cell->face(f)->measure();
                  base_area += cell->face(f)->measure();
                }
              if (boundary != id::lv_endocardium)
                continue;
              for (const unsigned fv : cell->face(f)->vertex_indices())
                for (const unsigned v : cell->vertex_indices())
                  if (cell->vertex_index(v) ==
                        cell->face(f)->vertex_index(fv) &&
                      cell->vertex(v)[2] < apex_z)
                    {
                      apex_z       = cell->vertex(v)[2];
                      apex_cell_   = cell->active_cell_index();
                      apex_vertex_ = v;
                    }
            }
    const double   lowest = dealii::Utilities::MPI::min(apex_z, comm);
    const unsigned rank   = dealii::Utilities::MPI::this_mpi_process(comm);
    owns_apex_ =
      dealii::Utilities::MPI::min(apex_z == lowest ? rank : ~0u, comm) == rank;
    base_z = dealii::Utilities::MPI::sum(base_z, comm) /
             dealii::Utilities::MPI::sum(base_area, comm);

    // The mid-ventricular slab, a tenth of the apico-basal length wide.
    slice_height_ = 0.5 * (lowest + base_z);
    slab_         = 0.05 * (base_z - lowest);
    double sum_x = 0, area = 0;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned f : cell->face_indices())
          if (cell->face(f)->at_boundary() &&
              cell->face(f)->boundary_id() == id::lv_endocardium &&
              std::abs(cell->face(f)->center()[2] - slice_height_) <= slab_)
            {
              sum_x += cell->face(f)->center()[0] * cell->face(f)->measure();
              area += cell->face(f)->measure();
            }
    area = dealii::Utilities::MPI::sum(area, comm);
    AssertThrow(area > 0,
                dealii::ExcMessage("wall motion: no LV endocardium on the "
                                   "mid-ventricular slice"));
    lv_axis_x_ = dealii::Utilities::MPI::sum(sum_x, comm) / area;
  }

  WallSample
  WallMotion::measure() const
  {
    const auto    &dofs = mechanics_.dof_handler();
    const auto    &d    = mechanics_.displacement();
    const MPI_Comm comm = dofs.get_communicator();
    const auto    &fe   = dofs.get_fe();
    WallSample     sample{};

    // Apex and base heights.
    double apex_z = 0;
    for (const auto &cell : dofs.active_cell_iterators())
      if (owns_apex_ && cell->is_locally_owned() &&
          cell->active_cell_index() == apex_cell_)
        apex_z = cell->vertex(apex_vertex_)[2] +
                 d[cell->vertex_dof_index(apex_vertex_, 2)];
    apex_z = dealii::Utilities::MPI::sum(apex_z, comm);

    dealii::FEFaceValues<3>                  face_values(mechanics_.mapping(),
                                        fe,
                                        dealii::QGauss<2>(fe.degree + 1),
                                        dealii::update_values |
                                          dealii::update_quadrature_points |
                                          dealii::update_JxW_values);
    const dealii::FEValuesExtractors::Vector displacement(0);
    std::vector<dealii::Tensor<1, 3>>        u(face_values.n_quadrature_points);
    // Sums over faces of the slice (index: endocardium, epicardium) and the
    // base; the second pass needs the deformed axis from the first.
    const auto integrate = [&](const auto &integrand) {
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const unsigned f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                const auto   boundary = cell->face(f)->boundary_id();
                const auto   centre   = cell->face(f)->center();
                std::uint8_t tag      = outside;
                if (std::abs(centre[2] - slice_height_) <= slab_)
                  {
                    const bool lateral = centre[0] - lv_axis_x_ < 0;
                    if (boundary == id::lv_endocardium)
                      tag = lateral ? endocardium : septal_endocardium;
                    else if (boundary == id::epicardium && lateral)
                      tag = epicardium;
                  }
                if (tag == outside && boundary != id::base)
                  continue;
                face_values.reinit(cell, f);
                face_values[displacement].get_function_values(d, u);
                for (unsigned q = 0; q < u.size(); ++q)
                  integrand(boundary == id::base ? 0 : tag,
                            face_values.quadrature_point(q) + u[q],
                            face_values.JxW(q));
              }
    };

    // Pass 1: base height, deformed LV axis (centroid of the whole
    // endocardial ring of the slice).
    double base[2] = {0, 0}, axis[3] = {0, 0, 0};
    integrate([&](std::uint8_t tag, const dealii::Point<3> &x, double dA) {
      if (tag == outside)
        {
          base[0] += x[2] * dA;
          base[1] += dA;
        }
      else if (tag == endocardium || tag == septal_endocardium)
        {
          axis[0] += x[0] * dA;
          axis[1] += x[1] * dA;
          axis[2] += dA;
        }
    });
    dealii::Utilities::MPI::sum(base, comm, base);
    dealii::Utilities::MPI::sum(axis, comm, axis);
    const double cx = axis[0] / axis[2], cy = axis[1] / axis[2];

    // Pass 2: mean radii of the endocardial and epicardial slices.
    double radii[4] = {0, 0, 0, 0}; // endo sum, endo area, epi sum, epi area
    integrate([&](std::uint8_t tag, const dealii::Point<3> &x, double dA) {
      if (tag == outside || tag == septal_endocardium)
        return;
      const double   r = std::hypot(x[0] - cx, x[1] - cy);
      const unsigned k = tag == endocardium ? 0 : 2;
      radii[k] += r * dA;
      radii[k + 1] += dA;
    });
    dealii::Utilities::MPI::sum(radii, comm, radii);
    AssertThrow(radii[3] > 0,
                dealii::ExcMessage("wall motion: no epicardium on the "
                                   "mid-ventricular slice"));
    sample.base_height        = base[0] / base[1] / metre_per_millimetre;
    sample.apex_height        = apex_z / metre_per_millimetre;
    sample.apico_basal_length = sample.base_height - sample.apex_height;
    sample.wall_thickness =
      (radii[2] / radii[3] - radii[0] / radii[1]) / metre_per_millimetre;

    // Stress statistics from the cell averages.
    const mechanics::MechanicsSolver::CellFields fields =
      mechanics_.cell_fields();
    const std::array<const dealii::Vector<float> *, 3> stress{
      {&fields.s_ff, &fields.s_ss, &fields.s_nn}};
    for (unsigned a = 0; a < 3; ++a)
      {
        double sum = 0, volume = 0;
        double lo = std::numeric_limits<double>::max(), hi = -lo;
        for (const auto &cell : dofs.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              const double s = (*stress[a])[cell->active_cell_index()];
              sum += s * cell->measure();
              volume += cell->measure();
              lo = std::min(lo, s);
              hi = std::max(hi, s);
            }
        sample.stress[a] = {
          {dealii::Utilities::MPI::sum(sum, comm) /
             dealii::Utilities::MPI::sum(volume, comm) / pascal_per_kilopascal,
           dealii::Utilities::MPI::min(lo, comm) / pascal_per_kilopascal,
           dealii::Utilities::MPI::max(hi, comm) / pascal_per_kilopascal}};
      }
    return sample;
  }

  ShorteningAndThickening
  shortening_and_thickening(const std::vector<WallSample> &samples,
                            const std::size_t              start,
                            const std::size_t              end)
  {
    const WallSample &a = samples.at(start), &b = samples.at(end);
    return {100 * (a.apico_basal_length - b.apico_basal_length) /
              a.apico_basal_length,
            100 * (b.wall_thickness - a.wall_thickness) / b.wall_thickness,
            100 * (b.wall_thickness - a.wall_thickness) / a.wall_thickness};
  }
} // namespace solver::analysis
