// A VTU's array types checked before VTK's reader sees them: VTK 9.1's
// vtkXMLReader dereferences a null array for a field-data DataArray of a
// type it does not know (type="Float63": a segmentation fault, found by
// tests/fuzz/fuzz_vtu_surface.cc).
#pragma once

#include <filesystem>

namespace solver::io
{
  /// Parses @p file with VTK's own XML parser and throws std::runtime_error
  /// naming the file if one of its DataArray elements has a type VTK cannot
  /// create an array of (a file that is not XML is left to the reader).
  void
  check_vtk_array_types(const std::filesystem::path &file);
} // namespace solver::io
