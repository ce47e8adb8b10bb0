// A tetrahedral mesh as VTK stores it (.vtu XML or legacy .vtk unstructured
// grid), read into plain arrays: the input of a user's own heart
// (docs/geometry.md, "A tetrahedral mesh of your own").
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace solver::io
{
  struct TetrahedralGrid
  {
    std::vector<double>   points;     ///< x y z per point, file units
    std::vector<unsigned> tetrahedra; ///< 4 point indices each
    std::vector<unsigned> triangles;  ///< 3 point indices each (tagged faces)
    /// The VTK cell id of each tetrahedron (from 0), for messages.
    std::vector<std::size_t> tetrahedron_cells;
    /// Cell arrays' first component on the triangles, in their order.
    std::map<std::string, std::vector<double>> triangle_data;
    /// Point arrays' first component.
    std::map<std::string, std::vector<double>> point_data;
    /// Quadratic tetrahedra or triangles, of which the vertices are used.
    std::size_t n_quadratic = 0;
    /// Cells that are neither (lines, vertices, hexahedra...).
    std::size_t n_other = 0;
  };

  /// Reads @p file as a VTK XML (.vtu) or legacy (.vtk) unstructured grid,
  /// by its extension. Throws std::runtime_error naming the file for a
  /// missing or unreadable file, a cell naming a point the file does not
  /// have, or an array whose length is not the number of cells or points.
  TetrahedralGrid
  read_tetrahedral_grid(const std::filesystem::path &file);

  /// Writes @p grid (its tetrahedra, then its triangles with the triangle
  /// arrays, and the point arrays; doubles in binary, so read back exactly)
  /// as .vtu or legacy .vtk by the extension of @p file, atomically. Throws
  /// std::runtime_error naming the file if it cannot be written.
  void
  write_tetrahedral_grid(const std::filesystem::path &file,
                         const TetrahedralGrid       &grid);
} // namespace solver::io
