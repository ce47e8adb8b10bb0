// Creases, planar patches and connected surfaces for the automatic tags;
// a lookup by vertices for the file's.
#include "solver/geometry/surface_tagging.h"

#include "solver/core/input_error.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/triangle_geometry.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace solver::geometry
{
  namespace
  {
    using namespace vector3;

    constexpr double degree = M_PI / 180;

    /// Normal, area and centroid of each boundary triangle.
    struct TriangleGeometry
    {
      std::vector<Vector3> normal; ///< unit, outwards
      std::vector<Vector3> centroid;
      std::vector<double>  area;

      TriangleGeometry(const TetrahedralMesh   &mesh,
                       const BoundaryTriangles &boundary)
      {
        for (const auto &tri : boundary.vertices)
          {
            const Vector3 a = mesh.point(tri[0]), b = mesh.point(tri[1]),
                          c         = mesh.point(tri[2]);
            Vector3      n          = twice_area_vector(mesh, tri);
            const double twice_area = std::sqrt(dot(n, n));
            for (double &x : n)
              x /= twice_area;
            normal.push_back(n);
            area.push_back(twice_area / 2);
            centroid.push_back({{(a[0] + b[0] + c[0]) / 3,
                                 (a[1] + b[1] + c[1]) / 3,
                                 (a[2] + b[2] + c[2]) / 3}});
          }
      }
    };

    /// Connected groups of the triangles with keep[t], joined across the
    /// edges join(a, b) accepts; -1 for the others.
    template <class Join>
    unsigned
    connected_groups(const BoundaryTriangles &boundary,
                     const std::vector<bool> &keep,
                     const Join              &join,
                     std::vector<int>        &group)
    {
      group.assign(boundary.vertices.size(), -1);
      unsigned              n = 0;
      std::vector<unsigned> stack;
      for (unsigned seed = 0; seed < group.size(); ++seed)
        {
          if (!keep[seed] || group[seed] >= 0)
            continue;
          group[seed] = n;
          stack.assign(1, seed);
          while (!stack.empty())
            {
              const unsigned t = stack.back();
              stack.pop_back();
              for (const unsigned other : boundary.neighbours[t])
                if (keep[other] && group[other] < 0 && join(t, other))
                  {
                    group[other] = n;
                    stack.push_back(other);
                  }
            }
          ++n;
        }
      return n;
    }

    namespace bg  = boost::geometry;
    namespace bgi = boost::geometry::index;
    using RPoint  = bg::model::point<double, 3, bg::cs::cartesian>;

    /// Distances from points to the nearest vertex of a set of triangles.
    class NearestVertex
    {
    public:
      NearestVertex(const TetrahedralMesh   &mesh,
                    const BoundaryTriangles &boundary,
                    const std::vector<int>  &group,
                    const int                which)
      {
        std::set<unsigned> vertices;
        for (std::size_t t = 0; t < group.size(); ++t)
          if (group[t] == which)
            vertices.insert(boundary.vertices[t].begin(),
                            boundary.vertices[t].end());
        std::vector<RPoint> points;
        for (const unsigned v : vertices)
          {
            const Vector3 x = mesh.point(v);
            points.emplace_back(x[0], x[1], x[2]);
          }
        tree_ = bgi::rtree<RPoint, bgi::quadratic<16>>(points);
      }

      double
      distance(const Vector3 &x) const
      {
        std::vector<RPoint> found;
        const RPoint        query(x[0], x[1], x[2]);
        tree_.query(bgi::nearest(query, 1), std::back_inserter(found));
        return found.empty() ? 1e300 : bg::distance(query, found[0]);
      }

    private:
      bgi::rtree<RPoint, bgi::quadratic<16>> tree_;
    };

    double
    median(std::vector<double> values)
    {
      if (values.empty())
        return 0;
      std::nth_element(values.begin(),
                       values.begin() + values.size() / 2,
                       values.end());
      return values[values.size() / 2];
    }

    [[noreturn]] void
    refuse(const std::string &message)
    {
      throw core::InputError("geometry/surface tags", message);
    }

    std::string
    listed(const std::vector<double> &areas)
    {
      std::ostringstream out;
      out.precision(4);
      for (std::size_t i = 0; i < areas.size() && i < 6; ++i)
        out << (i ? ", " : "") << areas[i];
      if (areas.size() > 6)
        out << ", ...";
      return out.str();
    }
  } // namespace

  SurfaceTags
  tag_automatically(const TetrahedralMesh   &mesh,
                    const BoundaryTriangles &boundary,
                    const std::string       &lv_cavity)
  {
    const TriangleGeometry geometry(mesh, boundary);
    const std::size_t      n      = boundary.vertices.size();
    const auto             within = [&](const double angle) {
      return [&geometry, angle](unsigned a, unsigned b) {
        return dot(geometry.normal[a], geometry.normal[b]) > std::cos(angle);
      };
    };

    // 1. Patches between creases; the base is the largest planar one.
    std::vector<int>     patch;
    const unsigned       n_patches = connected_groups(boundary,
                                                std::vector<bool>(n, true),
                                                within(50 * degree),
                                                patch);
    std::vector<double>  patch_area(n_patches, 0);
    std::vector<Vector3> patch_normal(n_patches, {{0, 0, 0}}),
      patch_centre(n_patches, {{0, 0, 0}});
    for (std::size_t t = 0; t < n; ++t)
      {
        patch_area[patch[t]] += geometry.area[t];
        for (unsigned d = 0; d < 3; ++d)
          {
            patch_normal[patch[t]][d] +=
              geometry.area[t] * geometry.normal[t][d];
            patch_centre[patch[t]][d] +=
              geometry.area[t] * geometry.centroid[t][d];
          }
      }
    std::vector<bool> planar(n_patches, true);
    for (unsigned p = 0; p < n_patches; ++p)
      {
        const double length = std::sqrt(dot(patch_normal[p], patch_normal[p]));
        for (unsigned d = 0; d < 3; ++d)
          {
            patch_normal[p][d] /= length;
            patch_centre[p][d] /= patch_area[p];
          }
      }
    for (std::size_t t = 0; t < n; ++t)
      if (dot(geometry.normal[t], patch_normal[patch[t]]) <
          std::cos(15 * degree))
        planar[patch[t]] = false;
    int base = -1;
    for (unsigned p = 0; p < n_patches; ++p)
      if (planar[p] && (base < 0 || patch_area[p] > patch_area[base]))
        base = p;
    if (base < 0)
      refuse("no planar base found among the " + std::to_string(n_patches) +
             " surface patches between creases; tag the surfaces in the file "
             "('physical groups' or 'array')");
    double size = 0; // the bounding box's diagonal
    {
      Vector3 lo{{1e300, 1e300, 1e300}}, hi{{-1e300, -1e300, -1e300}};
      for (const auto &c : geometry.centroid)
        for (unsigned d = 0; d < 3; ++d)
          lo[d] = std::min(lo[d], c[d]), hi[d] = std::max(hi[d], c[d]);
      for (unsigned d = 0; d < 3; ++d)
        size += (hi[d] - lo[d]) * (hi[d] - lo[d]);
      size = std::sqrt(size);
    }
    std::vector<bool> is_base(n_patches, false);
    for (unsigned p = 0; p < n_patches; ++p)
      {
        const Vector3 offset = {{patch_centre[p][0] - patch_centre[base][0],
                                 patch_centre[p][1] - patch_centre[base][1],
                                 patch_centre[p][2] - patch_centre[base][2]}};
        is_base[p] =
          planar[p] &&
          dot(patch_normal[p], patch_normal[base]) > std::cos(10 * degree) &&
          std::abs(dot(offset, patch_normal[base])) < 0.02 * size;
      }

    // 2. The connected surfaces without the base.
    std::vector<bool> off_base(n);
    for (std::size_t t = 0; t < n; ++t)
      off_base[t] = !is_base[patch[t]];
    std::vector<int> surface;
    const unsigned   n_surfaces = connected_groups(
      boundary, off_base, [](unsigned, unsigned) { return true; }, surface);
    std::vector<double> surface_area(n_surfaces, 0);
    for (std::size_t t = 0; t < n; ++t)
      if (surface[t] >= 0)
        surface_area[surface[t]] += geometry.area[t];
    std::vector<unsigned> by_area(n_surfaces);
    std::iota(by_area.begin(), by_area.end(), 0u);
    std::sort(by_area.begin(), by_area.end(), [&](unsigned a, unsigned b) {
      return surface_area[a] > surface_area[b];
    });
    if (n_surfaces != 3)
      {
        std::vector<double> sorted_areas;
        for (const unsigned s : by_area)
          sorted_areas.push_back(surface_area[s]);
        refuse("a cavity cannot be found: without the base (" +
               listed({patch_area[base]}) + " mm^2) the boundary is " +
               std::to_string(n_surfaces) + " connected surface(s) (" +
               listed(sorted_areas) +
               " mm^2), not three (the epicardium and two endocardia)");
      }
    const int epicardium = by_area[0];

    // 3. Which endocardium is the LV's.
    const NearestVertex   to_epicardium(mesh, boundary, surface, epicardium);
    std::array<double, 2> thickness{}, volume{};
    const Vector3        &h = patch_normal[base];
    const Vector3        &b = patch_centre[base];
    for (unsigned k = 0; k < 2; ++k)
      {
        std::vector<double> distances;
        for (std::size_t t = 0; t < n; ++t)
          if (surface[t] == int(by_area[1 + k]))
            {
              distances.push_back(to_epicardium.distance(geometry.centroid[t]));
              const Vector3 r = {{geometry.centroid[t][0] - b[0],
                                  geometry.centroid[t][1] - b[1],
                                  geometry.centroid[t][2] - b[2]}};
              volume[k] -=
                geometry.area[t] * dot(h, r) * dot(h, geometry.normal[t]);
            }
        thickness[k] = median(distances);
      }
    const bool first_is_lv = lv_cavity == "larger volume"
                               ? volume[0] >= volume[1]
                               : thickness[0] >= thickness[1];
    const int  lv          = by_area[first_is_lv ? 1 : 2];
    const int  rv          = by_area[first_is_lv ? 2 : 1];

    // 4. The septal part of the RV endocardium.
    std::vector<bool> on_rv(n);
    for (std::size_t t = 0; t < n; ++t)
      on_rv[t] = surface[t] == rv;
    std::vector<int> rv_patch;
    const unsigned   n_rv_patches =
      connected_groups(boundary, on_rv, within(30 * degree), rv_patch);
    const NearestVertex              to_lv(mesh, boundary, surface, lv);
    std::vector<std::vector<double>> lv_distance(n_rv_patches),
      epi_distance(n_rv_patches);
    std::vector<bool> septal_triangle(n, false);
    for (std::size_t t = 0; t < n; ++t)
      if (on_rv[t])
        {
          const double to_lv_t  = to_lv.distance(geometry.centroid[t]);
          const double to_epi_t = to_epicardium.distance(geometry.centroid[t]);
          lv_distance[rv_patch[t]].push_back(to_lv_t);
          epi_distance[rv_patch[t]].push_back(to_epi_t);
          septal_triangle[t] = to_lv_t < to_epi_t;
        }
    std::vector<bool> septal_patch(n_rv_patches);
    for (unsigned p = 0; p < n_rv_patches; ++p)
      septal_patch[p] = median(lv_distance[p]) < median(epi_distance[p]);

    SurfaceTags tags;
    tags.source    = "automatic";
    tags.n_patches = n_patches;
    tags.wall_thickness =
      first_is_lv ? std::array<double, 2>{{thickness[0], thickness[1]}}
                  : std::array<double, 2>{{thickness[1], thickness[0]}};
    tags.ids.resize(n);
    for (std::size_t t = 0; t < n; ++t)
      {
        if (is_base[patch[t]])
          tags.ids[t] = boundary_id::base;
        else if (surface[t] == epicardium)
          tags.ids[t] = boundary_id::epicardium;
        else if (surface[t] == lv)
          tags.ids[t] = boundary_id::lv_endocardium;
        else
          // Without a crease between them, each triangle on its own.
          tags.ids[t] =
            (n_rv_patches > 1 ? septal_patch[rv_patch[t]] : septal_triangle[t])
              ? boundary_id::rv_endocardium_septum
              : boundary_id::rv_endocardium_free_wall;
      }
    return tags;
  }

  SurfaceTags
  tag_from_file(const TetrahedralMesh       &mesh,
                const BoundaryTriangles     &boundary,
                const BiventricleParameters &p)
  {
    const bool by_name =
      p.surface_tags == BiventricleParameters::Tags::physical_groups;
    const bool    on_points = !by_name && !mesh.point_tags.empty();
    std::set<int> present(mesh.triangle_tags.begin(), mesh.triangle_tags.end());
    if (on_points)
      present.insert(mesh.point_tags.begin(), mesh.point_tags.end());
    std::string known;
    for (const int tag : present)
      {
        const auto name = mesh.tag_names.find(tag);
        if (by_name && name == mesh.tag_names.end())
          continue;
        known += (known.empty() ? "" : ", ") +
                 (by_name ? "'" + name->second + "'" : std::to_string(tag));
      }
    if (known.empty())
      known = "none";

    const auto              wanted = p.surface_groups();
    std::map<int, unsigned> id_of_tag;
    for (const auto &[entry, text, id] : wanted)
      {
        int tag = 0;
        if (by_name)
          {
            // (C++17 lambdas cannot capture a structured binding.)
            const std::string &group = text;
            const auto         found =
              std::find_if(mesh.tag_names.begin(),
                           mesh.tag_names.end(),
                           [&](const auto &n) {
                             return n.second == group && present.count(n.first);
                           });
            if (found == mesh.tag_names.end())
              throw core::InputError(entry,
                                     "the mesh has no physical group '" + text +
                                       "' of triangles (it has " + known + ")");
            tag = found->first;
          }
        else
          {
            std::size_t used = 0;
            try
              {
                tag = std::stoi(text, &used);
              }
            catch (const std::exception &)
              {
                used = 0;
              }
            if (used == 0 || used != text.size())
              throw core::InputError(entry,
                                     "'" + text +
                                       "' is not an integer value of array '" +
                                       p.tag_array + "'");
            if (present.count(tag) == 0)
              throw core::InputError(entry,
                                     "array '" + p.tag_array +
                                       "' has no value " + text + " (it has " +
                                       known + ")");
          }
        id_of_tag[tag] = id;
      }

    std::map<std::array<unsigned, 3>, int> tag_of_triangle;
    for (std::size_t t = 0; t < mesh.triangle_tags.size(); ++t)
      {
        std::array<unsigned, 3> key = {{mesh.triangles[3 * t],
                                        mesh.triangles[3 * t + 1],
                                        mesh.triangles[3 * t + 2]}};
        std::sort(key.begin(), key.end());
        tag_of_triangle[key] = mesh.triangle_tags[t];
      }
    SurfaceTags tags;
    tags.source            = by_name ? "physical groups"
                                     : std::string(on_points ? "point" : "cell") +
                              " array '" + p.tag_array + "'";
    std::size_t n_untagged = 0, first_untagged = 0;
    for (std::size_t b = 0; b < boundary.vertices.size(); ++b)
      {
        const auto &tri = boundary.vertices[b];
        int         tag = 0;
        bool        has = false;
        if (on_points)
          {
            const int t0 = mesh.point_tags[tri[0]],
                      t1 = mesh.point_tags[tri[1]],
                      t2 = mesh.point_tags[tri[2]];
            has          = true;
            if (t0 == t1 || t0 == t2 || t1 == t2)
              tag = t1 == t2 ? t1 : t0;
            else // three surfaces meet: the first of them in id order
              {
                has = false;
                for (const int t : {t0, t1, t2})
                  if (id_of_tag.count(t) &&
                      (!has || id_of_tag.at(t) < id_of_tag.at(tag)))
                    tag = t, has = true;
              }
          }
        else
          {
            std::array<unsigned, 3> key = tri;
            std::sort(key.begin(), key.end());
            const auto found = tag_of_triangle.find(key);
            has              = found != tag_of_triangle.end();
            tag              = has ? found->second : 0;
          }
        const auto id = has ? id_of_tag.find(tag) : id_of_tag.end();
        if (id == id_of_tag.end())
          {
            if (n_untagged++ == 0)
              first_untagged = b;
            continue;
          }
        tags.ids.push_back(id->second);
      }
    if (n_untagged > 0)
      {
        const auto &tri = boundary.vertices[first_untagged];
        throw core::InputError(
          "geometry/surface tags",
          std::to_string(n_untagged) + " of " +
            std::to_string(boundary.vertices.size()) +
            " boundary triangles have none of the surfaces' tags (the first "
            "joins " +
            mesh.point_name(tri[0]) + ", " + mesh.point_name(tri[1]) + ", " +
            mesh.point_name(tri[2]) +
            "): the tagged surfaces do not close the volume");
      }
    return tags;
  }
} // namespace solver::geometry
