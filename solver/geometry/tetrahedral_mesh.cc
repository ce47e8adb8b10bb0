// Orientation and degeneracy, the boundary by face counts, the split into
// hexahedra with shared edge midpoints and face centroids.
#include "solver/geometry/tetrahedral_mesh.h"

#include "solver/core/input_error.h"
#include "solver/geometry/triangle_geometry.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace solver::geometry
{
  namespace
  {
    using namespace vector3;

    double
    triple(const Vector3 &a, const Vector3 &b, const Vector3 &c)
    {
      return a[0] * (b[1] * c[2] - b[2] * c[1]) -
             a[1] * (b[0] * c[2] - b[2] * c[0]) +
             a[2] * (b[0] * c[1] - b[1] * c[0]);
    }

    /// Six times the signed volume of tetrahedron @p t.
    double
    signed_volume6(const TetrahedralMesh &mesh, const std::size_t t)
    {
      const unsigned *v  = &mesh.tetrahedra[4 * t];
      const Vector3   x0 = mesh.point(v[0]);
      return triple(minus(mesh.point(v[1]), x0),
                    minus(mesh.point(v[2]), x0),
                    minus(mesh.point(v[3]), x0));
    }

    [[noreturn]] void
    refuse(const std::string &message)
    {
      throw core::InputError("geometry/mesh file", message);
    }

    /// Ids of equal keys: keys[i] -> ids[i] in [0, n_unique), numbered in
    /// the order of each key's first occurrence.
    template <std::size_t N>
    unsigned
    number_unique(const std::vector<std::array<unsigned, N>> &keys,
                  std::vector<unsigned>                      &ids,
                  std::vector<unsigned>                      &counts)
    {
      std::vector<unsigned> order(keys.size());
      std::iota(order.begin(), order.end(), 0u);
      std::stable_sort(order.begin(), order.end(), [&](unsigned a, unsigned b) {
        return keys[a] < keys[b];
      });
      // Groups numbered by their first entry: the result does not depend on
      // the sort's internals.
      std::vector<unsigned> first_of(keys.size());
      for (std::size_t i = 0; i < order.size();)
        {
          std::size_t j = i;
          while (j < order.size() && keys[order[j]] == keys[order[i]])
            ++j;
          for (std::size_t k = i; k < j; ++k)
            first_of[order[k]] = order[i];
          i = j;
        }
      ids.assign(keys.size(), 0);
      std::vector<unsigned> id_of_first(keys.size(), ~0u);
      unsigned              n = 0;
      counts.clear();
      for (std::size_t i = 0; i < keys.size(); ++i)
        {
          unsigned &id = id_of_first[first_of[i]];
          if (id == ~0u)
            {
              id = n++;
              counts.push_back(0);
            }
          ids[i] = id;
          ++counts[id];
        }
      return n;
    }

    template <std::size_t N>
    std::array<unsigned, N>
    sorted(std::array<unsigned, N> key)
    {
      std::sort(key.begin(), key.end());
      return key;
    }

    // The faces of a positive tetrahedron (x0, x1, x2, x3), oriented
    // outwards; face f is opposite vertex 3 - f.
    constexpr std::array<std::array<unsigned, 3>, 4> outward_faces = {
      {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}}};

    // The three other vertices of vertex i, in a right-handed order:
    // (i, j1, j2, j3) is an even permutation of (0, 1, 2, 3).
    constexpr std::array<std::array<unsigned, 3>, 4> right_handed = {
      {{{1, 2, 3}}, {{2, 0, 3}}, {{0, 1, 3}}, {{0, 2, 1}}}};

    // The six edges of a tetrahedron.
    constexpr std::array<std::array<unsigned, 2>, 6> tetrahedron_edges = {
      {{{0, 1}}, {{0, 2}}, {{0, 3}}, {{1, 2}}, {{1, 3}}, {{2, 3}}}};

    unsigned
    edge_of(const unsigned a, const unsigned b)
    {
      const unsigned lo = std::min(a, b), hi = std::max(a, b);
      return lo == 0 ? hi - 1 : lo == 1 ? hi + 1 : 5;
    }

    /// The local face of a tetrahedron with the three local vertices.
    unsigned
    face_of(const unsigned a, const unsigned b, const unsigned c)
    {
      return 3 - (6 - a - b - c); // the face opposite the missing vertex
    }
  } // namespace

  std::string
  TetrahedralMesh::point_name(const std::size_t i) const
  {
    return point_numbers.empty()
             ? "point " + std::to_string(i + 1)
             : (format.rfind("msh", 0) == 0 ? "node " : "point ") +
                 std::to_string(point_numbers[i]);
  }

  std::string
  TetrahedralMesh::tetrahedron_name(const std::size_t t) const
  {
    return tetrahedron_numbers.empty()
             ? "tetrahedron " + std::to_string(t + 1)
             : (format.rfind("msh", 0) == 0 ? "element " : "cell ") +
                 std::to_string(tetrahedron_numbers[t]);
  }

  std::size_t
  orient_tetrahedra(TetrahedralMesh &mesh)
  {
    if (mesh.n_tetrahedra() == 0)
      refuse("the file has no tetrahedra");
    const std::size_t n_points = mesh.points.size() / 3;
    for (std::size_t i = 0; i < mesh.points.size(); ++i)
      if (!std::isfinite(mesh.points[i]))
        refuse(mesh.point_name(i / 3) + " has a non-finite coordinate");
    for (std::size_t i = 0; i < mesh.tetrahedra.size(); ++i)
      if (mesh.tetrahedra[i] >= n_points)
        refuse(mesh.tetrahedron_name(i / 4) +
               " refers to a point the file does not have");

    std::vector<double> volume6(mesh.n_tetrahedra());
    double              mean = 0;
    for (std::size_t t = 0; t < volume6.size(); ++t)
      {
        volume6[t] = signed_volume6(mesh, t);
        mean += std::abs(volume6[t]) / volume6.size();
      }
    std::size_t n_degenerate = 0, first_degenerate = 0, n_negative = 0;
    for (std::size_t t = 0; t < volume6.size(); ++t)
      if (!(std::abs(volume6[t]) > 1e-8 * mean))
        {
          if (n_degenerate++ == 0)
            first_degenerate = t;
        }
      else if (volume6[t] < 0)
        ++n_negative;
    if (n_degenerate > 0)
      refuse(std::to_string(n_degenerate) +
             " degenerate (zero-volume) tetrahedra (the first is " +
             mesh.tetrahedron_name(first_degenerate) + ")");
    // The majority's orientation is the file's convention.
    const bool        mirrored = 2 * n_negative > volume6.size();
    const std::size_t n_inverted =
      mirrored ? volume6.size() - n_negative : n_negative;
    if (n_inverted > 0)
      {
        std::size_t first = 0;
        while ((volume6[first] < 0) == mirrored)
          ++first;
        refuse(std::to_string(n_inverted) +
               " inverted tetrahedra, oriented against the other " +
               std::to_string(volume6.size() - n_inverted) + " (the first is " +
               mesh.tetrahedron_name(first) + ")");
      }
    if (mirrored)
      for (std::size_t t = 0; t < volume6.size(); ++t)
        std::swap(mesh.tetrahedra[4 * t + 2], mesh.tetrahedra[4 * t + 3]);
    return mirrored ? volume6.size() : 0;
  }

  BoundaryTriangles
  find_boundary(const TetrahedralMesh &mesh)
  {
    const std::size_t                    n_tets = mesh.n_tetrahedra();
    std::vector<std::array<unsigned, 3>> keys(4 * n_tets);
    for (std::size_t t = 0; t < n_tets; ++t)
      for (unsigned f = 0; f < 4; ++f)
        keys[4 * t + f] =
          sorted<3>({{mesh.tetrahedra[4 * t + outward_faces[f][0]],
                      mesh.tetrahedra[4 * t + outward_faces[f][1]],
                      mesh.tetrahedra[4 * t + outward_faces[f][2]]}});
    std::vector<unsigned> ids, counts;
    const unsigned        n_faces = number_unique(keys, ids, counts);
    // An inner face is seen from its two tetrahedra in opposite senses: its
    // two outward vertex orders have opposite parities. The same parity
    // twice is two tetrahedra on one side of it (overlapping, folded).
    std::vector<unsigned> odd(n_faces, 0);
    for (std::size_t i = 0; i < keys.size(); ++i)
      {
        const std::size_t t = i / 4, f = i % 4;
        const unsigned    a = mesh.tetrahedra[4 * t + outward_faces[f][0]],
                       b    = mesh.tetrahedra[4 * t + outward_faces[f][1]],
                       c    = mesh.tetrahedra[4 * t + outward_faces[f][2]];
        odd[ids[i]] += ((a > b) + (a > c) + (b > c)) % 2;
      }
    std::size_t n_overlapping = 0, first_overlapping = 0;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (counts[ids[i]] == 2 && odd[ids[i]] != 1 && n_overlapping++ == 0)
        first_overlapping = i;
    const auto points_of = [&](const std::array<unsigned, 3> &k) {
      return mesh.point_name(k[0]) + ", " + mesh.point_name(k[1]) + ", " +
             mesh.point_name(k[2]);
    };
    if (n_overlapping > 0)
      refuse("overlapping tetrahedra: " + std::to_string(n_overlapping / 2) +
             " faces have their two tetrahedra on the same side (the first "
             "is " +
             mesh.tetrahedron_name(first_overlapping / 4) + "'s face of " +
             points_of(keys[first_overlapping]) + ")");

    BoundaryTriangles boundary;
    std::size_t       n_shared = 0, first_shared = 0;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (counts[ids[i]] == 1)
        {
          const std::size_t t = i / 4, f = i % 4;
          boundary.vertices.push_back(
            {{mesh.tetrahedra[4 * t + outward_faces[f][0]],
              mesh.tetrahedra[4 * t + outward_faces[f][1]],
              mesh.tetrahedra[4 * t + outward_faces[f][2]]}});
        }
      else if (counts[ids[i]] > 2 && n_shared++ == 0)
        first_shared = i;
    if (n_shared > 0)
      {
        refuse("a non-manifold mesh: faces shared by more than two "
               "tetrahedra (the first joins " +
               points_of(keys[first_shared]) + ")");
      }

    // Each boundary edge must have exactly two boundary triangles.
    const std::size_t                    n_triangles = boundary.vertices.size();
    std::vector<std::array<unsigned, 2>> edges(3 * n_triangles);
    for (std::size_t b = 0; b < n_triangles; ++b)
      for (unsigned k = 0; k < 3; ++k)
        edges[3 * b + k] = sorted<2>(
          {{boundary.vertices[b][k], boundary.vertices[b][(k + 1) % 3]}});
    std::vector<unsigned> edge_ids, edge_counts;
    const unsigned        n_edges = number_unique(edges, edge_ids, edge_counts);
    std::size_t           n_bad = 0, first_bad = 0;
    for (std::size_t i = 0; i < edges.size(); ++i)
      if (edge_counts[edge_ids[i]] != 2 && n_bad++ == 0)
        first_bad = i;
    if (n_bad > 0)
      refuse("an open or non-manifold boundary: " + std::to_string(n_bad) +
             " boundary edge uses are not shared by exactly two boundary "
             "triangles (the first joins " +
             mesh.point_name(edges[first_bad][0]) + " and " +
             mesh.point_name(edges[first_bad][1]) + ")");
    std::vector<std::array<unsigned, 2>> users(n_edges, {{~0u, ~0u}});
    for (std::size_t i = 0; i < edges.size(); ++i)
      users[edge_ids[i]][users[edge_ids[i]][0] == ~0u ? 0 : 1] = i / 3;
    boundary.neighbours.resize(n_triangles);
    for (std::size_t i = 0; i < edges.size(); ++i)
      {
        const auto &pair = users[edge_ids[i]];
        boundary.neighbours[i / 3][i % 3] =
          pair[0] == i / 3 ? pair[1] : pair[0];
      }
    return boundary;
  }

  HexahedralMesh
  split_into_hexahedra(const TetrahedralMesh       &mesh,
                       const BoundaryTriangles     &boundary,
                       const std::vector<unsigned> &boundary_ids)
  {
    const std::size_t                    n_tets   = mesh.n_tetrahedra();
    const unsigned                       n_points = mesh.points.size() / 3;
    std::vector<std::array<unsigned, 2>> edge_keys(6 * n_tets);
    std::vector<std::array<unsigned, 3>> face_keys(4 * n_tets);
    for (std::size_t t = 0; t < n_tets; ++t)
      {
        const unsigned *v = &mesh.tetrahedra[4 * t];
        for (unsigned e = 0; e < 6; ++e)
          edge_keys[6 * t + e] = sorted<2>(
            {{v[tetrahedron_edges[e][0]], v[tetrahedron_edges[e][1]]}});
        for (unsigned f = 0; f < 4; ++f)
          face_keys[4 * t + f] = sorted<3>({{v[outward_faces[f][0]],
                                             v[outward_faces[f][1]],
                                             v[outward_faces[f][2]]}});
      }
    std::vector<unsigned> edge_ids, face_ids, counts;
    const unsigned        n_edges = number_unique(edge_keys, edge_ids, counts);
    const unsigned        n_faces = number_unique(face_keys, face_ids, counts);

    // New vertices: the points, then the edge midpoints, the face
    // centroids, the tetrahedron centroids.
    HexahedralMesh hex;
    const unsigned edge_base = n_points, face_base = edge_base + n_edges,
                   cell_base = face_base + n_faces;
    hex.coordinates.resize(3 * (std::size_t(cell_base) + n_tets));
    std::copy(mesh.points.begin(), mesh.points.end(), hex.coordinates.begin());
    const auto mean_into = [&](const unsigned               target,
                               const std::vector<unsigned> &sources) {
      for (unsigned d = 0; d < 3; ++d)
        {
          double sum = 0;
          for (const unsigned s : sources)
            sum += mesh.points[3 * s + d];
          hex.coordinates[3 * std::size_t(target) + d] = sum / sources.size();
        }
    };
    for (std::size_t i = 0; i < edge_keys.size(); ++i)
      mean_into(edge_base + edge_ids[i], {edge_keys[i][0], edge_keys[i][1]});
    for (std::size_t i = 0; i < face_keys.size(); ++i)
      mean_into(face_base + face_ids[i],
                {face_keys[i][0], face_keys[i][1], face_keys[i][2]});

    hex.hexahedra.reserve(32 * n_tets);
    for (std::size_t t = 0; t < n_tets; ++t)
      {
        const unsigned *v = &mesh.tetrahedra[4 * t];
        mean_into(cell_base + t, {v[0], v[1], v[2], v[3]});
        const auto edge = [&](unsigned a, unsigned b) {
          return edge_base + edge_ids[6 * t + edge_of(a, b)];
        };
        const auto face = [&](unsigned a, unsigned b, unsigned c) {
          return face_base + face_ids[4 * t + face_of(a, b, c)];
        };
        for (unsigned i = 0; i < 4; ++i)
          {
            const auto [j1, j2, j3] = right_handed[i];
            // deal.II's lexicographic order: x towards j1, y towards j2,
            // z towards j3.
            for (const unsigned vertex : {v[i],
                                          edge(i, j1),
                                          edge(i, j2),
                                          face(i, j1, j2),
                                          edge(i, j3),
                                          face(i, j1, j3),
                                          face(i, j2, j3),
                                          cell_base + unsigned(t)})
              hex.hexahedra.push_back(vertex);
          }
      }

    // Boundary quadrilaterals: found by their vertices, which are the new
    // points of the triangle's edges and face.
    std::map<std::array<unsigned, 2>, unsigned> edge_number;
    std::map<std::array<unsigned, 3>, unsigned> face_number;
    {
      std::map<std::array<unsigned, 2>, bool> wanted_edges;
      std::map<std::array<unsigned, 3>, bool> wanted_faces;
      for (const auto &tri : boundary.vertices)
        {
          wanted_faces[sorted<3>(tri)] = true;
          for (unsigned k = 0; k < 3; ++k)
            wanted_edges[sorted<2>({{tri[k], tri[(k + 1) % 3]}})] = true;
        }
      for (std::size_t i = 0; i < edge_keys.size(); ++i)
        if (wanted_edges.count(edge_keys[i]))
          edge_number[edge_keys[i]] = edge_base + edge_ids[i];
      for (std::size_t i = 0; i < face_keys.size(); ++i)
        if (wanted_faces.count(face_keys[i]))
          face_number[face_keys[i]] = face_base + face_ids[i];
    }
    for (std::size_t b = 0; b < boundary.vertices.size(); ++b)
      {
        const auto    &tri    = boundary.vertices[b];
        const unsigned centre = face_number.at(sorted<3>(tri));
        for (unsigned k = 0; k < 3; ++k)
          {
            const unsigned next = tri[(k + 1) % 3], previous = tri[(k + 2) % 3];
            for (const unsigned vertex :
                 {tri[k],
                  edge_number.at(sorted<2>({{tri[k], next}})),
                  centre,
                  edge_number.at(sorted<2>({{tri[k], previous}}))})
              hex.quads.push_back(vertex);
            hex.quad_ids.push_back(boundary_ids[b]);
          }
      }
    return hex;
  }
} // namespace solver::geometry
