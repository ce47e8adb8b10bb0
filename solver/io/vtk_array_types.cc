// The same two steps as vtkXMLReader::CreateArray, without its reader.
#include "solver/io/vtk_array_types.h"

#include <vtkAbstractArray.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <stdexcept>
#include <string>

namespace solver::io
{
  namespace
  {
    /// The first DataArray (or Array) below @p element whose type VTK
    /// cannot create, or nullptr.
    vtkXMLDataElement *
    unknown_array_type(vtkXMLDataElement *element)
    {
      const std::string name = element->GetName() ? element->GetName() : "";
      if (name == "DataArray" || name == "Array")
        {
          int type = 0;
          if (element->GetWordTypeAttribute("type", type) == 0 ||
              vtkSmartPointer<vtkAbstractArray>::Take(
                vtkAbstractArray::CreateArray(type)) == nullptr)
            return element;
        }
      for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
        if (auto *found = unknown_array_type(element->GetNestedElement(i)))
          return found;
      return nullptr;
    }
  } // namespace

  void
  check_vtk_array_types(const std::filesystem::path &file)
  {
    vtkNew<vtkXMLDataParser> parser;
    parser->SetFileName(file.c_str());
    // Not XML: the reader says so, with VTK's message.
    if (parser->Parse() == 0 || parser->GetRootElement() == nullptr)
      return;
    if (auto *array = unknown_array_type(parser->GetRootElement()))
      {
        const char *type = array->GetAttribute("type");
        const char *name = array->GetAttribute("Name");
        throw std::runtime_error(file.string() +
                                 ": not a readable VTU file (array '" +
                                 (name ? name : "") + "' of unknown type '" +
                                 (type ? type : "") + "')");
      }
  }
} // namespace solver::io
