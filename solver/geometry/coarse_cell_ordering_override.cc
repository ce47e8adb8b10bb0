// deal.II 9.4's SparsityTools::reorder_hierarchical, replaced in the
// executables that link this file (heartloop, geometry_tests) by
// hierarchical_ordering: the same permutation, fast. The library calls it
// through its PLT from parallel::distributed::Triangulation's
// setup_coarse_cell_to_p4est_tree_permutation(), so the dynamic linker
// binds that call to this definition (symbol interposition). Without it a
// million imported tetrahedra (four million coarse cells) spend hours there
// (docs/performance.md, "Importing a tetrahedral mesh"). Only for the
// version whose algorithm hierarchical_ordering reproduces (tested against
// the library's own: tests/geometry/coarse_cell_ordering_test.cc).
#include "solver/geometry/coarse_cell_ordering.h"

#include <deal.II/base/config.h>

#include <deal.II/lac/sparsity_tools.h>

#include <atomic>

namespace
{
  std::atomic<unsigned long> n_overridden{0};
}

unsigned long
solver::geometry::coarse_cell_orderings_overridden()
{
  return n_overridden;
}

#if DEAL_II_VERSION_MAJOR == 9 && DEAL_II_VERSION_MINOR == 4
namespace dealii::SparsityTools
{
  // Default visibility: in the executable's dynamic symbol table whatever
  // the compiler's default, so the library's calls can bind to it.
  __attribute__((visibility("default"))) void
  reorder_hierarchical(
    const DynamicSparsityPattern                   &connectivity,
    std::vector<DynamicSparsityPattern::size_type> &renumbering)
  {
    renumbering = solver::geometry::hierarchical_ordering(connectivity);
    ++n_overridden;
  }
} // namespace dealii::SparsityTools
#endif
