// vtkXMLUnstructuredGridReader, then our own outer-face extraction: points
// are merged by coordinates first, because deal.II's DataOut writes every
// cell with its own copies of its vertices (so VTK's surface filter would
// return every face of every cell).
#include "solver/io/vtu_surface_reader.h"

#include "solver/io/vtk_array_types.h"
#include "solver/io/vtk_messages.h"

#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace solver::io
{
  namespace
  {
    using Face = std::vector<unsigned>; // merged point ids, in cell order

    /// The number of points of a cell type read here; 0: not drawn.
    std::size_t
    points_of(const int type)
    {
      switch (type)
        {
          case VTK_HEXAHEDRON:
            return 8;
          case VTK_TETRA:
          case VTK_QUAD:
            return 4;
          case VTK_TRIANGLE:
            return 3;
          default:
            return 0;
        }
    }

    /// Faces of a cell as VTK numbers its points.
    std::vector<Face>
    faces_of(const int type, const std::vector<unsigned> &p)
    {
      switch (type)
        {
          case VTK_HEXAHEDRON:
            return {{p[0], p[3], p[2], p[1]},
                    {p[4], p[5], p[6], p[7]},
                    {p[0], p[1], p[5], p[4]},
                    {p[1], p[2], p[6], p[5]},
                    {p[2], p[3], p[7], p[6]},
                    {p[3], p[0], p[4], p[7]}};
          case VTK_TETRA:
            return {{p[0], p[2], p[1]},
                    {p[0], p[1], p[3]},
                    {p[1], p[2], p[3]},
                    {p[0], p[3], p[2]}};
          case VTK_QUAD:
          case VTK_TRIANGLE:
            return {p};
          default:
            return {};
        }
    }
  } // namespace

  TriangleSurface
  read_vtu_surface(const std::filesystem::path &file)
  {
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
      throw std::runtime_error(file.string() + ": file not found");
    const VtkMessages                    vtk_messages;
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    if (reader->CanReadFile(file.c_str()) == 0)
      throw std::runtime_error(file.string() + ": not a readable VTU file");
    check_vtk_array_types(file);
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkUnstructuredGrid *grid = reader->GetOutput();
    // VTK also complains about files it reads well (information keys it
    // does not know), so its messages explain a failure, not define one.
    if (reader->GetErrorCode() != 0 || grid == nullptr ||
        (grid->GetNumberOfCells() == 0 && !vtk_messages.first().empty()))
      throw std::runtime_error(
        vtk_messages.explain(file.string() + ": not a readable VTU file"));
    if (grid->GetNumberOfCells() == 0)
      throw std::runtime_error(file.string() + ": no cells to draw");

    // 1. Merge points with equal coordinates; keep the first's data.
    TriangleSurface                           result;
    std::map<std::array<double, 3>, unsigned> merged;
    std::vector<unsigned>  merged_id(grid->GetNumberOfPoints());
    std::vector<vtkIdType> first_of;
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
      {
        std::array<double, 3> x;
        grid->GetPoint(i, x.data());
        const auto [at, inserted] =
          merged.emplace(x, static_cast<unsigned>(result.points.size()));
        if (inserted)
          {
            result.points.push_back(x);
            first_of.push_back(i);
          }
        merged_id[i] = at->second;
      }

    // 2. Faces that belong to one cell only, oriented away from its centre.
    std::map<Face, std::pair<unsigned, Face>>
      count; // sorted -> (uses, oriented)
    // A file is input: its connectivity is checked before it is followed.
    const vtkIdType n_points = grid->GetNumberOfPoints();
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      {
        const int         type     = grid->GetCellType(c);
        const std::size_t expected = points_of(type);
        vtkIdType         n_ids    = 0;
        const vtkIdType  *ids      = nullptr;
        grid->GetCellPoints(c, n_ids, ids);
        if (expected == 0)
          continue;
        if (static_cast<std::size_t>(n_ids) != expected)
          throw std::runtime_error(
            file.string() + ": cell " + std::to_string(c) + " of type " +
            std::to_string(type) + " has " + std::to_string(n_ids) +
            " points, not " + std::to_string(expected));
        std::vector<unsigned> p;
        for (vtkIdType k = 0; k < n_ids; ++k)
          {
            if (ids[k] < 0 || ids[k] >= n_points)
              throw std::runtime_error(
                file.string() + ": cell " + std::to_string(c) +
                " refers to point " + std::to_string(ids[k]) +
                ", the file has " + std::to_string(n_points) + " points");
            p.push_back(merged_id[ids[k]]);
          }
        for (const Face &face : faces_of(type, p))
          {
            Face key = face;
            std::sort(key.begin(), key.end());
            auto &entry = count[key];
            if (entry.first++ == 0)
              entry.second = face;
          }
      }
    for (const auto &[key, entry] : count)
      if (entry.first == 1)
        for (std::size_t k = 1; k + 1 < entry.second.size(); ++k)
          result.triangles.push_back(
            {{entry.second[0], entry.second[k], entry.second[k + 1]}});

    // 3. Point arrays at the merged points.
    vtkPointData *data = grid->GetPointData();
    for (int a = 0; a < data->GetNumberOfArrays(); ++a)
      {
        vtkDataArray *array = data->GetArray(a);
        if (array == nullptr || array->GetName() == nullptr)
          continue;
        if (array->GetNumberOfTuples() != n_points)
          throw std::runtime_error(
            file.string() + ": point array '" + array->GetName() + "' has " +
            std::to_string(array->GetNumberOfTuples()) + " values, the file " +
            std::to_string(n_points) + " points");
        const unsigned components =
          static_cast<unsigned>(array->GetNumberOfComponents());
        result.n_components[array->GetName()] = components;
        auto &values = result.point_data[array->GetName()];
        values.reserve(components * result.points.size());
        for (const vtkIdType i : first_of)
          for (unsigned c = 0; c < components; ++c)
            values.push_back(array->GetComponent(i, static_cast<int>(c)));
      }
    return result;
  }
} // namespace solver::io
