// gmsh on rank 0 (a user's file in a child process), broadcast, deal.II
// triangulation, boundary ids.
#include "solver/geometry/biventricle_mesh.h"

#include "solver/core/input_error.h"
#include "solver/core/units.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/tetrahedral_import.h"
#include "solver/io/tetrahedral_grid.h"

#include <deal.II/base/mpi.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>

#include <gmsh.h>

#include <boost/serialization/array.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>

namespace solver::geometry
{
  namespace
  {
    using dealii::Point;

    /// The mesh as plain arrays, in mm, hexahedra in deal.II vertex order.
    struct RawMesh
    {
      std::vector<double>   coordinates;
      std::vector<unsigned> hexahedra;
      std::vector<unsigned> tagged_quads; ///< 4 vertices each
      std::vector<unsigned> quad_ids;
      std::string           error; ///< "entry|message" from rank 0
      /// A file of tetrahedra, as read; imported after the reading process.
      TetrahedralMesh tetrahedral;
      bool            imported = false; ///< a file of tetrahedra, imported
      ImportReport    report;

      template <class Archive>
      void
      serialize(Archive &archive, const unsigned)
      {
        archive &coordinates &hexahedra &tagged_quads &quad_ids &error
          &tetrahedral &imported &report;
      }
    };

    // gmsh numbers a hexahedron's bottom face 0-3 counter-clockwise, then the
    // top face 4-7; deal.II numbers vertices lexicographically.
    constexpr std::array<unsigned, 8> gmsh_to_dealii = {
      {0, 1, 3, 2, 4, 5, 7, 6}};

    class GmshSession
    {
    public:
      GmshSession()
      {
        gmsh::initialize();
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::option::setNumber("General.Verbosity", 1);
      }
      ~GmshSession()
      {
        gmsh::finalize();
      }
    };

    int
    add_ellipsoid(const Ellipsoid &e)
    {
      const int tag = gmsh::model::occ::addSphere(e.centre_x, 0, 0, 1);
      gmsh::model::occ::dilate(
        {{3, tag}}, e.centre_x, 0, 0, e.radius_x, e.radius_y, e.radius_z);
      return tag;
    }

    /// The idealized geometry meshed by gmsh, in hexahedra (tetrahedra
    /// split) or in the tetrahedra before the split.
    void
    build_idealized(const BiventricleParameters &p, const bool hexahedra = true)
    {
      namespace occ = gmsh::model::occ;
      gmsh::model::add("biventricle");
      const int lv_epi  = add_ellipsoid(p.lv_epicardium);
      const int lv_endo = add_ellipsoid(p.lv_endocardium);
      const int rv_epi  = add_ellipsoid(p.rv_epicardium);
      const int rv_endo = add_ellipsoid(p.rv_endocardium);

      gmsh::vectorpair              rv_cavity, outer, myocardium, truncated;
      std::vector<gmsh::vectorpair> map;
      // The RV cavity stops at the LV epicardium: the septum is LV wall.
      occ::cut({{3, rv_endo}}, {{3, lv_epi}}, rv_cavity, map, -1, true, false);
      occ::fuse({{3, lv_epi}}, {{3, rv_epi}}, outer, map);
      gmsh::vectorpair cavities = {{3, lv_endo}};
      cavities.insert(cavities.end(), rv_cavity.begin(), rv_cavity.end());
      occ::cut(outer, cavities, myocardium, map);
      const double big = 10 * std::max({p.lv_epicardium.radius_z,
                                        p.rv_epicardium.radius_x,
                                        p.rv_epicardium.radius_y});
      const int    above =
        occ::addBox(-big, -big, p.base_height, 2 * big, 2 * big, big);
      occ::cut(myocardium, {{3, above}}, truncated, map);
      occ::synchronize();

      gmsh::option::setNumber("Mesh.MeshSizeMin", p.mesh_size);
      gmsh::option::setNumber("Mesh.MeshSizeMax", p.mesh_size);
      if (hexahedra)
        gmsh::option::setNumber("Mesh.SubdivisionAlgorithm",
                                2); // all hexahedra
      // New nodes at straight midpoints: projecting them onto the curved
      // walls tangles hexahedra where the wall is thin.
      gmsh::option::setNumber("Mesh.SecondOrderLinear", 1);
      gmsh::model::mesh::generate(3);
    }

    /// Nodes and hexahedra of the current gmsh model; node tags -> indices.
    void
    extract_volume(RawMesh                         &mesh,
                   std::map<std::size_t, unsigned> &index_of,
                   const double                     scale)
    {
      std::vector<std::size_t> node_tags;
      std::vector<double>      xyz, parametric;
      gmsh::model::mesh::getNodes(
        node_tags, xyz, parametric, -1, -1, false, false);
      for (std::size_t i = 0; i < node_tags.size(); ++i)
        {
          index_of[node_tags[i]] = static_cast<unsigned>(i);
          for (unsigned d = 0; d < 3; ++d)
            {
              // gmsh reads "nan" and "inf" as numbers; a mesh of them would
              // run on as NaN and report every volume as null.
              const double x = scale * xyz[3 * i + d];
              if (!std::isfinite(x))
                throw core::InputError("geometry/mesh file",
                                       "node " + std::to_string(node_tags[i]) +
                                         " has a non-finite coordinate");
              mesh.coordinates.push_back(x);
            }
        }
      std::vector<std::size_t> element_tags, element_nodes;
      gmsh::model::mesh::getElementsByType(5, element_tags, element_nodes);
      for (std::size_t e = 0; e < element_tags.size(); ++e)
        for (const unsigned v : gmsh_to_dealii)
          mesh.hexahedra.push_back(index_of.at(element_nodes[8 * e + v]));
    }

    /// "msh 2.2", "msh 4.1", ...: the version line of the file's header.
    std::string
    msh_format(const std::string &file)
    {
      std::ifstream in(file);
      std::string   header, version;
      in >> header >> version;
      return header == "$MeshFormat" ? "msh " + version : "msh";
    }

    /// The tetrahedra, triangles and physical groups of the gmsh model.
    void
    extract_tetrahedra(TetrahedralMesh &mesh)
    {
      std::vector<std::size_t> node_tags;
      std::vector<double>      xyz, parametric;
      gmsh::model::mesh::getNodes(
        node_tags, xyz, parametric, -1, -1, false, false);
      std::map<std::size_t, unsigned> index_of;
      for (std::size_t i = 0; i < node_tags.size(); ++i)
        index_of[node_tags[i]] = static_cast<unsigned>(i);
      mesh.points        = xyz;
      mesh.point_numbers = node_tags;
      // Linear and quadratic tetrahedra (gmsh types 4, 11) and triangles
      // (2, 9): the corners come first.
      for (const auto &[type, n_nodes, n_corners] :
           {std::tuple{4, 4u, 4u}, {11, 10u, 4u}})
        {
          std::vector<std::size_t> tags, nodes;
          gmsh::model::mesh::getElementsByType(type, tags, nodes);
          for (std::size_t e = 0; e < tags.size(); ++e)
            {
              for (unsigned v = 0; v < n_corners; ++v)
                mesh.tetrahedra.push_back(index_of.at(nodes[n_nodes * e + v]));
              mesh.tetrahedron_numbers.push_back(tags[e]);
            }
          if (type == 11)
            mesh.n_quadratic += tags.size();
        }
      gmsh::vectorpair groups;
      gmsh::model::getPhysicalGroups(groups, 2);
      for (const auto &[dim, group] : groups)
        {
          std::string name;
          gmsh::model::getPhysicalName(dim, group, name);
          if (!name.empty())
            mesh.tag_names[group] = name;
          std::vector<int> entities;
          gmsh::model::getEntitiesForPhysicalGroup(dim, group, entities);
          for (const int entity : entities)
            for (const auto &[type, n_nodes] : {std::pair{2, 3u}, {9, 6u}})
              {
                std::vector<std::size_t> tags, nodes;
                gmsh::model::mesh::getElementsByType(type, tags, nodes, entity);
                for (std::size_t e = 0; e < tags.size(); ++e)
                  {
                    for (unsigned v = 0; v < 3; ++v)
                      mesh.triangles.push_back(
                        index_of.at(nodes[n_nodes * e + v]));
                    mesh.triangle_tags.push_back(group);
                  }
              }
        }
    }

    /// A .vtu or .vtk of tetrahedra, with the tag array if one is named.
    void
    read_vtk_tetrahedra(TetrahedralMesh &mesh, const BiventricleParameters &p)
    {
      io::TetrahedralGrid grid;
      try
        {
          grid = io::read_tetrahedral_grid(p.mesh_file);
        }
      catch (const std::runtime_error &error)
        {
          throw core::InputError("geometry/mesh file", error.what());
        }
      mesh.format = p.mesh_file.substr(p.mesh_file.size() - 3);
      // VTK's own ids, from 0 as ParaView shows them.
      mesh.point_numbers.resize(grid.points.size() / 3);
      std::iota(mesh.point_numbers.begin(), mesh.point_numbers.end(), 0);
      mesh.tetrahedron_numbers = std::move(grid.tetrahedron_cells);
      mesh.points              = std::move(grid.points);
      mesh.tetrahedra          = std::move(grid.tetrahedra);
      mesh.triangles           = std::move(grid.triangles);
      mesh.n_quadratic         = grid.n_quadratic;
      if (p.surface_tags != BiventricleParameters::Tags::array)
        return;
      const auto on_cells  = grid.triangle_data.find(p.tag_array);
      const auto on_points = grid.point_data.find(p.tag_array);
      const bool cells =
        on_cells != grid.triangle_data.end() && !mesh.triangles.empty();
      if (on_cells == grid.triangle_data.end() &&
          on_points == grid.point_data.end())
        {
          std::string known;
          for (const auto *arrays : {&grid.triangle_data, &grid.point_data})
            for (const auto &array : *arrays)
              known += (known.empty() ? "'" : ", '") + array.first + "'" +
                       (arrays == &grid.point_data ? " (points)" : " (cells)");
          throw core::InputError("geometry/tag array",
                                 "the file has no cell or point array '" +
                                   p.tag_array + "' (it has " +
                                   (known.empty() ? "none" : known) + ")");
        }
      if (!cells && on_points == grid.point_data.end())
        throw core::InputError("geometry/tag array",
                               "array '" + p.tag_array +
                                 "' is on the file's cells, but the file has "
                                 "no triangles to tag: give the surfaces as "
                                 "triangles or the tags as a point array");
      const std::vector<double> &values =
        cells ? on_cells->second : on_points->second;
      auto &tags = cells ? mesh.triangle_tags : mesh.point_tags;
      for (const double value : values)
        {
          if (!(std::abs(value - std::round(value)) < 1e-9) ||
              std::abs(value) > 1e9)
            throw core::InputError("geometry/tag array",
                                   "array '" + p.tag_array +
                                     "' has a value that is not an integer");
          tags.push_back(static_cast<int>(std::round(value)));
        }
    }

    /// Quadrilaterals of the named physical surface groups, with their ids.
    void
    extract_tagged_quads(RawMesh                               &mesh,
                         const std::map<std::size_t, unsigned> &index_of,
                         const BiventricleParameters           &p)
    {
      std::map<std::string, int> group_tag;
      gmsh::vectorpair           groups;
      gmsh::model::getPhysicalGroups(groups, 2);
      std::string known;
      for (const auto &[dim, tag] : groups)
        {
          std::string name;
          gmsh::model::getPhysicalName(dim, tag, name);
          group_tag[name] = tag;
          known += (known.empty() ? "'" : ", '") + name + "'";
        }
      const auto wanted = p.surface_groups();
      for (const auto &[entry, name, id] : wanted)
        {
          const auto group = group_tag.find(name);
          if (group == group_tag.end())
            throw core::InputError(entry,
                                   "the mesh has no physical surface group '" +
                                     name + "' (it has " +
                                     (known.empty() ? "none" : known) + ")");
          std::vector<int> entities;
          gmsh::model::getEntitiesForPhysicalGroup(2, group->second, entities);
          std::size_t n_quads = 0;
          for (const int entity : entities)
            {
              std::vector<std::size_t> tags, nodes;
              gmsh::model::mesh::getElementsByType(3, tags, nodes, entity);
              for (const std::size_t node : nodes)
                mesh.tagged_quads.push_back(index_of.at(node));
              mesh.quad_ids.insert(mesh.quad_ids.end(), tags.size(), id);
              n_quads += tags.size();
            }
          if (n_quads == 0)
            throw core::InputError(entry,
                                   "physical group '" + name +
                                     "' has no quadrilaterals");
        }
    }

    RawMesh
    build_on_root(const BiventricleParameters &p)
    {
      RawMesh                         mesh;
      std::map<std::size_t, unsigned> index_of;
      GmshSession                     session;
      try
        {
          if (p.source == BiventricleParameters::Source::idealized)
            {
              build_idealized(p);
              extract_volume(mesh, index_of, 1.0);
            }
          else
            {
              if (!std::filesystem::is_regular_file(p.mesh_file))
                throw core::InputError("geometry/mesh file",
                                       "'" + p.mesh_file + "' not found");
              const std::string extension =
                std::filesystem::path(p.mesh_file).extension();
              if (extension == ".vtu" || extension == ".vtk")
                {
                  read_vtk_tetrahedra(mesh.tetrahedral, p);
                  return mesh;
                }
              if (std::filesystem::file_size(p.mesh_file) == 0)
                throw core::InputError("geometry/mesh file",
                                       "'" + p.mesh_file + "' is empty");
              gmsh::open(p.mesh_file);
              {
                std::vector<std::size_t> tags, nodes;
                gmsh::model::mesh::getElementsByType(5, tags, nodes);
                if (tags.empty())
                  {
                    if (p.surface_tags == BiventricleParameters::Tags::array)
                      throw core::InputError(
                        "geometry/surface tags",
                        "'array' is for a .vtu or .vtk; a .msh is tagged by "
                        "its 'physical groups' (or 'automatic')");
                    mesh.tetrahedral.format = msh_format(p.mesh_file);
                    extract_tetrahedra(mesh.tetrahedral);
                    if (mesh.tetrahedral.tetrahedra.empty())
                      throw core::InputError("geometry/mesh file",
                                             "'" + p.mesh_file +
                                               "' has no hexahedra and no "
                                               "tetrahedra");
                    return mesh;
                  }
              }
              extract_volume(mesh, index_of, p.mesh_file_scale);
              if (mesh.hexahedra.empty())
                throw core::InputError("geometry/mesh file",
                                       "'" + p.mesh_file +
                                         "' has no hexahedra");
              extract_tagged_quads(mesh, index_of, p);
            }
        }
      catch (const core::InputError &e)
        {
          mesh.error = e.entry() + "|" + e.message();
        }
      catch (const std::string &gmsh_message)
        {
          mesh.error = p.source == BiventricleParameters::Source::file
                         ? "geometry/mesh file|'" + p.mesh_file +
                             "': gmsh cannot read it (" + gmsh_message + ")"
                         : "geometry/mesh size|gmsh: " + gmsh_message;
        }
      return mesh;
    }

    /**
     * build_on_root() in a child process, its mesh sent back through a pipe.
     * libgmsh 4.8's reader crashes (segmentation faults, a bad free, an
     * unbounded allocation) on some malformed .msh files
     * (tests/fuzz/fuzz_gmsh_mesh.cc finds them in a minute); a crash of the
     * child is a refusal of the file, not the end of heartloop. The child
     * touches no MPI and leaves with _exit, so nothing of the parent's
     * (buffered output, MPI, files) is flushed or closed twice. A file on
     * which gmsh hangs hangs the run, as it did in process.
     */
    RawMesh
    build_in_child(const BiventricleParameters &p)
    {
      const auto refusal = [&](const std::string &why) {
        RawMesh failed;
        failed.error = "geometry/mesh file|'" + p.mesh_file + "': " + why;
        return failed;
      };
      int channel[2];
      if (pipe2(channel, O_CLOEXEC) != 0)
        return build_on_root(p); // no pipe: read in this process
      std::fflush(nullptr);
      const pid_t child = fork();
      if (child < 0)
        {
          close(channel[0]);
          close(channel[1]);
          return build_on_root(p);
        }
      if (child == 0)
        {
          // A crash is the default death the parent reports, not a handler
          // of the parent's (MPI's backtrace, a fuzzer's report).
          for (const int crash : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL})
            std::signal(crash, SIG_DFL);
          // Gone with its parent (a killed job), not left parsing.
          prctl(PR_SET_PDEATHSIG, SIGKILL);
          if (getppid() == 1)
            _exit(1);
          close(channel[0]);
          RawMesh mesh;
          try
            {
              mesh = build_on_root(p);
            }
          catch (const std::exception &error)
            {
              mesh = refusal(std::string("gmsh failed (") + error.what() + ")");
            }
          const std::vector<char> bytes = dealii::Utilities::pack(mesh, false);
          for (std::size_t sent = 0; sent < bytes.size();)
            {
              const ssize_t n =
                write(channel[1], bytes.data() + sent, bytes.size() - sent);
              if (n < 0 && errno != EINTR)
                _exit(1);
              sent += n > 0 ? n : 0;
            }
          _exit(0);
        }
      close(channel[1]);
      std::vector<char> bytes;
      char              chunk[1 << 16];
      for (;;)
        {
          const ssize_t n = read(channel[0], chunk, sizeof chunk);
          if (n > 0)
            bytes.insert(bytes.end(), chunk, chunk + n);
          else if (n == 0 || errno != EINTR)
            break;
        }
      close(channel[0]);
      int   status = 0;
      pid_t waited = -1;
      while ((waited = waitpid(child, &status, 0)) < 0 && errno == EINTR)
        {
        }
      if (waited != child) // reaped elsewhere (SIGCHLD ignored): unknown
        return refusal("gmsh's reading process was lost");
      if (WIFSIGNALED(status))
        return refusal("gmsh crashed reading it (" +
                       std::string(strsignal(WTERMSIG(status))) + ")" +
                       (WTERMSIG(status) == SIGKILL
                          ? ": out of memory, or killed"
                          : ": a malformed file"));
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || bytes.empty())
        return refusal("gmsh failed reading it");
      return dealii::Utilities::unpack<RawMesh>(bytes, false);
    }

    double
    level(const Ellipsoid &e, const Point<3> &x_mm)
    {
      return std::sqrt(std::pow((x_mm[0] - e.centre_x) / e.radius_x, 2) +
                       std::pow(x_mm[1] / e.radius_y, 2) +
                       std::pow(x_mm[2] / e.radius_z, 2));
    }

    /// Boundary id of an idealized-geometry face from where it lies.
    dealii::types::boundary_id
    classify(const BiventricleParameters &p,
             const Point<3>              &centre_mm,
             const bool                   on_base_plane)
    {
      if (on_base_plane)
        return boundary_id::base;
      const std::array<const Ellipsoid *, 4> surfaces = {{&p.lv_epicardium,
                                                          &p.lv_endocardium,
                                                          &p.rv_epicardium,
                                                          &p.rv_endocardium}};
      unsigned                               nearest  = 0;
      double                                 smallest = 1e300;
      // The RV ellipsoids pass through the LV cavity, where the booleans
      // removed them: an LV endocardial face lies well inside the LV
      // epicardium, an RV face outside it.
      const double lv_level = level(p.lv_epicardium, centre_mm);
      for (unsigned k = 0; k < surfaces.size(); ++k)
        {
          if ((k == 1 && lv_level > 0.95) || (k >= 2 && lv_level < 0.98))
            continue;
          const Ellipsoid &e = *surfaces[k];
          const double     distance =
            std::abs(level(e, centre_mm) - 1) *
            std::min({e.radius_x, e.radius_y, e.radius_z});
          if (distance < smallest)
            smallest = distance, nearest = k;
        }
      switch (nearest)
        {
          case 0:
            return level(p.rv_endocardium, centre_mm) < 1
                     ? boundary_id::rv_endocardium_septum
                     : boundary_id::epicardium;
          case 1:
            return boundary_id::lv_endocardium;
          case 2:
            return boundary_id::epicardium;
          default:
            return boundary_id::rv_endocardium_free_wall;
        }
    }

    /// Determinant of the corner Jacobians of a hexahedron (deal.II order).
    std::array<double, 8>
    corner_jacobians(const std::array<Point<3>, 8> &v)
    {
      std::array<double, 8> det{};
      for (unsigned c = 0; c < 8; ++c)
        {
          const unsigned i = c & 1, j = (c >> 1) & 1, k = (c >> 2) & 1;
          // Edges along x, y, z leaving corner c, oriented along +x, +y, +z.
          const auto e0 = (v[c ^ 1] - v[c]) * (i ? -1.0 : 1.0);
          const auto e1 = (v[c ^ 2] - v[c]) * (j ? -1.0 : 1.0);
          const auto e2 = (v[c ^ 4] - v[c]) * (k ? -1.0 : 1.0);
          det[c] = dealii::scalar_product(dealii::cross_product_3d(e0, e1), e2);
        }
      return det;
    }
  } // namespace

  BiventricleMesh::BiventricleMesh(const BiventricleParameters &parameters)
      : parameters_(parameters)
  {
  }

  std::optional<ImportReport>
  BiventricleMesh::create(
    dealii::parallel::distributed::Triangulation<3> &triangulation) const
  {
    const MPI_Comm comm = triangulation.get_communicator();
    RawMesh        mesh;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      try
        {
          // A user's file is read in a child process, the idealized
          // geometry (no file) in this one.
          mesh = parameters_.source == BiventricleParameters::Source::file
                   ? build_in_child(parameters_)
                   : build_on_root(parameters_);
        }
      catch (const std::exception &error)
        {
          // Said on every rank: the others wait in the broadcast.
          mesh = RawMesh();
          mesh.error =
            (parameters_.source == BiventricleParameters::Source::file
               ? "geometry/mesh file|'" + parameters_.mesh_file + "': "
               : std::string("geometry/mesh size|")) +
            "gmsh failed (" + error.what() + ")";
        }
    if (!mesh.tetrahedral.format.empty() && mesh.error.empty())
      try
        {
          ImportedMesh imported =
            import_tetrahedral_mesh(std::move(mesh.tetrahedral), parameters_);
          mesh.coordinates  = std::move(imported.hexahedra.coordinates);
          mesh.hexahedra    = std::move(imported.hexahedra.hexahedra);
          mesh.tagged_quads = std::move(imported.hexahedra.quads);
          mesh.quad_ids     = std::move(imported.hexahedra.quad_ids);
          mesh.report       = std::move(imported.report);
          mesh.imported     = true;
        }
      catch (const core::InputError &e)
        {
          mesh.error =
            e.entry() + "|'" + parameters_.mesh_file + "': " + e.message();
        }
      catch (const std::bad_alloc &)
        {
          // Said on every rank: the others wait in the broadcast.
          mesh.error = "geometry/mesh file|'" + parameters_.mesh_file +
                       "': out of memory importing it";
        }
      catch (const std::exception &e)
        {
          mesh.error = "geometry/mesh file|'" + parameters_.mesh_file +
                       "': the import failed (" + e.what() + ")";
        }
    mesh.tetrahedral = TetrahedralMesh();
    mesh             = dealii::Utilities::MPI::broadcast(comm, mesh, 0);
    if (!mesh.error.empty())
      {
        const auto bar = mesh.error.find('|');
        throw core::InputError(mesh.error.substr(0, bar),
                               mesh.error.substr(bar + 1));
      }

    // 1. Vertices in metres, cells, tagged boundary quadrilaterals.
    std::vector<Point<3>> vertices(mesh.coordinates.size() / 3);
    for (std::size_t i = 0; i < vertices.size(); ++i)
      vertices[i] = Point<3>(mesh.coordinates[3 * i],
                             mesh.coordinates[3 * i + 1],
                             mesh.coordinates[3 * i + 2]) *
                    core::metre_per_millimetre;
    std::vector<dealii::CellData<3>> cells(mesh.hexahedra.size() / 8);
    std::size_t                      n_inverted = 0, first_inverted = 0;
    for (std::size_t c = 0; c < cells.size(); ++c)
      {
        std::array<Point<3>, 8> corner;
        for (unsigned v = 0; v < 8; ++v)
          {
            cells[c].vertices[v] = mesh.hexahedra[8 * c + v];
            corner[v]            = vertices[cells[c].vertices[v]];
          }
        const auto det = corner_jacobians(corner);
        if (*std::min_element(det.begin(), det.end()) <= 0)
          if (n_inverted++ == 0)
            first_inverted = c;
      }
    if (n_inverted > 0)
      throw core::InputError(
        parameters_.source == BiventricleParameters::Source::file
          ? "geometry/mesh file"
          : "geometry/mesh size",
        std::to_string(n_inverted) +
          " inverted or tangled hexahedra (the first is hexahedron " +
          std::to_string(first_inverted + 1) + ")" +
          (parameters_.source == BiventricleParameters::Source::idealized
             ? "; try a smaller mesh size"
             : ""));

    dealii::SubCellData boundary;
    for (std::size_t q = 0; q < mesh.quad_ids.size(); ++q)
      {
        dealii::CellData<2> quad;
        for (unsigned v = 0; v < 4; ++v)
          quad.vertices[v] = mesh.tagged_quads[4 * q + v];
        quad.boundary_id =
          static_cast<dealii::types::boundary_id>(mesh.quad_ids[q]);
        boundary.boundary_quads.push_back(quad);
      }
    dealii::GridTools::delete_unused_vertices(vertices, cells, boundary);
    dealii::GridTools::consistently_order_cells(cells);

    // 2. Boundary ids on the serial coarse mesh: from the file's groups or
    //    from the geometry; then the distributed triangulation is a copy.
    std::map<std::array<unsigned, 4>, dealii::types::boundary_id> id_of_quad;
    for (const auto &quad : boundary.boundary_quads)
      {
        std::array<unsigned, 4> key;
        std::copy(std::begin(quad.vertices),
                  std::end(quad.vertices),
                  key.begin());
        std::sort(key.begin(), key.end());
        id_of_quad[key] = quad.boundary_id;
      }
    dealii::Triangulation<3> serial;
    serial.create_triangulation(vertices, cells, dealii::SubCellData());
    std::size_t n_untagged = 0;
    for (const auto &cell : serial.active_cell_iterators())
      for (const auto &face : cell->face_iterators())
        if (face->at_boundary())
          {
            if (parameters_.source == BiventricleParameters::Source::idealized)
              {
                bool on_base = true;
                for (unsigned v = 0; v < 4; ++v)
                  on_base = on_base && std::abs(core::millimetre_per_metre *
                                                  face->vertex(v)[2] -
                                                parameters_.base_height) < 1e-6;
                face->set_boundary_id(classify(
                  parameters_,
                  Point<3>(core::millimetre_per_metre * face->center()),
                  on_base));
              }
            else
              {
                std::array<unsigned, 4> key;
                for (unsigned v = 0; v < 4; ++v)
                  key[v] = face->vertex_index(v);
                std::sort(key.begin(), key.end());
                const auto found = id_of_quad.find(key);
                if (found == id_of_quad.end())
                  ++n_untagged;
                else
                  face->set_boundary_id(found->second);
              }
          }
    if (n_untagged > 0)
      throw core::InputError(
        "geometry/mesh file",
        std::to_string(n_untagged) +
          " boundary faces are in no named physical group: the tagged surfaces "
          "do not close the volume");
    triangulation.copy_triangulation(serial);

    if (parameters_.n_global_refinements > 0)
      triangulation.refine_global(parameters_.n_global_refinements);
    return mesh.imported ? std::optional<ImportReport>(mesh.report)
                         : std::nullopt;
  }

  void
  write_idealized_tetrahedra(const BiventricleParameters &parameters,
                             const std::string           &file)
  {
    GmshSession session;
    build_idealized(parameters, false);
    TetrahedralMesh mesh;
    extract_tetrahedra(mesh);
    io::TetrahedralGrid grid;
    grid.points     = mesh.points;
    grid.tetrahedra = mesh.tetrahedra;
    io::write_tetrahedral_grid(file, grid);
  }
} // namespace solver::geometry
