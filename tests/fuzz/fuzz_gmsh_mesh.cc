// Feeds .msh files to BiventricleMesh::create with geometry/source = file:
// our entry point for a user's mesh. The file is read by libgmsh's own
// reader (gmsh::open, not instrumented: no coverage inside it); what is
// fuzzed is our use of what gmsh returns (nodes, hexahedra or tetrahedra,
// physical groups), the tetrahedral import (checks, tags, heart frame) and
// the deal.II triangulation built from it. Seeds:
// tests/cli/data/*.msh, a tagged unit cube and a tagged tetrahedron
// (format 2.2).
#include "solver/core/input_error.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/biventricle_parameters.h"
#include "tests/fuzz/fuzz_support.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>

#include <cstdint>
#include <fstream>

namespace fs = std::filesystem;

namespace
{
  /// The seeds' format and the four groups the parameters name by default.
  const char tagged_header[] = R"($MeshFormat
2.2 0 8
$EndMeshFormat
$PhysicalNames
4
2 1 "epicardium"
2 2 "lv endocardium"
2 3 "rv endocardium"
2 4 "base"
$EndPhysicalNames
)";

  /// One unit hexahedron, its six faces in the four groups the parameters
  /// name by default: a mesh the reader accepts (gmsh's own box meshes are
  /// half a megabyte, too slow an input).
  const char tagged_cube[] = R"($Nodes
8
1 0 0 1
2 1 0 1
3 1 1 1
4 0 1 1
5 0 0 0
6 1 0 0
7 1 1 0
8 0 1 0
$EndNodes
$Elements
7
1 5 2 9 1 5 6 7 8 1 2 3 4
2 3 2 1 1 5 8 7 6
3 3 2 1 1 5 6 2 1
4 3 2 1 1 6 7 3 2
5 3 2 2 2 7 8 4 3
6 3 2 3 3 8 5 1 4
7 3 2 4 4 1 2 3 4
$EndElements
)";

  /// One tetrahedron of heart size (mm), its four faces in the four
  /// groups: the tetrahedral path (checks, tags, heart frame; its
  /// endocardia close no cavity, so it is refused before the split).
  const char tagged_tetrahedron[] = R"($Nodes
4
1 0 0 0
2 80 0 0
3 0 80 0
4 0 0 -80
$EndNodes
$Elements
5
1 4 2 9 1 1 2 3 4
2 2 2 1 1 1 2 4
3 2 2 2 2 1 4 3
4 2 2 3 3 2 3 4
5 2 2 4 4 1 3 2
$EndElements
)";

  solver::geometry::BiventricleParameters
  file_parameters(const fs::path &file)
  {
    dealii::ParameterHandler prm;
    solver::geometry::BiventricleParameters::declare(prm);
    prm.enter_subsection("geometry");
    prm.set("source", "file");
    prm.set("mesh file", file.string());
    prm.leave_subsection();
    solver::geometry::BiventricleParameters parameters;
    parameters.parse(prm);
    return parameters;
  }
} // namespace

extern "C" int
LLVMFuzzerInitialize(int *argc, char ***argv)
{
  // deal.II here is built with MPI and p4est: the distributed
  // triangulation needs both, initialized once.
  static dealii::Utilities::MPI::MPI_InitFinalize mpi(*argc, *argv, 1);
  fuzz_support::clean_scratch_at_exit();
  if (const fs::path seeds = fuzz_support::seed_folder(); !seeds.empty())
    {
      std::ofstream(seeds / "tagged_cube.msh") << tagged_header << tagged_cube;
      std::ofstream(seeds / "tagged_tetrahedron.msh")
        << tagged_header << tagged_tetrahedron;
      std::exit(0);
    }
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const fs::path    file = fuzz_support::input_file("mesh.msh", data, size);
  static const auto parameters = file_parameters(file);
  try
    {
      dealii::parallel::distributed::Triangulation<3> triangulation(
        MPI_COMM_WORLD);
      solver::geometry::BiventricleMesh(parameters).create(triangulation);
    }
  catch (const solver::core::InputError &)
    {
      // the documented refusal
    }
  return 0;
}
