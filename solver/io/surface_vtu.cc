// VTK's XML writer (binary, zlib-compressed) into a temporary file that is
// renamed over the target, so a reader never sees half a file.
#include "solver/io/surface_vtu.h"

#include "solver/io/vtk_array_types.h"
#include "solver/io/vtk_messages.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <unistd.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace solver::io
{
  void
  write_surface_vtu(const std::filesystem::path &file,
                    const QuadSurface           &surface)
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (const auto &p : surface.points)
      points->InsertNextPoint(p.data());
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    grid->Allocate(static_cast<vtkIdType>(surface.quads.size()));
    for (const auto &quad : surface.quads)
      {
        const vtkIdType ids[4] = {quad[0], quad[1], quad[2], quad[3]};
        grid->InsertNextCell(VTK_QUAD, 4, ids);
      }
    for (const auto &[name, values] : surface.cell_data)
      {
        vtkNew<vtkIntArray> array;
        array->SetName(name.c_str());
        for (const int value : values)
          array->InsertNextValue(value);
        grid->GetCellData()->AddArray(array);
      }
    const auto add_points = [&](const auto &fields, const int n_components) {
      for (const auto &[name, values] : fields)
        {
          vtkNew<vtkDoubleArray> array;
          array->SetName(name.c_str());
          array->SetNumberOfComponents(n_components);
          for (const double value : values)
            array->InsertNextValue(value);
          grid->GetPointData()->AddArray(array);
        }
    };
    add_points(surface.point_scalars, 1);
    add_points(surface.point_vectors, 3);
    if (surface.time)
      {
        vtkNew<vtkDoubleArray> time;
        time->SetName("TimeValue");
        time->InsertNextValue(*surface.time);
        grid->GetFieldData()->AddArray(time);
      }

    const std::string temporary =
      file.string() + ".tmp" + std::to_string(::getpid());
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetFileName(temporary.c_str());
    writer->SetInputData(grid);
    writer->SetDataModeToBinary();
    if (writer->Write() != 1)
      {
        std::filesystem::remove(temporary);
        throw std::runtime_error(file.string() + ": cannot write VTU");
      }
    std::filesystem::rename(temporary, file);
  }

  QuadSurface
  read_surface_vtu(const std::filesystem::path &file)
  {
    const auto fail = [&](const std::string &what) {
      throw std::runtime_error(file.string() + ": " + what);
    };
    if (!std::filesystem::is_regular_file(file))
      fail("no such file");
    const VtkMessages vtk_messages;
    check_vtk_array_types(file);
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkUnstructuredGrid *grid = reader->GetOutput();
    if (reader->GetErrorCode() != 0 || grid == nullptr ||
        grid->GetPoints() == nullptr)
      fail(vtk_messages.explain("not a readable VTU"));

    QuadSurface surface;
    surface.points.resize(grid->GetNumberOfPoints());
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i)
      grid->GetPoint(i, surface.points[i].data());
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c)
      {
        if (grid->GetCellType(c) != VTK_QUAD)
          fail("cell " + std::to_string(c) + " is not a quadrilateral");
        const vtkIdType *ids = nullptr;
        vtkIdType        n   = 0;
        grid->GetCellPoints(c, n, ids);
        if (n != 4)
          fail("cell " + std::to_string(c) + " has " + std::to_string(n) +
               " points, not 4");
        for (vtkIdType k = 0; k < 4; ++k)
          if (ids[k] < 0 || ids[k] >= grid->GetNumberOfPoints())
            fail("cell " + std::to_string(c) + " refers to point " +
                 std::to_string(ids[k]) + ", the file has " +
                 std::to_string(grid->GetNumberOfPoints()) + " points");
        surface.quads.push_back({{static_cast<unsigned>(ids[0]),
                                  static_cast<unsigned>(ids[1]),
                                  static_cast<unsigned>(ids[2]),
                                  static_cast<unsigned>(ids[3])}});
      }
    vtkCellData *cells = grid->GetCellData();
    for (int a = 0; a < cells->GetNumberOfArrays(); ++a)
      {
        vtkDataArray *array = cells->GetArray(a);
        if (array == nullptr || array->GetName() == nullptr)
          continue;
        if (array->GetNumberOfTuples() != grid->GetNumberOfCells())
          fail(std::string("cell array '") + array->GetName() + "' has " +
               std::to_string(array->GetNumberOfTuples()) +
               " values, the file " + std::to_string(grid->GetNumberOfCells()) +
               " cells");
        auto &values = surface.cell_data[array->GetName()];
        for (vtkIdType c = 0; c < array->GetNumberOfTuples(); ++c)
          {
            // A value beyond an int would be undefined to convert.
            const double value = array->GetComponent(c, 0);
            if (!(std::abs(value) <= std::numeric_limits<int>::max()))
              fail(std::string("cell array '") + array->GetName() +
                   "' has a value that is not an integer id");
            values.push_back(static_cast<int>(value));
          }
      }
    vtkPointData *point_data = grid->GetPointData();
    for (int a = 0; a < point_data->GetNumberOfArrays(); ++a)
      {
        vtkDataArray *array = point_data->GetArray(a);
        if (array == nullptr || array->GetName() == nullptr)
          continue;
        if (array->GetNumberOfTuples() != grid->GetNumberOfPoints())
          fail(std::string("point array '") + array->GetName() + "' has " +
               std::to_string(array->GetNumberOfTuples()) +
               " values, the file " +
               std::to_string(grid->GetNumberOfPoints()) + " points");
        const int n = array->GetNumberOfComponents();
        if (n != 1 && n != 3)
          fail(std::string("point array '") + array->GetName() + "' has " +
               std::to_string(n) + " components (1 or 3 expected)");
        auto &values = n == 1 ? surface.point_scalars[array->GetName()]
                              : surface.point_vectors[array->GetName()];
        for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
          for (int k = 0; k < n; ++k)
            values.push_back(array->GetComponent(i, k));
      }
    if (vtkDataArray *time = grid->GetFieldData()->GetArray("TimeValue"))
      {
        // An empty array has no component 0 to read (a segmentation fault,
        // found by tests/fuzz/fuzz_vtu_surface.cc).
        if (time->GetNumberOfTuples() < 1 || time->GetNumberOfComponents() < 1)
          fail("field 'TimeValue' has no value");
        surface.time = time->GetComponent(0, 0);
      }
    return surface;
  }
} // namespace solver::io
