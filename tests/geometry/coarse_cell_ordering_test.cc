// hierarchical_ordering gives deal.II 9.4's own coarse-cell ordering
// (SparsityTools::reorder_hierarchical, the library's definition found past
// this executable's with dlsym(RTLD_NEXT)) on random graphs and on the
// meshes' cell graphs, and it is the definition the library calls
// (solver/geometry/coarse_cell_ordering_override.cc).
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/coarse_cell_ordering.h"
#include "tests/geometry/tetrahedral_heart.h"

#include <deal.II/base/config.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/sparsity_tools.h>

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <stdexcept>

#if DEAL_II_VERSION_MAJOR == 9 && DEAL_II_VERSION_MINOR == 4

using dealii::DynamicSparsityPattern;
using solver::geometry::hierarchical_ordering;
using Numbering = std::vector<DynamicSparsityPattern::size_type>;

namespace
{
  using Reorder = void (*)(const DynamicSparsityPattern &, Numbering &);

  /// The symbol's name, from this executable's definition.
  std::string
  symbol_name()
  {
    Dl_info       info{};
    const Reorder ours = &dealii::SparsityTools::reorder_hierarchical;
    if (dladdr(reinterpret_cast<void *>(ours), &info) == 0 ||
        info.dli_sname == nullptr)
      return "";
    return info.dli_sname;
  }

  /// deal.II's own definition, the one this executable's hides.
  Reorder
  library_reorder()
  {
    return reinterpret_cast<Reorder>(dlsym(RTLD_NEXT, symbol_name().c_str()));
  }

  Numbering
  library_ordering(const DynamicSparsityPattern &graph)
  {
    const Reorder library = library_reorder();
    if (library == nullptr)
      throw std::runtime_error("deal.II's reorder_hierarchical not found");
    Numbering numbering(graph.n_rows());
    library(graph, numbering);
    return numbering;
  }

  /// Symmetric, in 1 to 4 disconnected parts, every 17th row isolated;
  /// with @p with_diagonal every row couples to itself (as a cell graph
  /// does).
  DynamicSparsityPattern
  random_graph(std::mt19937 &random, const unsigned n, const bool with_diagonal)
  {
    DynamicSparsityPattern                  graph(n, n);
    std::uniform_int_distribution<unsigned> parts_of(1, 4), degree_of(0, 12);
    const unsigned                          parts = parts_of(random);
    std::uniform_int_distribution<unsigned> row_of(0, n - 1);
    for (unsigned i = 0; i < n; ++i)
      {
        if (with_diagonal)
          graph.add(i, i);
        const unsigned degree = i % 17 == 5 ? 0 : degree_of(random);
        for (unsigned k = 0; k < degree; ++k)
          {
            const unsigned j = row_of(random);
            if (j % parts == i % parts && (j % 17 != 5 || j == i))
              graph.add(i, j), graph.add(j, i);
          }
        if (graph.row_length(i) == 0)
          graph.add(i, i); // every row stored and non-empty
      }
    return graph;
  }

  bool
  is_permutation(Numbering numbering)
  {
    std::sort(numbering.begin(), numbering.end());
    for (std::size_t i = 0; i < numbering.size(); ++i)
      if (numbering[i] != i)
        return false;
    return true;
  }
} // namespace

TEST(CoarseCellOrdering, TheLibraryCallsHeartloopsDefinition)
{
  const std::string name = symbol_name();
  ASSERT_NE(name.find("reorder_hierarchical"), std::string::npos)
    << "the override is not among this executable's dynamic symbols";
  const Reorder ours = &dealii::SparsityTools::reorder_hierarchical;
  // What the library's calls through its PLT resolve to: this definition.
  EXPECT_EQ(dlsym(RTLD_DEFAULT, name.c_str()), reinterpret_cast<void *>(ours));
  const Reorder library = library_reorder();
  ASSERT_NE(library, nullptr);
  EXPECT_NE(library, ours);
  Dl_info info{};
  ASSERT_NE(dladdr(reinterpret_cast<void *>(library), &info), 0);
  EXPECT_NE(std::string(info.dli_fname).find("deal"), std::string::npos)
    << info.dli_fname;

  // The library's own call (a library linked with -Bsymbolic-functions
  // would bind it inside and pass the lookups above).
  const unsigned long before =
    solver::geometry::coarse_cell_orderings_overridden();
  dealii::parallel::distributed::Triangulation<3> brick(MPI_COMM_WORLD);
  dealii::GridGenerator::subdivided_hyper_rectangle(brick,
                                                    {3, 2, 2},
                                                    dealii::Point<3>(),
                                                    dealii::Point<3>(3, 2, 2));
  EXPECT_EQ(solver::geometry::coarse_cell_orderings_overridden(), before + 1);
}

TEST(CoarseCellOrdering, SameAsTheLibraryOnRandomGraphs)
{
  std::mt19937 random(2026);
  for (unsigned trial = 0; trial < 400; ++trial)
    {
      const unsigned n = 1 + trial % 97 + (trial % 5 == 0 ? 300 : 0);
      const DynamicSparsityPattern graph =
        random_graph(random, n, trial % 3 != 0);
      const Numbering ours = hierarchical_ordering(graph);
      ASSERT_TRUE(is_permutation(ours)) << "trial " << trial;
      ASSERT_EQ(ours, library_ordering(graph)) << "trial " << trial;
    }
}

TEST(CoarseCellOrdering, SameAsTheLibraryOnMeshCellGraphs)
{
  using Triangulation    = dealii::parallel::distributed::Triangulation<3>;
  const auto expect_same = [](const dealii::Triangulation<3> &mesh,
                              const std::string              &what) {
    DynamicSparsityPattern graph;
    dealii::GridTools::get_vertex_connectivity_of_cells(mesh, graph);
    EXPECT_EQ(hierarchical_ordering(graph), library_ordering(graph)) << what;
  };

  // A brick: a regular graph, full of ties.
  dealii::Triangulation<3> brick;
  dealii::GridGenerator::subdivided_hyper_rectangle(brick,
                                                    {9, 7, 5},
                                                    dealii::Point<3>(),
                                                    dealii::Point<3>(9, 7, 5));
  expect_same(brick, "9 x 7 x 5 brick");

  // The idealized biventricle's hexahedra (gmsh's split of its tetrahedra)
  // and a user's tetrahedra split by heartloop, perturbed.
  Triangulation idealized(MPI_COMM_WORLD);
  solver::geometry::BiventricleMesh(tetrahedral_heart::parameters_with({}))
    .create(idealized);
  expect_same(idealized, "idealized biventricle, 10 mm");

  using namespace tetrahedral_heart;
  solver::io::TetrahedralGrid heart = idealized_tetrahedra();
  perturb(heart);
  Triangulation imported(MPI_COMM_WORLD);
  solver::geometry::BiventricleMesh(
    parameters_with({{"source", "file"},
                     {"surface tags", "automatic"},
                     {"mesh file", written(heart, "ordering.vtu")}}))
    .create(imported);
  expect_same(imported, "perturbed tetrahedral heart");
}

#else

TEST(CoarseCellOrdering, OnlyForDealII94)
{
  GTEST_SKIP() << "hierarchical_ordering reproduces deal.II 9.4's ordering; "
                  "this deal.II is "
               << DEAL_II_PACKAGE_VERSION << ": the override is not built";
}

#endif
