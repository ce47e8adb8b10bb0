// The order of the coarse cells as p4est trees: deal.II 9.4's hierarchical
// ordering (SparsityTools::reorder_hierarchical), the same permutation in
// O(E log F + N C) instead of O(N F) (E couplings, N cells, F the front, C
// connected parts: each part's seed is searched from the first row, as in
// deal.II).
#pragma once

#include <deal.II/lac/dynamic_sparsity_pattern.h>

#include <vector>

namespace solver::geometry
{
  /**
   * The permutation deal.II's SparsityTools::reorder_hierarchical() returns
   * for @p connectivity (symmetric, every row stored and non-empty, as a
   * cell graph with its diagonal is; an empty row throws std::logic_error):
   * the new number of each row. That greedy traversal groups a pivot with its
   * not yet grouped neighbours, taking as the next pivot, among the front of
   * not yet grouped neighbours, the one with the fewest ungrouped
   * neighbours, then the most neighbours, then the smallest index; it
   * repeats on the graph of the groups until the groups are single rows.
   * deal.II scans the whole front at each pivot, quadratic in practice
   * (parallel::distributed::Triangulation orders its coarse cells with it:
   * four million coarse cells took hours, deal.II issue 7988); here the
   * front is kept ordered by that rule.
   */
  std::vector<dealii::DynamicSparsityPattern::size_type>
  hierarchical_ordering(const dealii::DynamicSparsityPattern &connectivity);

  /// How many times the library's calls of reorder_hierarchical() reached
  /// hierarchical_ordering: defined in coarse_cell_ordering_override.cc,
  /// only in the executables that link it (the test of the override).
  unsigned long
  coarse_cell_orderings_overridden();
} // namespace solver::geometry
