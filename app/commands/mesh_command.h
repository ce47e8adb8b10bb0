// heartloop mesh SCENE [--out DIR] [--set section/entry=value ...]
//                      [--write-tetrahedra FILE.vtu|.vtk]
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace app
{
  struct MeshOptions
  {
    std::string              scene_file;
    std::string              output_directory;
    std::vector<std::string> overrides;
    std::string              tetrahedra_file; ///< --write-tetrahedra
  };

  CLI::App *
  add_mesh_command(CLI::App &app, MeshOptions &options);

  /// Builds or reads the biventricular mesh of the scene; writes mesh.vtu,
  /// surface.vtu, mesh_report.json and images of the tagged surfaces; or,
  /// with --write-tetrahedra, the idealized geometry's tetrahedra alone.
  int
  mesh(const MeshOptions &options);
} // namespace app
