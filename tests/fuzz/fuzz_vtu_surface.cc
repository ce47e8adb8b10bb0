// Feeds VTU files to both surface readers: read_vtu_surface (any VTU:
// `heartloop render` and the replay draw saved runs) and read_surface_vtu
// (the exact inverse of our writer: saved states). VTK's XML parser is not
// instrumented; coverage guides through our checks of what VTK returns.
// Seeds: a surface written by write_surface_vtu and a hand-written ASCII
// VTU of a hexahedron, a tetrahedron, a quad and a triangle.
#include "solver/io/surface_vtu.h"
#include "solver/io/vtu_surface_reader.h"
#include "tests/fuzz/fuzz_support.h"

#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace
{
  const char ascii_vtu[] = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
 <UnstructuredGrid>
  <Piece NumberOfPoints="9" NumberOfCells="4">
   <PointData Scalars="u">
    <DataArray type="Float64" Name="u" format="ascii">0 1 2 3 4 5 6 7 8</DataArray>
    <DataArray type="Float64" Name="d" NumberOfComponents="3" format="ascii">
     0 0 0 1 0 0 0 1 0 0 0 1 1 1 0 1 0 1 0 1 1 1 1 1 2 2 2</DataArray>
   </PointData>
   <Points>
    <DataArray type="Float64" NumberOfComponents="3" format="ascii">
     0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1 2 0 0</DataArray>
   </Points>
   <Cells>
    <DataArray type="Int64" Name="connectivity" format="ascii">
     0 1 2 3 4 5 6 7 1 8 2 5 1 8 2 6 1 8 5</DataArray>
    <DataArray type="Int64" Name="offsets" format="ascii">8 12 16 19</DataArray>
    <DataArray type="UInt8" Name="types" format="ascii">12 10 9 5</DataArray>
   </Cells>
  </Piece>
 </UnstructuredGrid>
</VTKFile>
)";
} // namespace

extern "C" int
LLVMFuzzerInitialize(int *, char ***)
{
  fuzz_support::clean_scratch_at_exit();
  if (const fs::path seeds = fuzz_support::seed_folder(); !seeds.empty())
    {
      solver::io::QuadSurface surface;
      surface.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}};
      surface.quads  = {{{0, 1, 2, 3}}};
      surface.cell_data["boundary_id"] = {2};
      surface.point_scalars["u"]       = {0.5, -1, 1e-300, 3};
      surface.point_vectors["d"]       = std::vector<double>(12, 0.25);
      surface.time                     = 0.125;
      solver::io::write_surface_vtu(seeds / "written.vtu", surface);
      std::ofstream(seeds / "ascii_cells.vtu") << ascii_vtu;
      std::exit(0);
    }
  return 0;
}

extern "C" int
LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
  const fs::path file = fuzz_support::input_file("surface.vtu", data, size);
  try
    {
      const auto surface = solver::io::read_vtu_surface(file);
      // What the renderer relies on: every index within the points.
      for (const auto &triangle : surface.triangles)
        for (const unsigned v : triangle)
          if (v >= surface.points.size())
            std::abort();
      for (const auto &[name, values] : surface.point_data)
        if (values.size() !=
            surface.points.size() * surface.n_components.at(name))
          std::abort();
    }
  catch (const std::runtime_error &)
    {
      // the documented refusal
    }
  try
    {
      const auto surface = solver::io::read_surface_vtu(file);
      for (const auto &quad : surface.quads)
        for (const unsigned v : quad)
          if (v >= surface.points.size())
            std::abort();
    }
  catch (const std::runtime_error &)
    {
    }
  return 0;
}
