// VTK's readers into plain arrays; VTK's messages into the one-line error.
#include "solver/io/tetrahedral_grid.h"

#include "solver/io/vtk_array_types.h"
#include "solver/io/vtk_messages.h"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridReader.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <unistd.h>

#include <functional>
#include <stdexcept>

namespace solver::io
{
  namespace
  {
    /// The first component of every named array of @p data whose length is
    /// @p n; @p kind names the data in a message.
    void
    copy_arrays(vtkFieldData                               *data,
                const vtkIdType                             n,
                const std::vector<vtkIdType>               &selection,
                std::map<std::string, std::vector<double>> &arrays,
                const std::string                          &kind,
                const std::function<void(std::string)>     &fail)
    {
      if (data == nullptr)
        return;
      for (int a = 0; a < data->GetNumberOfArrays(); ++a)
        {
          vtkDataArray *array = data->GetArray(a);
          if (array == nullptr || array->GetName() == nullptr)
            continue;
          if (array->GetNumberOfTuples() != n)
            fail(kind + " array '" + array->GetName() + "' has " +
                 std::to_string(array->GetNumberOfTuples()) + " values for " +
                 std::to_string(n));
          auto &values = arrays[array->GetName()];
          values.reserve(selection.size());
          for (const vtkIdType i : selection)
            values.push_back(array->GetComponent(i, 0));
        }
    }
  } // namespace

  TetrahedralGrid
  read_tetrahedral_grid(const std::filesystem::path &file)
  {
    const auto fail = [&](const std::string &what) {
      throw std::runtime_error(file.string() + ": " + what);
    };
    if (!std::filesystem::is_regular_file(file))
      fail("no such file");
    if (std::filesystem::file_size(file) == 0)
      fail("the file is empty");
    const VtkMessages                    vtk_messages;
    vtkSmartPointer<vtkUnstructuredGrid> grid;
    if (file.extension() == ".vtu")
      {
        check_vtk_array_types(file);
        vtkNew<vtkXMLUnstructuredGridReader> reader;
        reader->SetFileName(file.c_str());
        reader->Update();
        if (reader->GetErrorCode() == 0)
          grid = reader->GetOutput();
      }
    else
      {
        vtkNew<vtkUnstructuredGridReader> reader;
        reader->SetFileName(file.c_str());
        if (reader->IsFileUnstructuredGrid() == 0)
          fail(vtk_messages.explain(
            "not a legacy VTK file of an unstructured grid"));
        reader->Update();
        if (reader->GetErrorCode() == 0)
          grid = reader->GetOutput();
      }
    if (grid == nullptr || grid->GetPoints() == nullptr ||
        grid->GetNumberOfPoints() == 0)
      fail(vtk_messages.explain("not a readable unstructured grid, or no "
                                "points"));

    TetrahedralGrid result;
    const vtkIdType n_points = grid->GetNumberOfPoints();
    result.points.resize(3 * n_points);
    for (vtkIdType i = 0; i < n_points; ++i)
      grid->GetPoint(i, &result.points[3 * i]);

    std::vector<vtkIdType> triangle_cells, all_points(n_points);
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      {
        const int      type = grid->GetCellType(c);
        const unsigned n_vertices =
          type == VTK_TETRA || type == VTK_QUADRATIC_TETRA         ? 4
          : type == VTK_TRIANGLE || type == VTK_QUADRATIC_TRIANGLE ? 3
                                                                   : 0;
        if (n_vertices == 0)
          {
            ++result.n_other;
            continue;
          }
        const vtkIdType *ids = nullptr;
        vtkIdType        n   = 0;
        grid->GetCellPoints(c, n, ids);
        if (n < n_vertices)
          fail("cell " + std::to_string(c) + " has " + std::to_string(n) +
               " points, not " + std::to_string(n_vertices));
        if (type == VTK_QUADRATIC_TETRA || type == VTK_QUADRATIC_TRIANGLE)
          ++result.n_quadratic;
        auto &cells = n_vertices == 4 ? result.tetrahedra : result.triangles;
        for (unsigned k = 0; k < n_vertices; ++k)
          {
            if (ids[k] < 0 || ids[k] >= n_points)
              fail("cell " + std::to_string(c) + " refers to point " +
                   std::to_string(ids[k]) + ", the file has " +
                   std::to_string(n_points) + " points");
            cells.push_back(static_cast<unsigned>(ids[k]));
          }
        if (n_vertices == 3)
          triangle_cells.push_back(c);
        else
          result.tetrahedron_cells.push_back(c);
      }
    for (vtkIdType i = 0; i < n_points; ++i)
      all_points[i] = i;
    copy_arrays(grid->GetCellData(),
                grid->GetNumberOfCells(),
                triangle_cells,
                result.triangle_data,
                "cell",
                fail);
    copy_arrays(grid->GetPointData(),
                n_points,
                all_points,
                result.point_data,
                "point",
                fail);
    return result;
  }

  void
  write_tetrahedral_grid(const std::filesystem::path &file,
                         const TetrahedralGrid       &grid)
  {
    vtkNew<vtkUnstructuredGrid> vtk_grid;
    vtkNew<vtkPoints>           points;
    points->SetDataTypeToDouble();
    for (std::size_t i = 0; i < grid.points.size() / 3; ++i)
      points->InsertNextPoint(&grid.points[3 * i]);
    vtk_grid->SetPoints(points);
    const std::size_t n_tets = grid.tetrahedra.size() / 4;
    for (std::size_t t = 0; t < n_tets; ++t)
      {
        const vtkIdType ids[4] = {grid.tetrahedra[4 * t],
                                  grid.tetrahedra[4 * t + 1],
                                  grid.tetrahedra[4 * t + 2],
                                  grid.tetrahedra[4 * t + 3]};
        vtk_grid->InsertNextCell(VTK_TETRA, 4, ids);
      }
    for (std::size_t t = 0; t < grid.triangles.size() / 3; ++t)
      {
        const vtkIdType ids[3] = {grid.triangles[3 * t],
                                  grid.triangles[3 * t + 1],
                                  grid.triangles[3 * t + 2]};
        vtk_grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
      }
    for (const auto &[name, values] : grid.triangle_data)
      {
        vtkNew<vtkDoubleArray> array;
        array->SetName(name.c_str());
        array->SetNumberOfValues(vtk_grid->GetNumberOfCells());
        for (vtkIdType c = 0; c < vtk_grid->GetNumberOfCells(); ++c)
          array->SetValue(c, c < vtkIdType(n_tets) ? 0 : values[c - n_tets]);
        vtk_grid->GetCellData()->AddArray(array);
      }
    for (const auto &[name, values] : grid.point_data)
      {
        vtkNew<vtkDoubleArray> array;
        array->SetName(name.c_str());
        for (const double value : values)
          array->InsertNextValue(value);
        vtk_grid->GetPointData()->AddArray(array);
      }

    const std::string temporary =
      file.string() + ".tmp" + std::to_string(::getpid());
    int written = 0;
    if (file.extension() == ".vtu")
      {
        vtkNew<vtkXMLUnstructuredGridWriter> writer;
        writer->SetFileName(temporary.c_str());
        writer->SetInputData(vtk_grid);
        writer->SetDataModeToBinary();
        written = writer->Write();
      }
    else
      {
        vtkNew<vtkUnstructuredGridWriter> writer;
        writer->SetFileName(temporary.c_str());
        writer->SetInputData(vtk_grid);
        writer->SetFileTypeToBinary();
        written = writer->Write();
      }
    if (written != 1)
      {
        std::filesystem::remove(temporary);
        throw std::runtime_error(file.string() + ": cannot write the mesh");
      }
    std::filesystem::rename(temporary, file);
  }
} // namespace solver::io
