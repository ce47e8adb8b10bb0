// Tetrahedral hearts the tests make themselves: the idealized biventricle as
// the tetrahedra gmsh splits, moved, scaled or perturbed, written as a user's
// file (docs/geometry.md, "A tetrahedral mesh of your own").
#pragma once

#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/biventricle_parameters.h"
#include "solver/io/tetrahedral_grid.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <unistd.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>

namespace tetrahedral_heart
{
  using Matrix = std::array<std::array<double, 3>, 3>;

  /// The default geometry with @p values set in its subsection, and the
  /// tetrahedra of @p mesh_size mm.
  inline solver::geometry::BiventricleParameters
  parameters_with(const std::map<std::string, std::string> &values,
                  const double                              mesh_size = 10)
  {
    dealii::ParameterHandler prm;
    solver::geometry::BiventricleParameters::declare(prm);
    prm.enter_subsection("geometry");
    prm.set("mesh size", std::to_string(mesh_size));
    for (const auto &[entry, value] : values)
      prm.set(entry, value);
    prm.leave_subsection();
    solver::geometry::BiventricleParameters p;
    p.parse(prm);
    return p;
  }

  /// A file in this run's scratch folder (the same on every rank; a
  /// collective call).
  inline std::filesystem::path
  scratch_file(const std::string &name)
  {
    const auto folder = std::filesystem::temp_directory_path() /
                        ("heartloop_tetrahedra_" +
                         std::to_string(dealii::Utilities::MPI::broadcast(
                           MPI_COMM_WORLD, int(::getpid()), 0)));
    std::filesystem::create_directories(folder);
    return folder / name;
  }

  /// An arbitrary rotation: about (1, 2, 3) by 2 rad.
  inline Matrix
  rotation()
  {
    const double n    = std::sqrt(14.0);
    const double k[3] = {1 / n, 2 / n, 3 / n};
    const double c = std::cos(2.0), s = std::sin(2.0);
    Matrix       r;
    for (unsigned i = 0; i < 3; ++i)
      for (unsigned j = 0; j < 3; ++j)
        r[i][j] = (i == j ? c : 0) + (1 - c) * k[i] * k[j];
    r[0][1] -= s * k[2], r[1][0] += s * k[2];
    r[0][2] += s * k[1], r[2][0] -= s * k[1];
    r[1][2] -= s * k[0], r[2][1] += s * k[0];
    return r;
  }

  /// The idealized tetrahedra of @p mesh_size mm, in mm (written once, on
  /// rank 0, and read on every rank).
  inline solver::io::TetrahedralGrid
  idealized_tetrahedra(const double mesh_size = 10)
  {
    const auto file =
      scratch_file("idealized_" + std::to_string(int(mesh_size)) + ".vtu");
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0 &&
        !std::filesystem::exists(file))
      solver::geometry::write_idealized_tetrahedra(parameters_with({},
                                                                   mesh_size),
                                                   file);
    MPI_Barrier(MPI_COMM_WORLD);
    return solver::io::read_tetrahedral_grid(file);
  }

  /// @p grid's points x -> scale R x.
  inline void
  transform(solver::io::TetrahedralGrid &grid, const Matrix &r, double scale)
  {
    for (std::size_t i = 0; i < grid.points.size(); i += 3)
      {
        const double x[3] = {grid.points[i],
                             grid.points[i + 1],
                             grid.points[i + 2]};
        for (unsigned d = 0; d < 3; ++d)
          grid.points[i + d] =
            scale * (r[d][0] * x[0] + r[d][1] * x[1] + r[d][2] * x[2]);
      }
  }

  /**
   * A smooth random shape (seeded, the same on every machine): each point
   * moved by three sine waves of 50 to 90 mm wavelength and 1.5 mm amplitude
   * per direction, the move along z fading to zero at the basal plane
   * z = @p base_height (mm) so the base stays a plane, as an imaged heart
   * cut at its valves.
   */
  inline void
  perturb(solver::io::TetrahedralGrid &grid, const double base_height = 10)
  {
    std::mt19937 random(2026);
    const auto   uniform = [&](double lo, double hi) {
      return lo + (hi - lo) * (random() / 4294967296.0);
    };
    std::array<std::array<double, 5>, 9> waves; // direction, phase, amplitude
    for (auto &w : waves)
      {
        const double length = uniform(50, 90), theta = uniform(0, M_PI),
                     phi = uniform(0, 2 * M_PI);
        w = {{2 * M_PI / length * std::sin(theta) * std::cos(phi),
              2 * M_PI / length * std::sin(theta) * std::sin(phi),
              2 * M_PI / length * std::cos(theta),
              uniform(0, 2 * M_PI),
              1.5}};
      }
    for (std::size_t i = 0; i < grid.points.size(); i += 3)
      {
        const double *x = &grid.points[i];
        double        u[3]{};
        for (unsigned k = 0; k < waves.size(); ++k)
          {
            const auto &w = waves[k];
            u[k / 3] +=
              w[4] * std::sin(w[0] * x[0] + w[1] * x[1] + w[2] * x[2] + w[3]);
          }
        u[2] *= (base_height - x[2]) / 90;
        for (unsigned d = 0; d < 3; ++d)
          grid.points[i + d] += u[d];
      }
  }

  /// Writes @p grid on rank 0 as @p name (.vtu or .vtk); its path.
  inline std::string
  written(const solver::io::TetrahedralGrid &grid, const std::string &name)
  {
    const auto file = scratch_file(name);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      solver::io::write_tetrahedral_grid(file, grid);
    MPI_Barrier(MPI_COMM_WORLD);
    return file;
  }

  /// Writes @p grid's tetrahedra and triangles on rank 0 as a gmsh 2.2
  /// ASCII .msh, the triangles in the physical groups @p triangle_tags with
  /// @p names; its path.
  inline std::string
  written_msh22(const solver::io::TetrahedralGrid &grid,
                const std::vector<int>            &triangle_tags,
                const std::map<int, std::string>  &names,
                const std::string                 &name)
  {
    const auto file = scratch_file(name);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      {
        std::ofstream out(file);
        out.precision(17);
        out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
        if (!names.empty())
          {
            out << "$PhysicalNames\n" << names.size() << '\n';
            for (const auto &[tag, group] : names)
              out << "2 " << tag << " \"" << group << "\"\n";
            out << "$EndPhysicalNames\n";
          }
        out << "$Nodes\n" << grid.points.size() / 3 << '\n';
        for (std::size_t i = 0; i < grid.points.size() / 3; ++i)
          out << i + 1 << ' ' << grid.points[3 * i] << ' '
              << grid.points[3 * i + 1] << ' ' << grid.points[3 * i + 2]
              << '\n';
        const std::size_t n_tets = grid.tetrahedra.size() / 4,
                          n_tris = grid.triangles.size() / 3;
        out << "$EndNodes\n$Elements\n" << n_tets + n_tris << '\n';
        std::size_t element = 0;
        for (std::size_t t = 0; t < n_tris; ++t)
          out << ++element << " 2 2 " << triangle_tags[t] << ' '
              << triangle_tags[t] << ' ' << grid.triangles[3 * t] + 1 << ' '
              << grid.triangles[3 * t + 1] + 1 << ' '
              << grid.triangles[3 * t + 2] + 1 << '\n';
        for (std::size_t t = 0; t < n_tets; ++t)
          out << ++element << " 4 2 100 100 " << grid.tetrahedra[4 * t] + 1
              << ' ' << grid.tetrahedra[4 * t + 1] + 1 << ' '
              << grid.tetrahedra[4 * t + 2] + 1 << ' '
              << grid.tetrahedra[4 * t + 3] + 1 << '\n';
        out << "$EndElements\n";
      }
    MPI_Barrier(MPI_COMM_WORLD);
    return file;
  }
} // namespace tetrahedral_heart
