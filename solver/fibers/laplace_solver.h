// The Laplace problems of the rule-based methods (paper eq. (1)): Q1 on the
// distributed biventricular mesh, Trilinos matrix, CG with AMG, MPI-parallel.
#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/base/point.h>
#include <deal.II/base/smartpointer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <functional>
#include <map>
#include <set>
#include <vector>

namespace solver::fibers
{
  /**
   * Solves
   * \f[ -\Delta\chi = 0 \text{ in } \Omega_0,\quad \chi = \chi_a \text{ on }
   *     \Gamma_a,\quad \chi = \chi_b \text{ on } \Gamma_b,\quad
   *     \nabla\chi\cdot n = 0 \text{ elsewhere} \f]
   * (paper eq. (1)) with Q1 elements on a scalar
   * DoFHandler shared by all potentials, and projects solutions and their
   * gradients onto the nodes. The Dirichlet data are sets of dofs (faces with
   * given boundary ids, or a vertex such as the apex) with one value each.
   */
  class LaplaceSolver
  {
  public:
    using Vector = dealii::TrilinosWrappers::MPI::Vector;

    /// Dofs held at @p value.
    struct Dirichlet
    {
      dealii::IndexSet dofs; ///< locally relevant dofs (others are ignored)
      double           value;
    };

    struct Solution
    {
      Vector   values;       ///< ghosted, on the locally relevant dofs
      unsigned n_iterations; ///< CG iterations
    };

    /// A potential and its gradient at the nodes, by lumped L2 projection:
    /// \f$g_i=\int\varphi_i\nabla\chi\,dx/\int\varphi_i\,dx\f$.
    struct NodalProjection
    {
      Vector                average;  ///< same projection of chi itself
      std::array<Vector, 3> gradient; ///< components of grad chi [1/m]
    };

    /// Selects boundary faces among those with the requested ids.
    using FaceFilter =
      std::function<bool(const dealii::DoFHandler<3>::face_iterator &)>;

    /**
     * @param[in] dof_handler scalar FE_Q(1) dofs; not owned, must outlive
     *   this object.
     * @param[in] tolerance CG stops at residual <= tolerance |rhs|.
     * @param[in] max_iterations CG limit; more throws
     * SolverControl::NoConvergence.
     */
    LaplaceSolver(const dealii::DoFHandler<3> &dof_handler,
                  double                       tolerance,
                  unsigned                     max_iterations);

    /// Locally relevant dofs on boundary faces with one of @p ids (and for
    /// which @p filter, if given, is true), on owned and ghost cells.
    dealii::IndexSet
    boundary_dofs(const std::set<dealii::types::boundary_id> &ids,
                  const FaceFilter &filter = {}) const;

    /// The mesh vertex with the lowest z (ties: lowest x, then y), the same
    /// on every rank.
    dealii::Point<3>
    lowest_vertex() const;

    /// The locally relevant dofs at @p point (a vertex), if any.
    dealii::IndexSet
    dofs_at(const dealii::Point<3> &point) const;

    /// Solves with the given Dirichlet data; where sets overlap the first
    /// wins.
    Solution
    solve(const std::vector<Dirichlet> &conditions) const;

    /// Lumped L2 projection of @p ghosted_solution and its gradient; the
    /// result is ghosted.
    NodalProjection
    project_to_nodes(const Vector &ghosted_solution) const;

    /// A zero vector, ghosted on the locally relevant dofs. All of them
    /// share one Epetra map: a ghosted map of its own would cost 30-70
    /// bytes per relevant dof (its global indices, their hash table, its
    /// directory; docs/performance.md, "Memory, itemized").
    Vector
    ghosted_vector() const;

    const dealii::IndexSet &
    locally_owned_dofs() const
    {
      return locally_owned_;
    }

    const dealii::IndexSet &
    locally_relevant_dofs() const
    {
      return locally_relevant_;
    }

    /// Support points (vertices) of the locally relevant dofs [m].
    const std::map<dealii::types::global_dof_index, dealii::Point<3>> &
    support_points() const
    {
      return support_points_;
    }

  private:
    dealii::SmartPointer<const dealii::DoFHandler<3>> dof_handler_;
    double                                            tolerance_;
    unsigned                                          max_iterations_;
    MPI_Comm                                          communicator_;
    dealii::IndexSet                                  locally_owned_;
    dealii::IndexSet                                  locally_relevant_;
    Vector ghosted_layout_; ///< the map every ghosted_vector() shares
    std::map<dealii::types::global_dof_index, dealii::Point<3>> support_points_;
    Vector lumped_mass_; ///< \f$\int\varphi_i\,dx\f$, owned dofs
  };
} // namespace solver::fibers
