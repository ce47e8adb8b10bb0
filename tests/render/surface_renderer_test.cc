// The OSMesa surface renderer on a unit sphere: fills the view, presets look
// from the documented sides, clipping, cut faces, warping, colour bars,
// glyphs, tags, determinism, and a colormap change failing the comparison.
#include "render/backends/surface_renderer.h"
#include "render/compare/image_comparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>

namespace
{
  /// Unit sphere of latitude rings; point 0 is the north pole (+z).
  render::SurfaceMesh
  sphere(const unsigned n_rings = 24, const unsigned n_sectors = 48)
  {
    render::SurfaceMesh mesh;
    mesh.points.push_back({{0, 0, 1}});
    for (unsigned i = 1; i < n_rings; ++i)
      {
        const double polar = M_PI * i / n_rings;
        for (unsigned j = 0; j < n_sectors; ++j)
          {
            const double azimuth = 2 * M_PI * j / n_sectors;
            mesh.points.push_back({{float(std::sin(polar) * std::cos(azimuth)),
                                    float(std::sin(polar) * std::sin(azimuth)),
                                    float(std::cos(polar))}});
          }
      }
    mesh.points.push_back({{0, 0, -1}});
    const unsigned south = unsigned(mesh.points.size() - 1);
    const auto     at    = [&](const unsigned ring, const unsigned sector) {
      return 1 + (ring - 1) * n_sectors + sector % n_sectors;
    };
    for (unsigned j = 0; j < n_sectors; ++j)
      {
        mesh.triangles.push_back({{0, at(1, j), at(1, j + 1)}});
        mesh.triangles.push_back(
          {{south, at(n_rings - 1, j + 1), at(n_rings - 1, j)}});
        for (unsigned i = 1; i + 1 < n_rings; ++i)
          mesh.add_quad(
            {{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)}});
      }
    return mesh;
  }

  /// The sphere with scalar "component" = coordinate @p c.
  render::SurfaceMesh
  sphere_with_coordinate(const unsigned c)
  {
    render::SurfaceMesh mesh = sphere();
    mesh.scalar              = render::PointScalarField{"Height", "mm", {}};
    for (const auto &p : mesh.points)
      mesh.scalar->values.push_back(p[c]);
    return mesh;
  }

  render::View3D
  small_view()
  {
    render::View3D view;
    view.width      = 200;
    view.height     = 160;
    view.colour_bar = false;
    return view;
  }

  bool
  is_background(const render::Image &image, const unsigned x, const unsigned y)
  {
    const auto *p = image.pixel(x, y);
    return p[0] == 255 && p[1] == 255 && p[2] == 255;
  }

  bool
  near_colour(const std::uint8_t  *p,
              const render::Color &c,
              const int            tolerance)
  {
    return std::abs(p[0] - int(std::lround(255 * c.r))) <= tolerance &&
           std::abs(p[1] - int(std::lround(255 * c.g))) <= tolerance &&
           std::abs(p[2] - int(std::lround(255 * c.b))) <= tolerance;
  }

  std::size_t
  count_pixels(const render::Image                             &image,
               const unsigned                                   x_begin,
               const unsigned                                   x_end,
               const std::function<bool(const std::uint8_t *)> &predicate)
  {
    std::size_t n = 0;
    for (unsigned y = 0; y < image.height; ++y)
      for (unsigned x = x_begin; x < x_end; ++x)
        n += predicate(image.pixel(x, y));
    return n;
  }

  /// Width and height of the non-background pixels.
  std::pair<unsigned, unsigned>
  silhouette_size(const render::Image &image)
  {
    unsigned x0 = image.width, x1 = 0, y0 = image.height, y1 = 0;
    for (unsigned y = 0; y < image.height; ++y)
      for (unsigned x = 0; x < image.width; ++x)
        if (!is_background(image, x, y))
          {
            x0 = std::min(x0, x), x1 = std::max(x1, x);
            y0 = std::min(y0, y), y1 = std::max(y1, y);
          }
    return {x1 + 1 - x0, y1 + 1 - y0};
  }

  render::SurfaceRenderer &
  renderer()
  {
    static render::SurfaceRenderer instance(14);
    return instance;
  }
} // namespace

TEST(SurfaceRenderer, SameInputSamePixels)
{
  const auto mesh = sphere_with_coordinate(2);
  auto       view = small_view();
  view.title      = "Sphere";
  view.colour_bar = true;
  const auto a    = renderer().render(mesh, view);
  const auto b    = renderer().render(mesh, view);
  ASSERT_EQ(a.width, 200u);
  ASSERT_EQ(a.height, 160u);
  EXPECT_EQ(a.rgba, b.rgba);
}

TEST(SurfaceRenderer, SphereFillsTheCentreCornersAreBackground)
{
  const auto image = renderer().render(sphere(), small_view());
  EXPECT_FALSE(is_background(image, 100, 80));
  EXPECT_TRUE(is_background(image, 0, 0));
  EXPECT_TRUE(is_background(image, 199, 0));
  EXPECT_TRUE(is_background(image, 0, 159));
  EXPECT_TRUE(is_background(image, 199, 159));
  // Lit: the shading varies over the sphere.
  EXPECT_NE(image.pixel(100, 80)[0], image.pixel(100, 20)[0]);
}

TEST(SurfaceRenderer, PresetsLookFromTheirSides)
{
  // Scalar y: the anterior (+y) side is yellow, the posterior violet.
  const auto by_y      = sphere_with_coordinate(1);
  auto       view      = small_view();
  const auto anterior  = renderer().render(by_y, view);
  view.camera.preset   = render::CameraPreset::posterior;
  const auto posterior = renderer().render(by_y, view);
  EXPECT_GT(anterior.pixel(100, 80)[1], posterior.pixel(100, 80)[1] + 80);

  // Scalar z: the base (+z) is on top in the anterior view.
  const auto by_z    = sphere_with_coordinate(2);
  view.camera.preset = render::CameraPreset::anterior;
  const auto upright = renderer().render(by_z, view);
  EXPECT_GT(upright.pixel(100, 40)[1], upright.pixel(100, 120)[1] + 60);

  view.camera.preset = render::CameraPreset::basal;
  const auto basal   = renderer().render(by_z, view);
  view.camera.preset = render::CameraPreset::apical;
  const auto apical  = renderer().render(by_z, view);
  EXPECT_GT(basal.pixel(100, 80)[1], apical.pixel(100, 80)[1] + 80);
  EXPECT_GT(render::compare_images(basal, apical).dissimilarity, 0.01);
}

TEST(SurfaceRenderer, ClippingRemovesTheClippedHalf)
{
  auto view         = small_view();
  view.clip         = render::ClipPlane{};
  view.clip->point  = {{0, 0, 0}};
  view.clip->normal = {{1, 0, 0}};
  // The whole sphere's frame, or the kept half would be centred.
  view.camera.fit_box = {{{{-1, -1, -1}}, {{1, 1, 1}}}};
  // Anterior view, base up: +x is on the viewer's left.
  const auto keep_plus_x = renderer().render(sphere(), view);
  EXPECT_FALSE(is_background(keep_plus_x, 70, 80));
  EXPECT_TRUE(is_background(keep_plus_x, 130, 80));
  view.clip->normal       = {{-1, 0, 0}};
  const auto keep_minus_x = renderer().render(sphere(), view);
  EXPECT_TRUE(is_background(keep_minus_x, 70, 80));
  EXPECT_FALSE(is_background(keep_minus_x, 130, 80));
  // Fitted to the kept half by default: it fills the centre.
  view.camera.fit_box.reset();
  EXPECT_FALSE(is_background(renderer().render(sphere(), view), 100, 80));
}

TEST(SurfaceRenderer, TheCutFaceIsFilled)
{
  // Keep the posterior half and look at the cut from the front.
  auto view         = small_view();
  view.clip         = render::ClipPlane{};
  view.clip->normal = {{0, -1, 0}};
  const auto filled = renderer().render(sphere(), view);
  EXPECT_TRUE(near_colour(filled.pixel(100, 80), view.clip->cut_colour, 1));
  EXPECT_TRUE(near_colour(filled.pixel(130, 60), view.clip->cut_colour, 1));
  view.clip->fill_cut = false;
  const auto open     = renderer().render(sphere(), view);
  EXPECT_FALSE(near_colour(open.pixel(100, 80), view.clip->cut_colour, 8));
  EXPECT_FALSE(is_background(open, 100, 80)); // the inside of the back half
}

TEST(SurfaceRenderer, MidVentricularSliceShowsTheCutFromTheBase)
{
  const auto mesh    = sphere();
  auto       view    = small_view();
  view.camera.preset = render::CameraPreset::basal;
  view.clip          = render::mid_ventricular_slice(mesh, view.camera);
  EXPECT_NEAR(view.clip->point[2], 0, 1e-6);
  EXPECT_EQ(view.clip->normal[2], -1);
  const auto image = renderer().render(mesh, view);
  EXPECT_TRUE(near_colour(image.pixel(100, 80), view.clip->cut_colour, 1));
}

TEST(SurfaceRenderer, WarpMovesTheSilhouette)
{
  auto mesh = sphere();
  mesh.warp = render::PointVectorField{"Displacement", {}};
  for (const auto &p : mesh.points)
    mesh.warp->values.push_back({{0, 0, p[2]}}); // stretch z twice
  auto view           = small_view();
  view.warp_scale     = 0;
  const auto [w0, h0] = silhouette_size(renderer().render(mesh, view));
  view.warp_scale     = 1;
  const auto [w1, h1] = silhouette_size(renderer().render(mesh, view));
  EXPECT_NEAR(double(h0) / w0, 1.0, 0.05);
  EXPECT_NEAR(double(h1) / w1, 2.0, 0.1);
}

TEST(SurfaceRenderer, ColourBarShowsTheColormapEnds)
{
  const auto mesh = sphere_with_coordinate(2);
  auto       view = small_view();
  view.width      = 320;
  view.height     = 240;
  const render::Colormap map(view.colormap);
  const auto             count_ends = [&](const render::Image &image) {
    return std::make_pair(
      count_pixels(image,
                   220,
                   320,
                   [&](const std::uint8_t *p) {
                     return near_colour(p, map(0), 6);
                   }),
      count_pixels(image, 220, 320, [&](const std::uint8_t *p) {
        return near_colour(p, map(1), 6);
      }));
  };
  view.colour_bar     = true;
  const auto with_bar = count_ends(renderer().render(mesh, view));
  view.colour_bar     = false;
  const auto without  = count_ends(renderer().render(mesh, view));
  EXPECT_GE(with_bar.first, 10u);
  EXPECT_GE(with_bar.second, 10u);
  EXPECT_LT(without.first + without.second, 5u);
}

TEST(SurfaceRenderer, GlyphsAreDrawnInTheirHelixColour)
{
  // Vertical glyphs on the front of a grey sphere, helix angle +90: red.
  render::FiberGlyphs glyphs;
  for (int k = -6; k <= 6; ++k)
    {
      const double a = 0.1 * k;
      glyphs.starts.push_back(
        {{float(std::sin(a)), float(std::cos(a)), -0.2f}});
      glyphs.directions.push_back({{0, 0, 1}});
      glyphs.helix_angles.push_back(90);
    }
  glyphs.line_width = 3;
  auto view         = small_view();
  view.glyph_length = 0.4f;
  const auto red    = [](const std::uint8_t *p) {
    return p[0] > 140 && p[1] < 60 && p[2] < 80;
  };
  const auto with    = renderer().render(sphere(), view, &glyphs);
  const auto without = renderer().render(sphere(), view);
  EXPECT_GT(count_pixels(with, 0, 200, red), 100u);
  EXPECT_EQ(count_pixels(without, 0, 200, red), 0u);
}

TEST(SurfaceRenderer, TagsUseThePaletteAndTheLegend)
{
  auto mesh = sphere();
  for (const auto &t : mesh.triangles)
    mesh.triangle_tags.push_back(
      mesh.points[t[0]][2] + mesh.points[t[1]][2] + mesh.points[t[2]][2] > 0
        ? 1
        : 2);
  mesh.tag_names   = {{1, "base"}, {2, "apex"}};
  const auto image = renderer().render(mesh, small_view());
  // Category 1 is orange, category 2 green.
  const auto *upper = image.pixel(100, 40);
  const auto *lower = image.pixel(100, 120);
  EXPECT_GT(upper[0], upper[2] + 60);
  EXPECT_GT(lower[1], lower[0] + 40);
  // Unlit legend swatches in the upper right corner.
  const auto legend = [&](const render::Color &c) {
    std::size_t n = 0;
    for (unsigned y = 0; y < 60; ++y)
      for (unsigned x = 120; x < 200; ++x)
        n += near_colour(image.pixel(x, y), c, 0);
    return n;
  };
  EXPECT_GE(legend(render::Colormap::category(1)), 50u);
  EXPECT_GE(legend(render::Colormap::category(2)), 50u);
}

TEST(SurfaceRenderer, PerspectiveDiffersFromOrthographic)
{
  const auto mesh        = sphere_with_coordinate(0);
  auto       view        = small_view();
  const auto ortho       = renderer().render(mesh, view);
  view.camera.projection = render::Projection::perspective;
  const auto perspective = renderer().render(mesh, view);
  EXPECT_FALSE(is_background(perspective, 100, 80));
  EXPECT_TRUE(is_background(perspective, 0, 0));
  EXPECT_GT(render::compare_images(ortho, perspective).dissimilarity, 1e-3);
}

TEST(SurfaceRenderer, AnotherColormapFailsTheComparison)
{
  const auto mesh     = sphere_with_coordinate(2);
  auto       view     = small_view();
  view.colour_bar     = true;
  const auto baseline = renderer().render(mesh, view);
  EXPECT_EQ(render::compare_images(baseline, renderer().render(mesh, view))
              .dissimilarity,
            0);
  view.colormap = render::ColormapKind::diverging;
  EXPECT_GT(render::compare_images(baseline, renderer().render(mesh, view))
              .dissimilarity,
            1e-3);
}

TEST(SurfaceRenderer, RejectsMismatchedInput)
{
  auto mesh = sphere_with_coordinate(2);
  mesh.scalar->values.pop_back();
  EXPECT_THROW(renderer().render(mesh, small_view()), std::invalid_argument);

  auto tagged = sphere();
  tagged.triangle_tags.assign(3, 1);
  EXPECT_THROW(renderer().render(tagged, small_view()), std::invalid_argument);

  auto view      = small_view();
  view.colouring = render::View3D::Colouring::scalar;
  EXPECT_THROW(renderer().render(sphere(), view), std::invalid_argument);

  EXPECT_THROW(renderer().render(render::SurfaceMesh{}, small_view()),
               std::invalid_argument);
}
