// The surface VTU (solver/io): a small quadrilateral surface with cell and
// point data written and read back exactly (the writer stores doubles in
// binary), the same file read as a renderer's triangle surface, and missing,
// damaged or foreign files refused with the file's name.
#include "solver/io/surface_vtu.h"
#include "solver/io/vtu_surface_reader.h"

#include "tests/support/temporary_folder.h"

#include <gtest/gtest.h>


#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

namespace
{
  namespace fs = std::filesystem;
  using solver::io::QuadSurface;

  /// This file's temporary folders.
  struct TemporaryFolder : test_support::TemporaryFolder
  {
    TemporaryFolder()
        : test_support::TemporaryFolder("io_test")
    {
    }
  };

  /// A 2 x 1 strip of quadrilaterals in 3D (6 points), not in a plane, with
  /// numbers that need all 17 digits, extremes and a negative zero.
  QuadSurface
  strip()
  {
    QuadSurface s;
    s.points                   = {{{0.0, 0.0, 0.0}},
                                  {{1.0 / 3, 0.0, 1e-300}},
                                  {{2.0 / 3, 0.0, -0.0}},
                                  {{0.0, M_PI, 0.1}},
                                  {{1.0 / 3, M_PI, std::nextafter(0.2, 1.0)}},
                                  {{2.0 / 3, M_PI, -1e300}}};
    s.quads                    = {{{0, 1, 4, 3}}, {{1, 2, 5, 4}}};
    s.cell_data["boundary_id"] = {4, 255};
    s.cell_data["other"]       = {-7, 2147483647};
    s.point_scalars["V"]       = {-85.23, 1.0 / 7, 0.0, -0.0, 1e-310, 42};
    s.point_scalars["Ca_i"]    = {1e-4, 2e-4, std::sqrt(2.0), 4, 5, 6};
    s.point_vectors["d"]       = {};
    for (unsigned i = 0; i < 18; ++i)
      s.point_vectors["d"].push_back(std::sin(1.0 + i) * 1e-3);
    s.time = 0.1 + 0.2; // 0.30000000000000004
    return s;
  }

  /// Bit-for-bit equal, so that -0 and 0 differ.
  void
  expect_same_doubles(const std::vector<double> &got,
                      const std::vector<double> &expected,
                      const std::string         &name)
  {
    ASSERT_EQ(got.size(), expected.size()) << name;
    for (std::size_t i = 0; i < got.size(); ++i)
      {
        EXPECT_EQ(got[i], expected[i]) << name << '[' << i << ']';
        EXPECT_EQ(std::signbit(got[i]), std::signbit(expected[i]))
          << name << '[' << i << ']';
      }
  }

  /// What the error of @p read for @p file says, or "" if it did not throw.
  template <typename Read>
  std::string
  error_of(const Read &read, const fs::path &file)
  {
    try
      {
        read(file);
      }
    catch (const std::runtime_error &error)
      {
        return error.what();
      }
    return "";
  }


  /// An ASCII VTU as other programs write them.
  std::string
  ascii_vtu(const std::vector<std::array<double, 3>> &points,
            const std::vector<std::vector<unsigned>> &cells,
            const std::vector<int>                   &types,
            const std::string                        &point_data)
  {
    std::ostringstream out;
    out.precision(17);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
           "byte_order=\"LittleEndian\">\n<UnstructuredGrid>\n"
        << "<Piece NumberOfPoints=\"" << points.size() << "\" NumberOfCells=\""
        << cells.size() << "\">\n"
        << "<PointData>\n"
        << point_data << "</PointData>\n"
        << "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
           "format=\"ascii\">\n";
    for (const auto &p : points)
      out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    out << "</DataArray></Points>\n<Cells>\n"
        << "<DataArray type=\"Int64\" Name=\"connectivity\" "
           "format=\"ascii\">\n";
    for (const auto &cell : cells)
      for (const unsigned i : cell)
        out << i << ' ';
    out << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" "
           "format=\"ascii\">\n";
    std::size_t offset = 0;
    for (const auto &cell : cells)
      out << (offset += cell.size()) << ' ';
    out << "\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" "
           "format=\"ascii\">\n";
    for (const int type : types)
      out << type << ' ';
    out << "\n</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n"
           "</VTKFile>\n";
    return out.str();
  }

  TEST(SurfaceVtu, RoundTripIsExact)
  {
    const TemporaryFolder folder;
    const fs::path        file    = folder.path() / "surface.vtu";
    const QuadSurface     written = strip();
    solver::io::write_surface_vtu(file, written);
    // Written atomically: no temporary left beside it.
    unsigned n_files = 0;
    for (const auto &entry : fs::directory_iterator(folder.path()))
      n_files += entry.is_regular_file();
    EXPECT_EQ(n_files, 1u);

    const QuadSurface read = solver::io::read_surface_vtu(file);
    ASSERT_EQ(read.points.size(), written.points.size());
    for (std::size_t i = 0; i < written.points.size(); ++i)
      expect_same_doubles({read.points[i].begin(), read.points[i].end()},
                          {written.points[i].begin(), written.points[i].end()},
                          "point " + std::to_string(i));
    EXPECT_EQ(read.quads, written.quads);
    EXPECT_EQ(read.cell_data, written.cell_data);
    ASSERT_EQ(read.point_scalars.size(), written.point_scalars.size());
    for (const auto &[name, values] : written.point_scalars)
      {
        ASSERT_TRUE(read.point_scalars.count(name)) << name;
        expect_same_doubles(read.point_scalars.at(name), values, name);
      }
    ASSERT_EQ(read.point_vectors.size(), 1u);
    expect_same_doubles(read.point_vectors.at("d"),
                        written.point_vectors.at("d"),
                        "d");
    ASSERT_TRUE(read.time.has_value());
    EXPECT_EQ(*read.time, 0.1 + 0.2);
  }

  TEST(SurfaceVtu, NoTimeNoFields)
  {
    const TemporaryFolder folder;
    const fs::path        file = folder.path() / "bare.vtu";
    QuadSurface           bare;
    bare.points = strip().points;
    bare.quads  = strip().quads;
    solver::io::write_surface_vtu(file, bare);
    const QuadSurface read = solver::io::read_surface_vtu(file);
    EXPECT_FALSE(read.time.has_value());
    EXPECT_TRUE(read.cell_data.empty());
    EXPECT_TRUE(read.point_scalars.empty());
    EXPECT_TRUE(read.point_vectors.empty());
    EXPECT_EQ(read.quads, bare.quads);
    // Writing again replaces the file.
    solver::io::write_surface_vtu(file, strip());
    EXPECT_TRUE(solver::io::read_surface_vtu(file).time.has_value());
  }

  TEST(SurfaceVtu, TriangleReaderSeesTheSameSurface)
  {
    const TemporaryFolder folder;
    const fs::path        file    = folder.path() / "surface.vtu";
    const QuadSurface     written = strip();
    solver::io::write_surface_vtu(file, written);
    const solver::io::TriangleSurface read = solver::io::read_vtu_surface(file);
    // Distinct points: kept, in order, with their data.
    ASSERT_EQ(read.points.size(), written.points.size());
    for (std::size_t i = 0; i < written.points.size(); ++i)
      for (unsigned c = 0; c < 3; ++c)
        EXPECT_EQ(read.points[i][c], written.points[i][c]);
    // Each quadrilateral as two triangles of its own points, a fan from
    // its first vertex in its order.
    ASSERT_EQ(read.triangles.size(), 4u);
    std::set<std::array<unsigned, 3>> triangles(read.triangles.begin(),
                                                read.triangles.end());
    for (const auto &q : written.quads)
      {
        EXPECT_TRUE(triangles.count({{q[0], q[1], q[2]}})) << q[0];
        EXPECT_TRUE(triangles.count({{q[0], q[2], q[3]}})) << q[0];
      }
    EXPECT_EQ(read.n_components.at("V"), 1u);
    EXPECT_EQ(read.n_components.at("d"), 3u);
    expect_same_doubles(read.point_data.at("V"),
                        written.point_scalars.at("V"),
                        "V");
    expect_same_doubles(read.point_data.at("d"),
                        written.point_vectors.at("d"),
                        "d");
  }

  TEST(SurfaceVtu, MissingFileNamesIt)
  {
    const TemporaryFolder folder;
    const fs::path        file = folder.path() / "absent.vtu";
    const std::string     quad_error =
      error_of([](const fs::path &f) { solver::io::read_surface_vtu(f); },
               file);
    EXPECT_NE(quad_error.find(file.string()), std::string::npos) << quad_error;
    EXPECT_NE(quad_error.find("no such file"), std::string::npos) << quad_error;
    const std::string triangle_error =
      error_of([](const fs::path &f) { solver::io::read_vtu_surface(f); },
               file);
    EXPECT_NE(triangle_error.find(file.string()), std::string::npos)
      << triangle_error;
    EXPECT_NE(triangle_error.find("not found"), std::string::npos)
      << triangle_error;
    // A folder is not a file.
    EXPECT_NE(
      error_of([](const fs::path &f) { solver::io::read_surface_vtu(f); },
               folder.path()),
      "");
  }

  /// A VTU of strip() in @p folder, cut in half (cut.vtu).
  fs::path
  cut_in_half(const fs::path &folder)
  {
    const fs::path whole = folder / "whole.vtu";
    solver::io::write_surface_vtu(whole, strip());
    std::string text;
    {
      std::ifstream in(whole, std::ios::binary);
      text.assign(std::istreambuf_iterator<char>(in),
                  std::istreambuf_iterator<char>());
    }
    const fs::path cut = folder / "cut.vtu";
    std::ofstream(cut, std::ios::binary) << text.substr(0, text.size() / 2);
    return cut;
  }

  TEST(SurfaceVtu, MalformedFilesNameIt)
  {
    const TemporaryFolder folder;
    // Not XML at all; a VTU cut in half.
    const fs::path garbage = folder.path() / "garbage.vtu";
    std::ofstream(garbage) << "this is not a VTK file\n";
    const fs::path cut = cut_in_half(folder.path());

    for (const fs::path &file : {garbage, cut})
      {
        const std::string quad_error =
          error_of([](const fs::path &f) { solver::io::read_surface_vtu(f); },
                   file);
        EXPECT_NE(quad_error.find(file.string()), std::string::npos)
          << file << ": " << quad_error;
        const std::string triangle_error =
          error_of([](const fs::path &f) { solver::io::read_vtu_surface(f); },
                   file);
        EXPECT_NE(triangle_error.find(file.string()), std::string::npos)
          << file << ": " << triangle_error;
      }
  }

  // VTK's own multi-line, coloured messages stay off the terminal; the
  // error names the file and says, on one line, what VTK found.
  TEST(SurfaceVtu, VtkMessagesBecomeOneLine)
  {
    const TemporaryFolder folder;
    const fs::path        cut = cut_in_half(folder.path());
    for (const bool quads : {true, false})
      {
        testing::internal::CaptureStderr();
        const std::string error =
          quads
            ? error_of(
                [](const fs::path &f) { solver::io::read_surface_vtu(f); }, cut)
            : error_of(
                [](const fs::path &f) { solver::io::read_vtu_surface(f); },
                cut);
        EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
        EXPECT_NE(error.find(cut.string()), std::string::npos) << error;
        EXPECT_NE(error.find("vtkXML"), std::string::npos) << error;
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
        EXPECT_EQ(error.find("0x"), std::string::npos) << error;
      }
  }

  // Connectivity is input too: a cell naming a point past the file's
  // points, or a hexahedron with four points, is refused by name.
  TEST(VtuSurfaceReader, ConnectivityPastThePointsIsRefused)
  {
    const std::vector<std::array<double, 3>> points = {{{0, 0, 0}},
                                                       {{1, 0, 0}},
                                                       {{0, 1, 0}},
                                                       {{0, 0, 1}}};
    const TemporaryFolder                    folder;
    const fs::path                           past = folder.path() / "past.vtu";
    std::ofstream(past) << ascii_vtu(points, {{0, 1, 2, 99}}, {10}, "");
    const std::string error =
      error_of([](const fs::path &f) { solver::io::read_vtu_surface(f); },
               past);
    EXPECT_NE(error.find(past.string() +
                         ": cell 0 refers to point 99, the file has 4 points"),
              std::string::npos)
      << error;

    const fs::path short_cell = folder.path() / "short.vtu";
    std::ofstream(short_cell) << ascii_vtu(points, {{0, 1, 2, 3}}, {12}, "");
    EXPECT_NE(
      error_of([](const fs::path &f) { solver::io::read_vtu_surface(f); },
               short_cell)
        .find("cell 0 of type 12 has 4 points, not 8"),
      std::string::npos);

    const fs::path quad = folder.path() / "quad_past.vtu";
    std::ofstream(quad) << ascii_vtu(points, {{0, 1, 2, 7}}, {9}, "");
    EXPECT_NE(
      error_of([](const fs::path &f) { solver::io::read_surface_vtu(f); }, quad)
        .find("cell 0 refers to point 7, the file has 4 points"),
      std::string::npos);
  }

  // Found by tests/fuzz/fuzz_vtu_surface.cc: VTK 9.1 dereferences a null
  // array for a field-data array of a type it does not know (a
  // segmentation fault); both readers refuse it first, naming the array.
  TEST(SurfaceVtu, ArrayOfUnknownTypeIsRefused)
  {
    const std::vector<std::array<double, 3>> points = {{{0, 0, 0}},
                                                       {{1, 0, 0}},
                                                       {{1, 1, 0}},
                                                       {{0, 1, 0}}};
    const TemporaryFolder                    folder;
    const fs::path    file = folder.path() / "float63.vtu";
    std::string       text = ascii_vtu(points, {{0, 1, 2, 3}}, {9}, "");
    const std::string grid = "<UnstructuredGrid>\n";
    text.insert(text.find(grid) + grid.size(),
                "<FieldData><DataArray type=\"Float63\" Name=\"TimeValue\" "
                "NumberOfTuples=\"1\" format=\"ascii\">0.125</DataArray>"
                "</FieldData>\n");
    std::ofstream(file) << text;
    for (const bool quads : {true, false})
      {
        const std::string error =
          quads ? error_of(
                    [](const fs::path &f) { solver::io::read_surface_vtu(f); },
                    file)
                : error_of(
                    [](const fs::path &f) { solver::io::read_vtu_surface(f); },
                    file);
        EXPECT_NE(error.find(file.string() + ": not a readable VTU file (array "
                                             "'TimeValue' of unknown type "
                                             "'Float63')"),
                  std::string::npos)
          << error;
      }
  }

  // Found by tests/fuzz/fuzz_vtu_surface.cc: an empty TimeValue array was
  // read at index 0 (a segmentation fault); refused by name.
  TEST(SurfaceVtu, EmptyTimeValueIsRefused)
  {
    const std::vector<std::array<double, 3>> points = {{{0, 0, 0}},
                                                       {{1, 0, 0}},
                                                       {{1, 1, 0}},
                                                       {{0, 1, 0}}};
    const TemporaryFolder                    folder;
    const fs::path    file = folder.path() / "empty_time.vtu";
    std::string       text = ascii_vtu(points, {{0, 1, 2, 3}}, {9}, "");
    const std::string grid = "<UnstructuredGrid>\n";
    text.insert(text.find(grid) + grid.size(),
                "<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" "
                "NumberOfTuples=\"0\" format=\"ascii\"></DataArray>"
                "</FieldData>\n");
    std::ofstream(file) << text;
    const std::string error =
      error_of([](const fs::path &f) { solver::io::read_surface_vtu(f); },
               file);
    EXPECT_NE(error.find(file.string() + ": field 'TimeValue' has no value"),
              std::string::npos)
      << error;
  }

  TEST(SurfaceVtu, UnwritableFileNamesIt)
  {
    const TemporaryFolder folder;
    const fs::path        file = folder.path() / "no_such_folder" / "s.vtu";
    try
      {
        solver::io::write_surface_vtu(file, strip());
        FAIL() << "wrote into a folder that does not exist";
      }
    catch (const std::runtime_error &error)
      {
        EXPECT_NE(std::string(error.what()).find(file.string()),
                  std::string::npos)
          << error.what();
      }
    EXPECT_FALSE(fs::exists(file.parent_path()));
  }

  TEST(VtuSurfaceReader, OuterSurfaceOfHexahedraWithDuplicatedPoints)
  {
    // Two unit cubes side by side along x, each with its own copies of its
    // vertices (as deal.II's DataOut writes them): 16 points, 12 distinct;
    // the shared face x = 1 is inside, the other 10 faces are the surface.
    std::vector<std::array<double, 3>> points;
    std::vector<std::vector<unsigned>> cells;
    for (const double x0 : {0.0, 1.0})
      {
        const double          x1 = x0 + 1;
        std::vector<unsigned> cell;
        for (const std::array<double, 3> &p :
             {std::array<double, 3>{{x0, 0, 0}},
              {{x1, 0, 0}},
              {{x1, 1, 0}},
              {{x0, 1, 0}},
              {{x0, 0, 1}},
              {{x1, 0, 1}},
              {{x1, 1, 1}},
              {{x0, 1, 1}}})
          {
            cell.push_back(static_cast<unsigned>(points.size()));
            points.push_back(p);
          }
        cells.push_back(cell);
      }
    const auto T = [](const std::array<double, 3> &p) {
      return p[0] + 10 * p[1] + 100 * p[2] + 1.0 / 3;
    };
    std::ostringstream data;
    data.precision(17);
    data << "<DataArray type=\"Float64\" Name=\"T\" format=\"ascii\">\n";
    for (const auto &p : points)
      data << T(p) << ' ';
    data << "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"u\" "
            "NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const auto &p : points)
      data << -p[0] << ' ' << 2 * p[1] << ' ' << p[2] << ' ';
    data << "\n</DataArray>\n";

    const TemporaryFolder folder;
    const fs::path        file = folder.path() / "hexahedra.vtu";
    std::ofstream(file) << ascii_vtu(points, cells, {12, 12}, data.str());
    const solver::io::TriangleSurface surface =
      solver::io::read_vtu_surface(file);

    ASSERT_EQ(surface.points.size(), 12u);
    ASSERT_EQ(surface.triangles.size(), 20u);
    EXPECT_EQ(surface.n_components.at("T"), 1u);
    EXPECT_EQ(surface.n_components.at("u"), 3u);
    ASSERT_EQ(surface.point_data.at("T").size(), 12u);
    ASSERT_EQ(surface.point_data.at("u").size(), 36u);
    for (std::size_t i = 0; i < surface.points.size(); ++i)
      {
        const auto &p = surface.points[i];
        EXPECT_EQ(surface.point_data.at("T")[i], T(p)) << i;
        EXPECT_EQ(surface.point_data.at("u")[3 * i], -p[0]) << i;
        EXPECT_EQ(surface.point_data.at("u")[3 * i + 1], 2 * p[1]) << i;
        for (std::size_t j = 0; j < i; ++j)
          EXPECT_NE(surface.points[j], p) << "not merged: " << i;
      }
    // Every triangle on the boundary of [0, 2] x [0, 1]^2, facing outwards,
    // and together they cover its area (2 * 1 * 4 + 1 * 1 * 2 = 10).
    double area = 0;
    for (const auto &t : surface.triangles)
      {
        const auto &a = surface.points[t[0]], &b = surface.points[t[1]],
                   &c = surface.points[t[2]];
        std::array<double, 3> n, centre;
        for (unsigned k = 0; k < 3; ++k)
          centre[k] = (a[k] + b[k] + c[k]) / 3;
        n[0] = (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]);
        n[1] = (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]);
        n[2] = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
        const double outwards = n[0] * (centre[0] - 1) +
                                n[1] * (centre[1] - 0.5) +
                                n[2] * (centre[2] - 0.5);
        EXPECT_GT(outwards, 0) << t[0] << ' ' << t[1] << ' ' << t[2];
        EXPECT_FALSE(centre[0] == 1 && centre[1] > 0 && centre[1] < 1 &&
                     centre[2] > 0 && centre[2] < 1)
          << "the inner face x = 1 is not surface";
        area += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      }
    EXPECT_NEAR(area, 10, 1e-12);

    // Not a surface of quadrilaterals: the quad reader refuses it.
    try
      {
        solver::io::read_surface_vtu(file);
        FAIL() << "hexahedra read as quadrilaterals";
      }
    catch (const std::runtime_error &error)
      {
        const std::string what = error.what();
        EXPECT_NE(what.find(file.string()), std::string::npos) << what;
        EXPECT_NE(what.find("cell 0 is not a quadrilateral"), std::string::npos)
          << what;
      }
  }

  TEST(SurfaceVtu, PointArrayOfTwoComponentsIsRefused)
  {
    const TemporaryFolder folder;
    const fs::path        file = folder.path() / "uv.vtu";
    std::ofstream(file) << ascii_vtu(
      {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}},
      {{0, 1, 2, 3}},
      {9},
      "<DataArray type=\"Float64\" Name=\"uv\" NumberOfComponents=\"2\" "
      "format=\"ascii\">0 0 1 0 1 1 0 1</DataArray>\n");
    // The triangle reader takes any array.
    EXPECT_EQ(solver::io::read_vtu_surface(file).n_components.at("uv"), 2u);
    const std::string error =
      error_of([](const fs::path &f) { solver::io::read_surface_vtu(f); },
               file);
    EXPECT_NE(error.find(file.string()), std::string::npos) << error;
    EXPECT_NE(error.find("'uv' has 2 components"), std::string::npos) << error;
  }
} // namespace
