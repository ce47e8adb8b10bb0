// Renderer-level visual baselines on synthetic geometry: a truncated
// ellipsoidal shell with four tags, and fibre glyphs on its epicardium.
//   scene3d_images <directory> [--changed]
// writes tags_shell.png and fiber_glyphs.png; --changed renders them with a
// deliberate change (camera elevation, glyph colormap) that must fail the
// comparison.
#include "render/backends/png_file.h"
#include "render/backends/surface_renderer.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

namespace
{
  constexpr unsigned n_rings   = 16;
  constexpr unsigned n_sectors = 40;
  constexpr float    base_z    = 0.5f; ///< z of the basal plane

  struct Ellipsoid
  {
    float radius_xy, radius_z;

    /// Polar angle (0 at the apex, -z) of the basal plane.
    double
    base_angle() const
    {
      return std::acos(-base_z / radius_z);
    }

    render::Point3
    point(const double polar, const double azimuth) const
    {
      return {{float(radius_xy * std::sin(polar) * std::cos(azimuth)),
               float(radius_xy * std::sin(polar) * std::sin(azimuth)),
               float(-radius_z * std::cos(polar))}};
    }
  };

  constexpr Ellipsoid epicardium{1.0f, 2.0f};
  constexpr Ellipsoid endocardium{0.7f, 1.7f};

  enum Tag
  {
    epicardial  = 1,
    endocardial = 2,
    basal       = 3,
    apical      = 4
  };

  /// Rings of one ellipsoid from the apex to the base; returns the index of
  /// its first point. @p outward: triangles face away from the z axis.
  unsigned
  add_ellipsoid(render::SurfaceMesh &mesh,
                const Ellipsoid     &ellipsoid,
                const bool           outward,
                const Tag            tag)
  {
    const unsigned first = unsigned(mesh.points.size());
    mesh.points.push_back(ellipsoid.point(0, 0));
    for (unsigned i = 1; i <= n_rings; ++i)
      for (unsigned j = 0; j < n_sectors; ++j)
        mesh.points.push_back(
          ellipsoid.point(ellipsoid.base_angle() * i / n_rings,
                          2 * M_PI * j / n_sectors));
    const auto at = [&](const unsigned ring, const unsigned sector) {
      return first + 1 + (ring - 1) * n_sectors + sector % n_sectors;
    };
    const auto tag_of = [&](const unsigned ring) {
      return tag == epicardial && ring <= n_rings / 2 ? apical : tag;
    };
    for (unsigned j = 0; j < n_sectors; ++j)
      {
        if (outward)
          mesh.triangles.push_back({{first, at(1, j + 1), at(1, j)}});
        else
          mesh.triangles.push_back({{first, at(1, j), at(1, j + 1)}});
        mesh.triangle_tags.push_back(tag_of(1));
        for (unsigned i = 1; i < n_rings; ++i)
          {
            const std::array<unsigned, 4> quad = {
              {at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)}};
            if (outward)
              mesh.add_quad(quad, tag_of(i + 1));
            else
              mesh.add_quad({{quad[3], quad[2], quad[1], quad[0]}},
                            tag_of(i + 1));
          }
      }
    return first;
  }

  /// The closed wall: epicardium, endocardium and the basal ring between
  /// them (with its own points, so that the rim stays a sharp edge).
  render::SurfaceMesh
  shell()
  {
    render::SurfaceMesh mesh;
    add_ellipsoid(mesh, epicardium, true, epicardial);
    add_ellipsoid(mesh, endocardium, false, endocardial);
    const unsigned first = unsigned(mesh.points.size());
    for (unsigned j = 0; j < n_sectors; ++j)
      {
        const double azimuth = 2 * M_PI * j / n_sectors;
        mesh.points.push_back(
          epicardium.point(epicardium.base_angle(), azimuth));
        mesh.points.push_back(
          endocardium.point(endocardium.base_angle(), azimuth));
      }
    for (unsigned j = 0; j < n_sectors; ++j)
      {
        const unsigned next = (j + 1) % n_sectors;
        mesh.add_quad({{first + 2 * j,
                        first + 2 * next,
                        first + 2 * next + 1,
                        first + 2 * j + 1}},
                      basal);
      }
    mesh.tag_names = {{epicardial, "epicardium"},
                      {endocardial, "endocardium"},
                      {basal, "base"},
                      {apical, "apex"}};
    return mesh;
  }

  /// Glyphs just outside the epicardium, helix angle from -60 deg at the
  /// apex to +60 deg at the base: the whole diverging map.
  render::FiberGlyphs
  epicardial_glyphs()
  {
    render::FiberGlyphs glyphs;
    constexpr unsigned  n_heights = 10, n_around = 24;
    for (unsigned i = 1; i <= n_heights; ++i)
      for (unsigned j = 0; j < n_around; ++j)
        {
          const double polar = epicardium.base_angle() * (i - 0.5) / n_heights;
          const double azimuth   = 2 * M_PI * (j + 0.5 * (i % 2)) / n_around;
          const double helix     = -60 + 120.0 * (i - 1) / (n_heights - 1);
          const render::Point3 p = epicardium.point(polar, azimuth);
          // Circumferential and meridional (towards the base) unit tangents.
          const double circumferential[3] = {-std::sin(azimuth),
                                             std::cos(azimuth),
                                             0};
          double       meridian[3] = {epicardium.radius_xy * std::cos(polar) *
                                        std::cos(azimuth),
                                      epicardium.radius_xy * std::cos(polar) *
                                        std::sin(azimuth),
                                      epicardium.radius_z * std::sin(polar)};
          const double length =
            std::sqrt(meridian[0] * meridian[0] + meridian[1] * meridian[1] +
                      meridian[2] * meridian[2]);
          const double   h = helix * M_PI / 180;
          render::Point3 direction;
          for (unsigned c = 0; c < 3; ++c)
            direction[c] = float(std::cos(h) * circumferential[c] +
                                 std::sin(h) * meridian[c] / length);
          glyphs.starts.push_back({{1.01f * p[0], 1.01f * p[1], p[2]}});
          glyphs.directions.push_back(direction);
          glyphs.helix_angles.push_back(float(helix));
        }
    glyphs.helix_angle_limit = 60;
    glyphs.line_width        = 2;
    return glyphs;
  }
} // namespace

int
main(int argc, char **argv)
{
  if (argc < 2 || argc > 3 ||
      (argc == 3 && std::string(argv[2]) != "--changed"))
    {
      std::cerr << "usage: scene3d_images <directory> [--changed]\n";
      return 2;
    }
  const std::filesystem::path directory = argv[1];
  const bool                  changed   = argc == 3;
  std::filesystem::create_directories(directory);

  // 1. Geometry and glyphs.
  const render::SurfaceMesh mesh   = shell();
  const render::FiberGlyphs glyphs = epicardial_glyphs();
  render::SurfaceRenderer   renderer(12);

  // 2. Tagged surface seen obliquely from above, into the basal opening.
  render::View3D tags;
  tags.width         = 320;
  tags.height        = 240;
  tags.title         = "Tagged shell";
  tags.camera.preset = render::CameraPreset::custom;
  tags.camera.eye    = {{2.5f, 3.5f, changed ? 3.5f : 2.0f}};
  tags.camera.target = {{0, 0, -0.7f}};
  tags.camera.up     = {{0, 0, 1}};
  render::write_png(directory / "tags_shell.png", renderer.render(mesh, tags));

  // 3. Fibre glyphs on the uniformly grey shell, anterior view.
  render::View3D fibers;
  fibers.width          = 320;
  fibers.height         = 240;
  fibers.title          = "Fibre glyphs";
  fibers.colouring      = render::View3D::Colouring::uniform;
  fibers.surface_colour = {0.62f, 0.62f, 0.62f};
  fibers.glyph_length   = 0.2f;
  fibers.glyph_colormap = changed ? render::ColormapKind::sequential
                                  : render::ColormapKind::diverging;
  render::write_png(directory / "fiber_glyphs.png",
                    renderer.render(mesh, fibers, &glyphs));
  return 0;
}
