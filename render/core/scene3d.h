// A 3D surface figure as plain data: triangulated surface with optional
// point fields and face tags, fibre glyphs, and the view. The solver fills
// it; SurfaceRenderer draws it. No solver types, no GL here.
#pragma once

#include "render/core/colormap.h"
#include "render/core/figure.h"

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace render
{
  using Point3 = std::array<float, 3>;

  /// One value per surface point, e.g. transmembrane potential.
  struct PointScalarField
  {
    std::string        name; ///< "Transmembrane potential"
    std::string        unit; ///< "mV"; shown as "name [unit]"
    std::vector<float> values;
  };

  /// One vector per surface point, e.g. the displacement [mesh units].
  struct PointVectorField
  {
    std::string         name;
    std::vector<Point3> values;
  };

  /**
   * A triangulated surface. Triangles index points; their orientation need
   * not be consistent for the lighting (both sides are lit) but smooth
   * normals are averaged from it, so a consistently oriented surface shades
   * best.
   */
  struct SurfaceMesh
  {
    std::vector<Point3>                  points;
    std::vector<std::array<unsigned, 3>> triangles;
    /// Per-point scalar, drawn through View3D::colormap.
    std::optional<PointScalarField> scalar;
    /// Per-point vector; points are drawn at x + View3D::warp_scale * v.
    std::optional<PointVectorField> warp;
    /// Empty, or one tag per triangle (e.g. a boundary id), drawn with the
    /// categorical palette: tag k gets Colormap::category(k).
    std::vector<int> triangle_tags;
    /// Legend text of each tag; unnamed tags are listed as "tag k".
    std::map<int, std::string> tag_names;

    /// Adds quad a-b-c-d as the triangles a-b-c and a-c-d.
    void
    add_quad(const std::array<unsigned, 4> &quad)
    {
      triangles.push_back({{quad[0], quad[1], quad[2]}});
      triangles.push_back({{quad[0], quad[2], quad[3]}});
    }

    /// Adds a tagged quad; keep triangle_tags one per triangle by tagging
    /// every triangle or none.
    void
    add_quad(const std::array<unsigned, 4> &quad, const int tag)
    {
      add_quad(quad);
      triangle_tags.insert(triangle_tags.end(), 2, tag);
    }
  };

  /// Line-segment glyphs of the fibre field, coloured by helix angle.
  struct FiberGlyphs
  {
    std::vector<Point3> starts;       ///< segment start points [mesh units]
    std::vector<Point3> directions;   ///< fibre directions, any length
    std::vector<float>  helix_angles; ///< [deg], one per segment
    /// The colours span [-limit, limit] [deg]; angles beyond are clamped.
    float helix_angle_limit = 90.0f;
    float line_width        = 2.0f; ///< [px] of the final image
  };

  enum class CameraPreset
  {
    anterior,  ///< looking from the anterior side, base up
    posterior, ///< looking from the posterior side, base up
    basal,     ///< looking down the long axis from the base, anterior up
    apical,    ///< looking up the long axis from the apex, anterior up
    custom     ///< Camera::eye, target and up as given
  };

  enum class Projection
  {
    orthographic,
    perspective
  };

  /**
   * Where the camera is. Presets look at the centre of the bounding box from
   * outside it, along directions built from the long axis and the anterior
   * direction; the projection is fitted so that the bounding sphere of the
   * box fills the 3D viewport.
   */
  struct Camera
  {
    CameraPreset preset = CameraPreset::anterior;
    Point3       eye{{0, -1, 0}};   ///< custom only [mesh units]
    Point3       target{{0, 0, 0}}; ///< custom only [mesh units]
    Point3       up{{0, 0, 1}};     ///< custom only
    /// Apex-to-base direction (the solver's idealized biventricle: +z).
    Point3 long_axis{{0, 0, 1}};
    /// Direction to the anterior side; with +z base and the RV at +x, +y
    /// puts the RV on the viewer's left in the anterior view.
    Point3     anterior{{0, 1, 0}};
    Projection projection    = Projection::orthographic;
    float      zoom          = 1.0f;  ///< > 1 magnifies
    float      field_of_view = 30.0f; ///< [deg] vertical, perspective only
    /// Fit the view to this box (low and high corners) instead of the
    /// drawn geometry, e.g. the undeformed mesh's box over an animation so
    /// that the camera stays still while the warp changes.
    std::optional<std::array<Point3, 2>> fit_box;
  };

  /// Keeps the half-space (x - point) . normal >= 0.
  struct ClipPlane
  {
    Point3 point{{0, 0, 0}};
    Point3 normal{{0, 0, 1}};
    /// Fill the cut face (needs a closed surface: the cap is where a ray
    /// crosses the kept surface an odd number of times).
    bool  fill_cut = true;
    Color cut_colour{0.87f, 0.76f, 0.72f};
    Color outline_colour{0.15f, 0.15f, 0.15f};
  };

  struct View3D
  {
    unsigned width  = 800; ///< [px]
    unsigned height = 600; ///< [px]
    Color    background{1, 1, 1};
    Camera   camera;

    /// Surface colour source; automatic: scalar if the mesh has one, else
    /// tags if it has them, else surface_colour.
    enum class Colouring
    {
      automatic,
      uniform,
      scalar,
      tags,
      hidden ///< surface not drawn (glyphs only)
    };
    Colouring    colouring = Colouring::automatic;
    ColormapKind colormap  = ColormapKind::sequential; ///< of the scalar
    /// Scalar range; unset: the data range, symmetric about 0 for the
    /// diverging map.
    std::optional<float> scalar_min, scalar_max;
    Color                surface_colour{0.8f, 0.8f, 0.8f};

    std::optional<ClipPlane> clip;
    float warp_scale = 1.0f; ///< multiplies SurfaceMesh::warp
    /// Glyph length [mesh units]; 0: 3 % of the bounding-box diagonal.
    float        glyph_length   = 0.0f;
    ColormapKind glyph_colormap = ColormapKind::diverging;

    std::string title;
    bool        colour_bar = true; ///< of the scalar and of the glyphs
    /// Rendered at this many times the size and box-filtered down
    /// (antialiasing); 1: off.
    unsigned supersampling = 2;
  };

  /**
   * A clip plane for a mid-ventricular short-axis slice: perpendicular to
   * the camera's long axis, through the middle of the mesh's extent along
   * it, keeping the apical half. View it with CameraPreset::basal.
   */
  ClipPlane
  mid_ventricular_slice(const SurfaceMesh &mesh, const Camera &camera);
} // namespace render
