// Hierarchical ordering with an ordered front (coarse_cell_ordering.h).
#include "solver/geometry/coarse_cell_ordering.h"

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>
#include <tuple>

namespace solver::geometry
{
  namespace
  {
    using Index = dealii::DynamicSparsityPattern::size_type;

    /// A symmetric graph, each row's columns ascending and unique.
    struct Graph
    {
      std::vector<std::size_t> row_start{0};
      std::vector<Index>       columns;

      Index
      size() const
      {
        return row_start.size() - 1;
      }
    };

    /// The rows in their new order (the inverse of the permutation).
    std::vector<Index>
    hierarchical_sequence(const Graph &graph)
    {
      constexpr Index    ungrouped = std::numeric_limits<Index>::max();
      const Index        n         = graph.size();
      std::vector<Index> group_of(n, ungrouped);
      std::vector<Index> degree(n), remaining(n);
      for (Index i = 0; i < n; ++i)
        degree[i] = remaining[i] = graph.row_start[i + 1] - graph.row_start[i];

      // The front, first the next pivot: fewest ungrouped neighbours, then
      // most neighbours (largest degree), then smallest index.
      using Key = std::tuple<Index, Index, Index>;
      auto key  = [&](const Index i) {
        return Key(remaining[i],
                   std::numeric_limits<Index>::max() - degree[i],
                   i);
      };
      std::set<Key>     front;
      std::vector<char> in_front(n, 0);
      auto              leave_front = [&](const Index i) {
        if (in_front[i])
          front.erase(key(i)), in_front[i] = 0;
      };

      std::vector<Index>       members; // the groups' rows, group by group
      std::vector<std::size_t> group_start{0};
      while (true)
        {
          // Each connected part starts at its first row of smallest degree
          // (a row of at most one neighbour ends the search early).
          Index seed = ungrouped, seed_degree = ungrouped;
          for (Index i = 0; i < n; ++i)
            if (group_of[i] == ungrouped && degree[i] < seed_degree)
              {
                seed = i, seed_degree = remaining[i];
                if (remaining[i] <= 1)
                  break;
              }
          if (seed == ungrouped)
            break;

          front.insert(key(seed)), in_front[seed] = 1;
          while (!front.empty())
            {
              const Index pivot = std::get<2>(*front.begin());
              const Index group = group_start.size() - 1;
              const auto  join  = [&](const Index i) {
                group_of[i] = group;
                members.push_back(i);
                leave_front(i);
              };
              join(pivot);
              for (std::size_t k = graph.row_start[pivot];
                   k < graph.row_start[pivot + 1];
                   ++k)
                if (group_of[graph.columns[k]] == ungrouped)
                  join(graph.columns[k]);

              // The group's neighbours lose one ungrouped neighbour per
              // coupling; the ungrouped ones join the front.
              for (std::size_t m = group_start.back(); m < members.size(); ++m)
                for (std::size_t k = graph.row_start[members[m]];
                     k < graph.row_start[members[m] + 1];
                     ++k)
                  {
                    const Index j = graph.columns[k];
                    leave_front(j);
                    --remaining[j];
                    if (group_of[j] == ungrouped)
                      front.insert(key(j)), in_front[j] = 1;
                  }
              group_start.push_back(members.size());
            }
        }

      const Index n_groups = group_start.size() - 1;
      if (n_groups == n)
        return members;

      // The same on the graph of the groups, then each group's rows in turn.
      Graph groups;
      for (Index g = 0; g < n_groups; ++g)
        {
          const std::size_t first = groups.columns.size();
          for (std::size_t m = group_start[g]; m < group_start[g + 1]; ++m)
            for (std::size_t k = graph.row_start[members[m]];
                 k < graph.row_start[members[m] + 1];
                 ++k)
              groups.columns.push_back(group_of[graph.columns[k]]);
          std::sort(groups.columns.begin() + first, groups.columns.end());
          groups.columns.erase(std::unique(groups.columns.begin() + first,
                                           groups.columns.end()),
                               groups.columns.end());
          groups.row_start.push_back(groups.columns.size());
        }
      std::vector<Index> sequence;
      sequence.reserve(n);
      for (const Index g : hierarchical_sequence(groups))
        sequence.insert(sequence.end(),
                        members.begin() + group_start[g],
                        members.begin() + group_start[g + 1]);
      return sequence;
    }
  } // namespace

  std::vector<Index>
  hierarchical_ordering(const dealii::DynamicSparsityPattern &connectivity)
  {
    if (connectivity.n_rows() != connectivity.n_cols() ||
        (connectivity.row_index_set().size() != 0 &&
         connectivity.row_index_set().size() != connectivity.n_rows()))
      throw std::logic_error(
        "hierarchical_ordering: a square pattern storing every row");
    Graph graph;
    graph.row_start.reserve(connectivity.n_rows() + 1);
    graph.columns.reserve(connectivity.n_nonzero_elements());
    for (Index row = 0; row < connectivity.n_rows(); ++row)
      {
        if (connectivity.row_length(row) == 0)
          throw std::logic_error("hierarchical_ordering: an empty row");
        for (auto it = connectivity.begin(row); it != connectivity.end(row);
             ++it)
          graph.columns.push_back(it->column());
        graph.row_start.push_back(graph.columns.size());
      }

    const std::vector<Index> sequence = hierarchical_sequence(graph);
    std::vector<Index>       new_number(sequence.size());
    for (Index k = 0; k < sequence.size(); ++k)
      new_number[sequence[k]] = k;
    return new_number;
  }
} // namespace solver::geometry
