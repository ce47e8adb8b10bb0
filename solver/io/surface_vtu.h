// A quadrilateral surface with point and cell data as a VTK XML
// unstructured grid (.vtu), written with VTK and atomically.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace solver::io
{
  struct QuadSurface
  {
    std::vector<std::array<double, 3>>      points;
    std::vector<std::array<unsigned, 4>>    quads;
    std::map<std::string, std::vector<int>> cell_data; ///< one per quad
    /// One value per point (n_components = 1) or three (vectors, stored
    /// x0 y0 z0 x1 ...): the key says which.
    std::map<std::string, std::vector<double>> point_scalars;
    std::map<std::string, std::vector<double>> point_vectors;
    /// [s], stored as the field data "TimeValue" (ParaView shows it).
    std::optional<double> time;
  };

  /// Throws std::runtime_error naming the file if it cannot be written.
  void
  write_surface_vtu(const std::filesystem::path &file,
                    const QuadSurface           &surface);

  /// The inverse of write_surface_vtu(): the same numbers, exactly (doubles
  /// are stored in binary). Throws std::runtime_error naming the file if it
  /// is missing, unreadable or not a surface of quadrilaterals.
  QuadSurface
  read_surface_vtu(const std::filesystem::path &file);
} // namespace solver::io
