// Surface rendering: camera fit, lighting, clipping with a stencil-capped
// cut, glyphs, supersampling, and the ImGui overlay (title, bars, legend).
#include "render/backends/surface_renderer.h"

#include "render/backends/figure_renderer.h"
#include "render/backends/imgui_overlay.h"
#include "render/backends/osmesa_context.h"
#include "render/core/axis_ticks.h"

#include <GL/gl.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>
#include <stdexcept>

namespace render
{
  namespace
  {
    using Vec = std::array<double, 3>;

    Vec
    to_vec(const Point3 &p)
    {
      return {{p[0], p[1], p[2]}};
    }

    Vec
    operator+(const Vec &a, const Vec &b)
    {
      return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}};
    }

    Vec
    operator-(const Vec &a, const Vec &b)
    {
      return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
    }

    Vec
    operator*(const double s, const Vec &a)
    {
      return {{s * a[0], s * a[1], s * a[2]}};
    }

    double
    dot(const Vec &a, const Vec &b)
    {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    }

    Vec
    cross(const Vec &a, const Vec &b)
    {
      return {{a[1] * b[2] - a[2] * b[1],
               a[2] * b[0] - a[0] * b[2],
               a[0] * b[1] - a[1] * b[0]}};
    }

    double
    norm(const Vec &a)
    {
      return std::sqrt(dot(a, a));
    }

    /// @p a scaled to unit length; @p fallback if it has none.
    Vec
    normalized(const Vec &a, const Vec &fallback)
    {
      const double length = norm(a);
      return length > 0 ? (1 / length) * a : fallback;
    }

    /// A unit vector perpendicular to unit @p a.
    Vec
    perpendicular(const Vec &a)
    {
      const Vec other = std::abs(a[0]) < 0.9 ? Vec{{1, 0, 0}} : Vec{{0, 1, 0}};
      return normalized(cross(a, other), {{0, 0, 1}});
    }

    void
    require(const bool condition, const std::string &message)
    {
      if (!condition)
        throw std::invalid_argument("SurfaceRenderer: " + message);
    }

    void
    check_input(const SurfaceMesh &mesh,
                const View3D      &view,
                const FiberGlyphs *glyphs)
    {
      require(view.width > 0 && view.height > 0, "empty image size");
      require(view.supersampling >= 1 && view.supersampling <= 4,
              "supersampling must be 1 to 4");
      for (const auto &t : mesh.triangles)
        require(t[0] < mesh.points.size() && t[1] < mesh.points.size() &&
                  t[2] < mesh.points.size(),
                "triangle index beyond the points");
      if (mesh.scalar)
        require(mesh.scalar->values.size() == mesh.points.size(),
                "scalar field '" + mesh.scalar->name +
                  "' needs one value per point");
      if (mesh.warp)
        require(mesh.warp->values.size() == mesh.points.size(),
                "warp field '" + mesh.warp->name +
                  "' needs one vector per point");
      require(mesh.triangle_tags.empty() ||
                mesh.triangle_tags.size() == mesh.triangles.size(),
              "triangle tags need one tag per triangle");
      require(view.colouring != View3D::Colouring::scalar ||
                mesh.scalar.has_value(),
              "scalar colouring of a mesh without a scalar field");
      require(view.colouring != View3D::Colouring::tags ||
                !mesh.triangle_tags.empty(),
              "tag colouring of a mesh without tags");
      if (glyphs != nullptr)
        require(glyphs->directions.size() == glyphs->starts.size() &&
                  glyphs->helix_angles.size() == glyphs->starts.size(),
                "glyphs need one direction and helix angle per start point");
      require(!mesh.points.empty() ||
                (glyphs != nullptr && !glyphs->starts.empty()),
              "nothing to draw");
    }

    View3D::Colouring
    resolve_colouring(const SurfaceMesh &mesh, const View3D::Colouring asked)
    {
      if (asked != View3D::Colouring::automatic)
        return asked;
      if (mesh.scalar)
        return View3D::Colouring::scalar;
      if (!mesh.triangle_tags.empty())
        return View3D::Colouring::tags;
      return View3D::Colouring::uniform;
    }

    struct Range
    {
      double min, max;
    };

    Range
    scalar_range(const std::vector<float> &values, const View3D &view)
    {
      double lo = std::numeric_limits<double>::infinity();
      double hi = -lo;
      for (const float v : values)
        if (std::isfinite(v))
          {
            lo = std::min(lo, double(v));
            hi = std::max(hi, double(v));
          }
      if (!std::isfinite(lo))
        lo = 0, hi = 1;
      if (view.colormap == ColormapKind::diverging)
        {
          // Zero stays white.
          const double extent = std::max(std::abs(lo), std::abs(hi));
          lo                  = -extent;
          hi                  = extent;
        }
      if (lo == hi)
        lo -= 0.5, hi += 0.5;
      const Range range{view.scalar_min ? *view.scalar_min : lo,
                        view.scalar_max ? *view.scalar_max : hi};
      require(range.min < range.max, "scalar range is empty");
      return range;
    }

    struct Box
    {
      Vec min, max;
    };

    Box
    bounding_box(const std::vector<Vec> &points)
    {
      constexpr double huge = std::numeric_limits<double>::max();
      Box              box{{{huge, huge, huge}}, {{-huge, -huge, -huge}}};
      for (const Vec &p : points)
        for (unsigned c = 0; c < 3; ++c)
          {
            box.min[c] = std::min(box.min[c], p[c]);
            box.max[c] = std::max(box.max[c], p[c]);
          }
      return box;
    }

    /// Eye, target and up of the view and the radius of the sphere about
    /// the target that holds the scene.
    struct CameraFrame
    {
      Vec    eye, target, up;
      double radius;
    };

    CameraFrame
    camera_frame(const Camera           &camera,
                 const Vec              &box_min,
                 const Vec              &box_max,
                 const std::vector<Vec> &scene_points,
                 const double            viewport_aspect)
    {
      CameraFrame frame;
      frame.target = camera.preset == CameraPreset::custom
                       ? to_vec(camera.target)
                       : 0.5 * (box_min + box_max);
      // About the points, not the box corners: a sphere fills the view.
      frame.radius = 0;
      for (const Vec &p : scene_points)
        frame.radius = std::max(frame.radius, norm(p - frame.target));
      if (!(frame.radius > 0))
        frame.radius = 1;

      if (camera.preset == CameraPreset::custom)
        {
          frame.eye = to_vec(camera.eye);
          frame.up  = to_vec(camera.up);
          require(norm(frame.eye - frame.target) > 0,
                  "custom camera eye equals its target");
          return frame;
        }

      const Vec axis = normalized(to_vec(camera.long_axis), {{0, 0, 1}});
      const Vec a    = to_vec(camera.anterior);
      const Vec anterior =
        normalized(a - dot(a, axis) * axis, perpendicular(axis));
      Vec direction{};
      switch (camera.preset)
        {
          case CameraPreset::anterior:
            direction = anterior;
            frame.up  = axis;
            break;
          case CameraPreset::posterior:
            direction = -1.0 * anterior;
            frame.up  = axis;
            break;
          case CameraPreset::basal:
            direction = axis;
            frame.up  = anterior;
            break;
          case CameraPreset::apical:
            direction = -1.0 * axis;
            frame.up  = anterior;
            break;
          case CameraPreset::custom:
            break;
        }
      // Far enough for the bounding sphere to fit the narrower field of
      // view under perspective; the distance does not matter otherwise.
      double distance = 2 * frame.radius;
      if (camera.projection == Projection::perspective)
        {
          const double half_v = camera.field_of_view * M_PI / 360;
          const double half_h = std::atan(viewport_aspect * std::tan(half_v));
          distance = 1.05 * frame.radius / std::sin(std::min(half_v, half_h));
        }
      frame.eye = frame.target + distance * direction;
      return frame;
    }

    void
    set_projection(const Camera      &camera,
                   const CameraFrame &frame,
                   const double       aspect)
    {
      const double distance = norm(frame.eye - frame.target);
      const double margin   = 1.06 * frame.radius;
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      if (camera.projection == Projection::orthographic)
        {
          const double half = margin / std::max(camera.zoom, 1e-3f);
          const double w    = aspect >= 1 ? half * aspect : half;
          const double h    = aspect >= 1 ? half : half / aspect;
          glOrtho(-w, w, -h, h, distance - margin, distance + margin);
        }
      else
        {
          const double near_plane =
            std::max(distance - margin, 1e-3 * distance);
          const double far_plane = distance + margin;
          const double h         = near_plane *
                           std::tan(camera.field_of_view * M_PI / 360) /
                           std::max(camera.zoom, 1e-3f);
          glFrustum(-h * aspect, h * aspect, -h, h, near_plane, far_plane);
        }
    }

    void
    set_look_at(const CameraFrame &frame)
    {
      const Vec forward = normalized(frame.target - frame.eye, {{0, 0, -1}});
      Vec       side    = cross(forward, frame.up);
      if (!(norm(side) > 1e-9 * norm(frame.up)))
        side = cross(forward, perpendicular(forward));
      side          = normalized(side, {{1, 0, 0}});
      const Vec  up = cross(side, forward);
      const Vec &e  = frame.eye;
      // Column-major, as OpenGL reads it.
      const GLdouble m[16] = {side[0],
                              up[0],
                              -forward[0],
                              0,
                              side[1],
                              up[1],
                              -forward[1],
                              0,
                              side[2],
                              up[2],
                              -forward[2],
                              0,
                              -dot(side, e),
                              -dot(up, e),
                              dot(forward, e),
                              1};
      glMatrixMode(GL_MODELVIEW);
      glLoadMatrixd(m);
    }

    /// A headlight from above left of the viewer plus ambient light, both
    /// sides lit; set with an identity modelview so it moves with the eye.
    void
    set_lighting()
    {
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      const GLfloat position[] = {-0.35f, 0.45f, 1.0f, 0.0f};
      const GLfloat diffuse[]  = {0.66f, 0.66f, 0.66f, 1.0f};
      const GLfloat specular[] = {0.2f, 0.2f, 0.2f, 1.0f};
      const GLfloat ambient[]  = {0.0f, 0.0f, 0.0f, 1.0f};
      const GLfloat scene[]    = {0.3f, 0.3f, 0.3f, 1.0f};
      glLightfv(GL_LIGHT0, GL_POSITION, position);
      glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
      glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
      glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
      glLightModelfv(GL_LIGHT_MODEL_AMBIENT, scene);
      glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
      // Highlights stay white over textured (colormapped) surfaces.
      glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
      const GLfloat shine[] = {1.0f, 1.0f, 1.0f, 1.0f};
      glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, shine);
      glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
      glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
      glEnable(GL_COLOR_MATERIAL);
      glEnable(GL_LIGHT0);
      // A weak fill light from the lower right keeps grazing sides readable.
      const GLfloat fill_position[] = {0.6f, -0.3f, 0.5f, 0.0f};
      const GLfloat fill_diffuse[]  = {0.2f, 0.2f, 0.2f, 1.0f};
      glLightfv(GL_LIGHT1, GL_POSITION, fill_position);
      glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_diffuse);
      glLightfv(GL_LIGHT1, GL_SPECULAR, ambient);
      glLightfv(GL_LIGHT1, GL_AMBIENT, ambient);
      glEnable(GL_LIGHT1);
      glEnable(GL_NORMALIZE);
      glShadeModel(GL_SMOOTH);
    }

    /// The surface expanded to three vertices per triangle, so that tags
    /// can colour faces while normals stay smooth per point.
    struct SurfaceArrays
    {
      std::vector<GLfloat> positions, normals, colours, texture_coordinates;

      GLsizei
      n_vertices() const
      {
        return GLsizei(positions.size() / 3);
      }
    };

    /// Tag k gets category k, negative tags counted from the end.
    Color
    tag_colour(const int tag)
    {
      const int n = int(Colormap::n_categories());
      return Colormap::category(std::size_t((tag % n + n) % n));
    }

    SurfaceArrays
    surface_arrays(const SurfaceMesh      &mesh,
                   const std::vector<Vec> &points,
                   const View3D           &view,
                   const View3D::Colouring colouring,
                   const Range            &range)
    {
      std::vector<Vec> point_normals(points.size(), Vec{{0, 0, 0}});
      for (const auto &t : mesh.triangles)
        {
          // Area-weighted: the cross product's length is twice the area.
          const Vec n =
            cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
          for (const unsigned i : t)
            point_normals[i] = point_normals[i] + n;
        }

      SurfaceArrays     arrays;
      const std::size_t n = 3 * mesh.triangles.size();
      arrays.positions.reserve(3 * n);
      arrays.normals.reserve(3 * n);
      arrays.colours.reserve(3 * n);
      for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
        {
          Color face = view.surface_colour;
          if (colouring == View3D::Colouring::tags)
            {
              face = tag_colour(mesh.triangle_tags[k]);
            }
          if (colouring == View3D::Colouring::scalar)
            face = Color{1, 1, 1};
          for (const unsigned i : mesh.triangles[k])
            {
              const Vec normal = normalized(point_normals[i], {{0, 0, 1}});
              for (unsigned c = 0; c < 3; ++c)
                {
                  arrays.positions.push_back(GLfloat(points[i][c]));
                  arrays.normals.push_back(GLfloat(normal[c]));
                }
              arrays.colours.insert(arrays.colours.end(),
                                    {face.r, face.g, face.b});
              if (colouring == View3D::Colouring::scalar)
                {
                  const double v = mesh.scalar->values[i];
                  const double t =
                    std::isfinite(v)
                      ? std::clamp((v - range.min) / (range.max - range.min),
                                   0.0,
                                   1.0)
                      : 0.0;
                  arrays.texture_coordinates.push_back(GLfloat(t));
                }
            }
        }
      return arrays;
    }

    constexpr int colormap_texels = 256;

    /// A 1D texture of the colormap; texel centres hold t = k / 255.
    GLuint
    colormap_texture(const ColormapKind kind)
    {
      const Colormap            colormap(kind);
      std::vector<std::uint8_t> texels(4 * colormap_texels);
      for (int k = 0; k < colormap_texels; ++k)
        {
          const Color c     = colormap(double(k) / (colormap_texels - 1));
          texels[4 * k + 0] = std::uint8_t(std::lround(255 * c.r));
          texels[4 * k + 1] = std::uint8_t(std::lround(255 * c.g));
          texels[4 * k + 2] = std::uint8_t(std::lround(255 * c.b));
          texels[4 * k + 3] = 255;
        }
      GLuint texture = 0;
      glGenTextures(1, &texture);
      glBindTexture(GL_TEXTURE_1D, texture);
      const GLint filter =
        kind == ColormapKind::categorical ? GL_NEAREST : GL_LINEAR;
      glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, filter);
      glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, filter);
      glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glTexImage1D(GL_TEXTURE_1D,
                   0,
                   GL_RGBA8,
                   colormap_texels,
                   0,
                   GL_RGBA,
                   GL_UNSIGNED_BYTE,
                   texels.data());
      glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
      // Map [0, 1] onto the texel centres so that the ends are exact.
      glMatrixMode(GL_TEXTURE);
      glLoadIdentity();
      glTranslated(0.5 / colormap_texels, 0, 0);
      glScaled(double(colormap_texels - 1) / colormap_texels, 1, 1);
      glMatrixMode(GL_MODELVIEW);
      return texture;
    }

    void
    draw_arrays(const SurfaceArrays &arrays, const bool with_attributes)
    {
      glEnableClientState(GL_VERTEX_ARRAY);
      glVertexPointer(3, GL_FLOAT, 0, arrays.positions.data());
      if (with_attributes)
        {
          glEnableClientState(GL_NORMAL_ARRAY);
          glNormalPointer(GL_FLOAT, 0, arrays.normals.data());
          glEnableClientState(GL_COLOR_ARRAY);
          glColorPointer(3, GL_FLOAT, 0, arrays.colours.data());
          if (!arrays.texture_coordinates.empty())
            {
              glEnableClientState(GL_TEXTURE_COORD_ARRAY);
              glTexCoordPointer(1,
                                GL_FLOAT,
                                0,
                                arrays.texture_coordinates.data());
            }
        }
      glDrawArrays(GL_TRIANGLES, 0, arrays.n_vertices());
      glDisableClientState(GL_VERTEX_ARRAY);
      glDisableClientState(GL_NORMAL_ARRAY);
      glDisableClientState(GL_COLOR_ARRAY);
      glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    }

    /// The cut face: a quad on the plane covering the scene, drawn where a
    /// ray crosses the kept surface an odd number of times (stencil parity).
    void
    draw_cap(const SurfaceArrays &arrays,
             const ClipPlane     &clip,
             const CameraFrame   &frame)
    {
      glClear(GL_STENCIL_BUFFER_BIT);
      glEnable(GL_STENCIL_TEST);
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glDepthMask(GL_FALSE);
      glDisable(GL_DEPTH_TEST);
      glStencilFunc(GL_ALWAYS, 0, ~0u);
      glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
      draw_arrays(arrays, false);

      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glDepthMask(GL_TRUE);
      glEnable(GL_DEPTH_TEST);
      glStencilFunc(GL_NOTEQUAL, 0, ~0u);
      glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
      // On the plane itself, which the clip test would cut at random.
      glDisable(GL_CLIP_PLANE0);
      const Vec normal = normalized(to_vec(clip.normal), {{0, 0, 1}});
      const Vec point  = to_vec(clip.point);
      const Vec centre =
        frame.target - dot(frame.target - point, normal) * normal;
      const Vec u = 2 * frame.radius * perpendicular(normal);
      const Vec v = cross(normal, u);
      glColor3f(clip.cut_colour.r, clip.cut_colour.g, clip.cut_colour.b);
      glBegin(GL_QUADS);
      for (const Vec &corner :
           {centre - u - v, centre + u - v, centre + u + v, centre - u + v})
        glVertex3d(corner[0], corner[1], corner[2]);
      glEnd();
      glEnable(GL_CLIP_PLANE0);
      glDisable(GL_STENCIL_TEST);
    }

    /// Segments where the plane cuts the triangles.
    std::vector<Vec>
    cut_outline(const SurfaceMesh      &mesh,
                const std::vector<Vec> &points,
                const ClipPlane        &clip)
    {
      const Vec        normal = normalized(to_vec(clip.normal), {{0, 0, 1}});
      const double     offset = dot(normal, to_vec(clip.point));
      std::vector<Vec> segments;
      for (const auto &t : mesh.triangles)
        {
          std::array<double, 3> d;
          for (unsigned c = 0; c < 3; ++c)
            d[c] = dot(normal, points[t[c]]) - offset;
          for (unsigned c = 0; c < 3; ++c)
            {
              const unsigned next = (c + 1) % 3;
              if ((d[c] >= 0) != (d[next] >= 0))
                {
                  const double s = d[c] / (d[c] - d[next]);
                  segments.push_back(points[t[c]] +
                                     s * (points[t[next]] - points[t[c]]));
                }
            }
        }
      return segments;
    }

    Image
    downsample(const Image &image, const unsigned factor)
    {
      if (factor == 1)
        return image;
      Image          small(image.width / factor, image.height / factor);
      const unsigned area = factor * factor;
      for (unsigned y = 0; y < small.height; ++y)
        for (unsigned x = 0; x < small.width; ++x)
          for (unsigned c = 0; c < 4; ++c)
            {
              unsigned sum = 0;
              for (unsigned j = 0; j < factor; ++j)
                for (unsigned i = 0; i < factor; ++i)
                  sum += image.pixel(factor * x + i, factor * y + j)[c];
              small.pixel(x, y)[c] = std::uint8_t((sum + area / 2) / area);
            }
      return small;
    }

    /// Puts @p image into the current context's colour buffer.
    void
    upload(const Image &image)
    {
      std::vector<std::uint8_t> rows(image.rgba.size());
      const std::size_t         row = std::size_t(image.width) * 4;
      for (unsigned y = 0; y < image.height; ++y)
        std::memcpy(rows.data() + y * row,
                    image.rgba.data() + (image.height - 1 - y) * row,
                    row);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      glOrtho(0, image.width, 0, image.height, -1, 1);
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      glDisable(GL_DEPTH_TEST);
      glDisable(GL_LIGHTING);
      glDisable(GL_TEXTURE_1D);
      glDisable(GL_CLIP_PLANE0);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
      glRasterPos2i(0, 0);
      glDrawPixels(GLsizei(image.width),
                   GLsizei(image.height),
                   GL_RGBA,
                   GL_UNSIGNED_BYTE,
                   rows.data());
    }

    ImU32
    to_imgui(const Color &c)
    {
      return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 1.0f));
    }

    /// A colour bar as the overlay draws it.
    struct ColourBar
    {
      std::string  label;
      Range        range;
      ColormapKind colormap;
    };

    std::string
    bar_label(const std::string &name, const std::string &unit)
    {
      if (unit.empty())
        return name;
      return name + " [" + unit + "]";
    }

    /// Text turned a quarter counter-clockwise, centred on @p centre.
    void
    add_vertical_text(ImDrawList        *list,
                      ImFont            *font,
                      const float        size,
                      const ImVec2      &centre,
                      const ImVec2      &display,
                      const ImU32        colour,
                      const std::string &text)
    {
      // Laid out around the display centre (ImGui culls glyphs outside the
      // display), then rotated into place.
      const ImVec2 extent = font->CalcTextSizeA(size, FLT_MAX, 0, text.c_str());
      const ImVec2 middle(display.x / 2, display.y / 2);
      const int    first = list->VtxBuffer.Size;
      list->AddText(font,
                    size,
                    ImVec2(middle.x - extent.x / 2, middle.y - extent.y / 2),
                    colour,
                    text.c_str());
      for (int i = first; i < list->VtxBuffer.Size; ++i)
        {
          ImVec2      &p = list->VtxBuffer[i].pos;
          const ImVec2 d(p.x - middle.x, p.y - middle.y);
          p = ImVec2(centre.x + d.y, centre.y - d.x);
        }
    }
  } // namespace

  std::string
  SurfaceRenderer::default_font_file()
  {
    return FigureRenderer::default_font_file();
  }

  SurfaceRenderer::SurfaceRenderer(const float font_size, std::string font_file)
      : context_(std::make_unique<OsmesaContext>(16, 16))
      , overlay_(std::make_unique<ImguiOverlay>(font_size, font_file))
  {
  }

  SurfaceRenderer::~SurfaceRenderer()
  {
    // The font texture belongs to this context, not to whichever is current.
    context_->resize(16, 16);
    overlay_.reset();
  }

  Image
  SurfaceRenderer::render(const SurfaceMesh &mesh,
                          const View3D      &view,
                          const FiberGlyphs *glyphs)
  {
    // 1. Check the input; warp the points.
    check_input(mesh, view, glyphs);
    const View3D::Colouring colouring = resolve_colouring(mesh, view.colouring);
    std::vector<Vec>        points(mesh.points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      {
        points[i] = to_vec(mesh.points[i]);
        if (mesh.warp)
          points[i] =
            points[i] + double(view.warp_scale) * to_vec(mesh.warp->values[i]);
      }
    const Range range      = colouring == View3D::Colouring::scalar
                               ? scalar_range(mesh.scalar->values, view)
                               : Range{0, 1};
    const bool  has_glyphs = glyphs != nullptr && !glyphs->starts.empty();

    // 2. Layout of the overlay in final pixels: a title band on top and
    //    colour bars stacked in a column on the right; the 3D view gets
    //    the rest.
    const float            fs          = overlay_->font_size();
    const float            pad         = 0.6f * fs;
    const float            bar_width   = 1.1f * fs;
    const float            tick_length = 0.4f * fs;
    const float            legend_row  = 1.3f * fs;
    std::vector<ColourBar> bars;
    if (view.colour_bar && colouring == View3D::Colouring::scalar)
      bars.push_back({bar_label(mesh.scalar->name, mesh.scalar->unit),
                      range,
                      view.colormap});
    if (view.colour_bar && has_glyphs)
      bars.push_back({"Helix angle [deg]",
                      {-glyphs->helix_angle_limit, glyphs->helix_angle_limit},
                      view.glyph_colormap});
    float column = 0;
    for (const ColourBar &bar : bars)
      {
        const AxisTicks ticks  = ticks_within(bar.range.min, bar.range.max, 5);
        float           widest = 0;
        for (const double v : ticks.values)
          widest =
            std::max(widest,
                     overlay_->font()
                       ->CalcTextSizeA(fs, FLT_MAX, 0, ticks.label(v).c_str())
                       .x);
        column = std::max(column,
                          pad + fs + pad + bar_width + tick_length + pad / 2 +
                            widest + pad);
      }
    // The tag legend heads the column.
    std::vector<std::pair<int, std::string>> legend;
    float                                    legend_height = 0;
    if (colouring == View3D::Colouring::tags)
      {
        float widest = 0;
        for (const int tag : std::set<int>(mesh.triangle_tags.begin(),
                                           mesh.triangle_tags.end()))
          {
            const auto named = mesh.tag_names.find(tag);
            legend.emplace_back(tag,
                                named != mesh.tag_names.end()
                                  ? named->second
                                  : "tag " + std::to_string(tag));
            widest = std::max(
              widest,
              overlay_->font()
                ->CalcTextSizeA(fs, FLT_MAX, 0, legend.back().second.c_str())
                .x);
          }
        column        = std::max(column, pad + fs + pad + widest + pad);
        legend_height = pad + legend_row * legend.size();
      }
    const float top =
      view.title.empty() ? 0.0f : pad + overlay_->title_size() + pad;
    const unsigned view_width =
      unsigned(std::max(1.0f, std::round(float(view.width) - column)));
    const unsigned view_height =
      unsigned(std::max(1.0f, std::round(float(view.height) - top)));

    // 3. The 3D scene at supersampled size.
    const unsigned s = view.supersampling;
    context_->resize(view.width * s, view.height * s);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(view.background.r,
                 view.background.g,
                 view.background.b,
                 view.background.a);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glViewport(0, 0, GLsizei(view_width * s), GLsizei(view_height * s));

    // The camera fits what is drawn (the kept side of the clip plane) or
    // the caller's fixed box; glyph lengths scale with the whole scene.
    std::vector<Vec> scene_points = points;
    if (has_glyphs)
      for (const Point3 &p : glyphs->starts)
        scene_points.push_back(to_vec(p));
    std::vector<Vec> fit_points;
    if (view.camera.fit_box)
      {
        const auto &[low, high] = *view.camera.fit_box;
        for (unsigned corner = 0; corner < 8; ++corner)
          fit_points.push_back({{(corner & 1) ? high[0] : low[0],
                                 (corner & 2) ? high[1] : low[1],
                                 (corner & 4) ? high[2] : low[2]}});
      }
    else if (view.clip)
      {
        const Vec    n = normalized(to_vec(view.clip->normal), {{0, 0, 1}});
        const double offset = dot(n, to_vec(view.clip->point));
        for (const Vec &p : scene_points)
          if (dot(n, p) >= offset)
            fit_points.push_back(p);
      }
    if (fit_points.empty())
      fit_points = scene_points;
    const Box         scene_box = bounding_box(scene_points);
    const Box         fit_box   = bounding_box(fit_points);
    const double      aspect    = double(view_width) / view_height;
    const CameraFrame frame =
      camera_frame(view.camera, fit_box.min, fit_box.max, fit_points, aspect);
    set_projection(view.camera, frame, aspect);
    set_lighting();
    set_look_at(frame);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDisable(GL_CULL_FACE);
    if (view.clip)
      {
        const Vec      n = normalized(to_vec(view.clip->normal), {{0, 0, 1}});
        const GLdouble eq[4] = {n[0],
                                n[1],
                                n[2],
                                -dot(n, to_vec(view.clip->point))};
        glClipPlane(GL_CLIP_PLANE0, eq);
        glEnable(GL_CLIP_PLANE0);
      }
    // Lines on the surface (glyphs, the cut outline) win the depth test.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 2.0f);

    if (colouring != View3D::Colouring::hidden && !mesh.triangles.empty())
      {
        const SurfaceArrays arrays =
          surface_arrays(mesh, points, view, colouring, range);
        GLuint texture = 0;
        if (colouring == View3D::Colouring::scalar)
          {
            texture = colormap_texture(view.colormap);
            glEnable(GL_TEXTURE_1D);
          }
        glEnable(GL_LIGHTING);
        draw_arrays(arrays, true);
        glDisable(GL_LIGHTING);
        glDisable(GL_TEXTURE_1D);
        if (texture != 0)
          glDeleteTextures(1, &texture);

        if (view.clip)
          {
            if (view.clip->fill_cut)
              draw_cap(arrays, *view.clip, frame);
            const std::vector<Vec> outline =
              cut_outline(mesh, points, *view.clip);
            glDisable(GL_CLIP_PLANE0);
            glLineWidth(1.5f * s);
            const Color &c = view.clip->outline_colour;
            glColor3f(c.r, c.g, c.b);
            glBegin(GL_LINES);
            for (const Vec &p : outline)
              glVertex3d(p[0], p[1], p[2]);
            glEnd();
            glEnable(GL_CLIP_PLANE0);
          }
      }

    if (has_glyphs)
      {
        const double   length = view.glyph_length > 0
                                  ? view.glyph_length
                                  : 0.03 * norm(scene_box.max - scene_box.min);
        const Colormap colormap(view.glyph_colormap);
        const double   limit = std::max(1e-6f, glyphs->helix_angle_limit);
        glLineWidth(glyphs->line_width * s);
        glBegin(GL_LINES);
        for (std::size_t k = 0; k < glyphs->starts.size(); ++k)
          {
            const Vec start = to_vec(glyphs->starts[k]);
            const Vec end =
              start +
              length * normalized(to_vec(glyphs->directions[k]), {{0, 0, 0}});
            const Color c =
              colormap((double(glyphs->helix_angles[k]) + limit) / (2 * limit));
            glColor3f(c.r, c.g, c.b);
            glVertex3d(start[0], start[1], start[2]);
            glVertex3d(end[0], end[1], end[2]);
          }
        glEnd();
      }
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_TEST);
    const Image scene = downsample(context_->read_pixels(), s);

    // 4. The overlay at final size over the scene.
    context_->resize(view.width, view.height);
    glViewport(0, 0, GLsizei(view.width), GLsizei(view.height));
    upload(scene);
    const ImVec2 display(float(view.width), float(view.height));
    ImDrawList  *list        = overlay_->begin_frame(view.width, view.height);
    ImFont      *font        = overlay_->font();
    const ImU32  text_colour = cie_lightness(view.background) < 50
                                 ? IM_COL32(235, 235, 235, 255)
                                 : IM_COL32(20, 20, 20, 255);

    if (!view.title.empty())
      {
        const float  size   = overlay_->title_size();
        const ImVec2 extent = overlay_->title_font()->CalcTextSizeA(
          size, FLT_MAX, 0, view.title.c_str());
        list->AddText(overlay_->title_font(),
                      size,
                      ImVec2((display.x - extent.x) / 2, pad),
                      text_colour,
                      view.title.c_str());
      }

    // Colour bars: label turned along the bar, gradient row by row with
    // the colormap's exact colours, ticks and their labels on the right.
    if (!bars.empty())
      {
        const float bars_top = top + legend_height;
        const float slot     = (display.y - bars_top - pad) / bars.size();
        const float x_text   = display.x - column + pad + fs / 2;
        const float x0       = display.x - column + pad + fs + pad;
        const float x1       = x0 + bar_width;
        for (std::size_t b = 0; b < bars.size(); ++b)
          {
            const ColourBar &bar = bars[b];
            const float      y0 =
              std::round(bars_top + pad + b * slot + 0.1f * slot);
            const float y1 =
              std::round(bars_top + pad + (b + 1) * slot - 0.1f * slot - pad);
            const Colormap colormap(bar.colormap);
            for (float y = y0; y < y1; y += 1)
              {
                const double t = (y1 - (y + 0.5)) / (y1 - y0);
                list->AddRectFilled(ImVec2(x0, y),
                                    ImVec2(x1, std::min(y + 1, y1)),
                                    to_imgui(colormap(t)));
              }
            list->AddRect(ImVec2(x0, y0),
                          ImVec2(x1, y1),
                          text_colour,
                          0,
                          ImDrawFlags_None,
                          1.0f);
            const AxisTicks ticks =
              ticks_within(bar.range.min, bar.range.max, 5);
            for (const double v : ticks.values)
              {
                const float y =
                  float(y1 - (v - bar.range.min) /
                               (bar.range.max - bar.range.min) * (y1 - y0));
                list->AddLine(ImVec2(x1, y),
                              ImVec2(x1 + tick_length, y),
                              text_colour,
                              1.0f);
                const std::string label = ticks.label(v);
                list->AddText(font,
                              fs,
                              ImVec2(x1 + tick_length + pad / 2, y - fs / 2),
                              text_colour,
                              label.c_str());
              }
            add_vertical_text(list,
                              font,
                              fs,
                              ImVec2(x_text, (y0 + y1) / 2),
                              display,
                              text_colour,
                              bar.label);
          }
      }

    // Tag legend: unlit swatches of the face colours and the tag names.
    for (std::size_t i = 0; i < legend.size(); ++i)
      {
        const ImVec2 swatch(display.x - column + pad,
                            top + pad + legend_row * i);
        list->AddRectFilled(swatch,
                            ImVec2(swatch.x + fs, swatch.y + fs),
                            to_imgui(tag_colour(legend[i].first)));
        list->AddRect(swatch,
                      ImVec2(swatch.x + fs, swatch.y + fs),
                      text_colour);
        list->AddText(font,
                      fs,
                      ImVec2(swatch.x + fs + pad, swatch.y),
                      text_colour,
                      legend[i].second.c_str());
      }

    overlay_->end_frame();
    return context_->read_pixels();
  }
} // namespace render
