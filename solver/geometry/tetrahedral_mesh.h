// A user's tetrahedral mesh (docs/geometry.md, "A tetrahedral mesh of your
// own"): its checks, its boundary, and its split into hexahedra.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace solver::geometry
{
  /// A tetrahedral mesh as read from a file, in plain arrays.
  struct TetrahedralMesh
  {
    std::vector<double>   points;     ///< x y z per point [mm after scaling]
    std::vector<unsigned> tetrahedra; ///< 4 point indices each
    /// Triangles of the file (its tagged surfaces) and their tags: the
    /// physical group numbers of a .msh, or a cell array's values.
    std::vector<unsigned> triangles;
    std::vector<int>      triangle_tags;
    /// A point array's values (one per point), or empty.
    std::vector<int> point_tags;
    /// Names of the tags (a .msh's physical groups), or empty.
    std::map<int, std::string> tag_names;
    /// Quadratic elements of which the vertices were kept.
    std::size_t n_quadratic = 0;
    std::string format; ///< "msh 2.2", "msh 4.1", "vtu", "vtk"
    /// The file's own numbers of the points and the tetrahedra, for
    /// messages: a .msh's node and element tags, a VTK file's point and cell
    /// ids (from 0, as ParaView shows them). Empty: counted from 1.
    std::vector<std::size_t> point_numbers;
    std::vector<std::size_t> tetrahedron_numbers;

    template <class Archive>
    void
    serialize(Archive &archive, const unsigned)
    {
      archive &points &tetrahedra &triangles &triangle_tags &point_tags
        &tag_names &n_quadratic &format &point_numbers &tetrahedron_numbers;
    }

    std::size_t
    n_tetrahedra() const
    {
      return tetrahedra.size() / 4;
    }

    /// "point 17" or "node 17": the file's own name of point @p i.
    std::string
    point_name(std::size_t i) const;

    /// "tetrahedron 5" or "element 5": the file's name of tetrahedron @p t.
    std::string
    tetrahedron_name(std::size_t t) const;

    std::array<double, 3>
    point(const unsigned i) const
    {
      return {{points[3 * i], points[3 * i + 1], points[3 * i + 2]}};
    }
  };

  /**
   * Checks the coordinates and the tetrahedra, and orients every
   * tetrahedron positively (x1 - x0, x2 - x0, x3 - x0 right-handed, the
   * convention of gmsh and VTK). A file whose tetrahedra are all
   * left-handed (a mirrored mesh) is reoriented as a whole.
   *
   * Throws core::InputError on "geometry/mesh file" for: no tetrahedra; a
   * non-finite coordinate; degenerate tetrahedra (volume below 1e-8 of the
   * mean); inverted ones (the other orientation than the majority), each
   * with the count and the first (by the file's own number).
   * @return the number of tetrahedra reoriented.
   */
  std::size_t
  orient_tetrahedra(TetrahedralMesh &mesh);

  /// The boundary of the tetrahedra as triangles oriented outwards, with
  /// the three neighbours of each across its edges.
  struct BoundaryTriangles
  {
    std::vector<std::array<unsigned, 3>> vertices;
    std::vector<std::array<unsigned, 3>> neighbours; ///< across edge k, k+1
  };

  /**
   * Faces of exactly one tetrahedron. Throws core::InputError on
   * "geometry/mesh file" for a face of more than two tetrahedra, a face of
   * two tetrahedra on the same side of it (overlapping), or a boundary edge
   * not shared by exactly two boundary triangles (an open or non-manifold
   * boundary), with the count and the first.
   */
  BoundaryTriangles
  find_boundary(const TetrahedralMesh &mesh);

  /// Hexahedra in deal.II's vertex order, and boundary quadrilaterals with
  /// their boundary ids.
  struct HexahedralMesh
  {
    std::vector<double>   coordinates; ///< x y z per vertex [mm]
    std::vector<unsigned> hexahedra;   ///< 8 each
    std::vector<unsigned> quads;       ///< 4 each
    std::vector<unsigned> quad_ids;

    template <class Archive>
    void
    serialize(Archive &archive, const unsigned)
    {
      archive &coordinates &hexahedra &quads &quad_ids;
    }
  };

  /**
   * Each positively oriented tetrahedron split into four hexahedra, one at
   * each vertex: the vertex, the midpoints of its three edges, the centroids
   * of its three faces and the tetrahedron's centroid, all straight (as the
   * idealized mesh, gmsh's Mesh.SubdivisionAlgorithm = 2 with
   * SecondOrderLinear). Each boundary triangle becomes three quadrilaterals
   * with its id.
   */
  HexahedralMesh
  split_into_hexahedra(const TetrahedralMesh       &mesh,
                       const BoundaryTriangles     &boundary,
                       const std::vector<unsigned> &boundary_ids);
} // namespace solver::geometry
