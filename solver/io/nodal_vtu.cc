#include "solver/io/nodal_vtu.h"

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace solver::io
{
  namespace
  {
    // deal.II numbers a hexahedron's vertices lexicographically (x fastest),
    // VTK_HEXAHEDRON counter-clockwise around the bottom face, then the top.
    constexpr std::array<unsigned, 8> vtk_from_dealii = {
      {0, 1, 3, 2, 4, 5, 7, 6}};
    constexpr std::uint8_t vtk_hexahedron = 12;

    // The arrays of a piece in the order they are appended; each is
    // preceded by its size in bytes (header_type UInt64).
    struct ArrayLayout
    {
      std::string   section; ///< PointData, Points or Cells
      std::string   attributes;
      std::uint64_t bytes;
    };

    std::vector<ArrayLayout>
    piece_arrays(const std::uint64_t            n_points,
                 const std::uint64_t            n_cells,
                 const std::vector<NodalField> &fields)
    {
      std::vector<ArrayLayout> arrays;
      for (const NodalField &field : fields)
        arrays.push_back({"PointData",
                          "type=\"Float32\" Name=\"" + field.name + "\"",
                          4 * n_points});
      arrays.push_back(
        {"Points", "type=\"Float32\" NumberOfComponents=\"3\"", 12 * n_points});
      arrays.push_back(
        {"Cells", "type=\"Int32\" Name=\"connectivity\"", 32 * n_cells});
      arrays.push_back(
        {"Cells", "type=\"Int32\" Name=\"offsets\"", 4 * n_cells});
      arrays.push_back({"Cells", "type=\"UInt8\" Name=\"types\"", n_cells});
      return arrays;
    }

    std::uint64_t
    piece_bytes(const std::uint64_t            n_points,
                const std::uint64_t            n_cells,
                const std::vector<NodalField> &fields)
    {
      std::uint64_t bytes = 0;
      for (const ArrayLayout &array : piece_arrays(n_points, n_cells, fields))
        bytes += sizeof(std::uint64_t) + array.bytes;
      return bytes;
    }

    template <typename T>
    void
    append(std::vector<char> &blob, const std::vector<T> &array)
    {
      const std::uint64_t bytes = array.size() * sizeof(T);
      const char         *size  = reinterpret_cast<const char *>(&bytes);
      blob.insert(blob.end(), size, size + sizeof(bytes));
      const char *data = reinterpret_cast<const char *>(array.data());
      blob.insert(blob.end(), data, data + bytes);
    }

    // The XML before the appended data: every rank's piece with the
    // offsets of its arrays (known from the counts alone).
    std::string
    xml_header(
      const std::vector<std::uint64_t> &counts, // n_points, n_cells per rank
      const std::vector<NodalField>    &fields)
    {
      std::ostringstream xml;
      xml << "<?xml version=\"1.0\"?>\n"
          << "<!-- heartloop: nodal fields, one piece per rank -->\n"
          << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
             "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
          << "<UnstructuredGrid>\n";
      std::uint64_t offset = 0;
      for (std::size_t r = 0; r < counts.size() / 2; ++r)
        {
          xml << "<Piece NumberOfPoints=\"" << counts[2 * r]
              << "\" NumberOfCells=\"" << counts[2 * r + 1] << "\">\n";
          std::string open;
          for (const ArrayLayout &array :
               piece_arrays(counts[2 * r], counts[2 * r + 1], fields))
            {
              if (array.section != open)
                {
                  if (!open.empty())
                    xml << "</" << open << ">\n";
                  open = array.section;
                  xml << "<" << open << ">\n";
                }
              xml << "<DataArray " << array.attributes
                  << " format=\"appended\" offset=\"" << offset << "\"/>\n";
              offset += sizeof(std::uint64_t) + array.bytes;
            }
          xml << "</" << open << ">\n</Piece>\n";
        }
      xml << "</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
      return xml.str();
    }

    // MPI_File_write_at takes an int count: large pieces in chunks.
    bool
    write_at(MPI_File      file,
             std::uint64_t offset,
             const char   *data,
             std::uint64_t bytes)
    {
      constexpr std::uint64_t chunk = std::uint64_t(1) << 30;
      while (bytes > 0)
        {
          const int  n = static_cast<int>(std::min(bytes, chunk));
          MPI_Status status;
          if (MPI_File_write_at(file,
                                static_cast<MPI_Offset>(offset),
                                data,
                                n,
                                MPI_CHAR,
                                &status) != MPI_SUCCESS)
            return false;
          offset += n;
          data += n;
          bytes -= n;
        }
      return true;
    }
  } // namespace

  void
  write_nodal_vtu(const dealii::DoFHandler<3>   &dofs,
                  const std::vector<NodalField> &fields,
                  const std::string             &path)
  {
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
                  "the VTU is declared LittleEndian");
    const MPI_Comm communicator = dofs.get_triangulation().get_communicator();
    if (dofs.get_fe().n_components() != 1 ||
        dofs.get_fe().n_dofs_per_cell() != 8)
      throw std::runtime_error(path +
                               ": write_nodal_vtu needs a scalar FE_Q(1)");

    // The nodes of the owned cells, numbered in the order first met.
    const dealii::IndexSet relevant =
      dealii::DoFTools::extract_locally_relevant_dofs(dofs);
    constexpr std::int32_t    unset = -1;
    std::vector<std::int32_t> local_of(relevant.n_elements(), unset);
    std::vector<dealii::types::global_dof_index> node_dof;
    std::vector<float>                           points;
    std::vector<std::int32_t>                    connectivity;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned v : vtk_from_dealii)
          {
            const auto    dof   = cell->vertex_dof_index(v, 0);
            std::int32_t &local = local_of[relevant.index_within_set(dof)];
            if (local == unset)
              {
                local = static_cast<std::int32_t>(node_dof.size());
                node_dof.push_back(dof);
                for (unsigned d = 0; d < 3; ++d)
                  points.push_back(static_cast<float>(cell->vertex(v)[d]));
              }
            connectivity.push_back(local);
          }
    const std::uint64_t n_points = node_dof.size();
    const std::uint64_t n_cells  = connectivity.size() / 8;
    if (connectivity.size() > std::numeric_limits<std::int32_t>::max())
      throw std::runtime_error(
        path + ": too many cells on one rank for Int32 offsets");

    std::vector<char> blob;
    blob.reserve(piece_bytes(n_points, n_cells, fields));
    unsigned unghosted = 0; // 1 + the first field without a value at a node
    for (std::size_t f = 0; f < fields.size(); ++f)
      {
        const auto        &vector = fields[f].values->trilinos_vector();
        std::vector<float> values(n_points);
        for (std::uint64_t p = 0; p < n_points && unghosted == 0; ++p)
          {
            const int lid = vector.Map().LID(
              static_cast<dealii::TrilinosWrappers::types::int_type>(
                node_dof[p]));
            if (lid < 0)
              unghosted = f + 1;
            else
              values[p] = static_cast<float>(vector[0][lid]);
          }
        append(blob, values);
      }
    // Every rank refuses, before any collective write.
    unghosted = dealii::Utilities::MPI::max(unghosted, communicator);
    if (unghosted > 0)
      throw std::runtime_error(
        path + ": the field " + fields[unghosted - 1].name +
        " is not ghosted on the nodes of the owned cells");
    append(blob, points);
    append(blob, connectivity);
    std::vector<std::int32_t> offsets(n_cells);
    for (std::uint64_t c = 0; c < n_cells; ++c)
      offsets[c] = static_cast<std::int32_t>(8 * (c + 1));
    append(blob, offsets);
    append(blob, std::vector<std::uint8_t>(n_cells, vtk_hexahedron));

    // Where each rank's piece goes: after rank 0's XML, in rank order.
    const std::uint64_t mine[2] = {n_points, n_cells};
    const unsigned      n_ranks =
      dealii::Utilities::MPI::n_mpi_processes(communicator);
    std::vector<std::uint64_t> counts(2 * n_ranks);
    MPI_Allgather(
      mine, 2, MPI_UINT64_T, counts.data(), 2, MPI_UINT64_T, communicator);
    const std::string header = xml_header(counts, fields);
    const unsigned    rank =
      dealii::Utilities::MPI::this_mpi_process(communicator);
    std::uint64_t start = header.size(), end = header.size();
    for (unsigned r = 0; r < n_ranks; ++r)
      {
        const std::uint64_t bytes =
          piece_bytes(counts[2 * r], counts[2 * r + 1], fields);
        if (r < rank)
          start += bytes;
        end += bytes;
      }
    if (blob.size() != piece_bytes(n_points, n_cells, fields))
      throw std::logic_error("write_nodal_vtu: piece size mismatch");

    const std::string footer    = "\n</AppendedData>\n</VTKFile>\n";
    const std::string temporary = path + ".partial";
    MPI_File          file;
    bool              written = MPI_File_open(communicator,
                                 temporary.c_str(),
                                 MPI_MODE_CREATE | MPI_MODE_WRONLY,
                                 MPI_INFO_NULL,
                                 &file) == MPI_SUCCESS;
    if (written)
      {
        written = MPI_File_set_size(file, 0) == MPI_SUCCESS;
        written = written && write_at(file, start, blob.data(), blob.size());
        if (rank == 0)
          written = written &&
                    write_at(file, 0, header.data(), header.size()) &&
                    write_at(file, end, footer.data(), footer.size());
        written = (MPI_File_close(&file) == MPI_SUCCESS) && written;
      }
    const bool everywhere =
      dealii::Utilities::MPI::min(written ? 1 : 0, communicator) == 1;
    if (everywhere && rank == 0)
      std::filesystem::rename(temporary, path);
    MPI_Barrier(communicator);
    if (!everywhere)
      {
        if (rank == 0)
          std::filesystem::remove(temporary);
        throw std::runtime_error(path +
                                 ": cannot write the VTU (MPI-IO failed)");
      }
  }
} // namespace solver::io
