// Saved states of a coupled run: surface VTUs written and read back exactly.
#include "app/outputs/saved_state.h"

#include "app/outputs/surface_figures.h"
#include "render/backends/png_file.h"
#include "solver/core/units.h"
#include "solver/io/surface_vtu.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace app
{
  namespace fs = std::filesystem;
  using solver::core::millisecond_per_second;

  namespace
  {
    fs::path
    surface_file(const fs::path    &run_folder,
                 const std::string &mesh,
                 const std::string &tag)
    {
      return run_folder / "vtu" / (mesh + "_surface_" + tag + ".vtu");
    }

    /// The inverse of vtu_surface(): vector v back to v_x, v_y, v_z.
    solver::geometry::BoundarySurface
    boundary_surface(const solver::io::QuadSurface &in, const fs::path &file)
    {
      solver::geometry::BoundarySurface surface;
      for (const auto &p : in.points)
        surface.points.emplace_back(p[0], p[1], p[2]);
      surface.quads  = in.quads;
      const auto ids = in.cell_data.find("boundary_id");
      if (ids == in.cell_data.end() || ids->second.size() != in.quads.size())
        throw std::runtime_error(file.string() +
                                 ": no boundary_id of every quadrilateral");
      surface.ids.assign(ids->second.begin(), ids->second.end());
      surface.point_fields = in.point_scalars;
      for (const auto &[name, packed] : in.point_vectors)
        for (unsigned c = 0; c < 3; ++c)
          {
            auto &values = surface.point_fields[name + "_" + char('x' + c)];
            for (std::size_t i = c; i < packed.size(); i += 3)
              values.push_back(packed[i]);
          }
      for (const auto &[name, values] : surface.point_fields)
        if (values.size() != surface.points.size())
          throw std::runtime_error(file.string() + ": point array '" + name +
                                   "' does not have one value per point");
      return surface;
    }

    solver::geometry::BoundarySurface
    read_surface(const fs::path                 &file,
                 double                         &time,
                 const std::vector<std::string> &needed)
    {
      const solver::io::QuadSurface in = solver::io::read_surface_vtu(file);
      if (!in.time)
        throw std::runtime_error(file.string() + ": no TimeValue");
      time         = *in.time;
      auto surface = boundary_surface(in, file);
      for (const std::string &name : needed)
        if (!surface.point_fields.count(name))
          throw std::runtime_error(file.string() + ": no point array '" + name +
                                   "'");
      return surface;
    }
  } // namespace

  std::string
  SavedState::tag(const unsigned frame)
  {
    char tag[16];
    std::snprintf(tag, sizeof tag, "%04u", frame);
    return tag;
  }

  std::string
  SavedState::when() const
  {
    char when[48];
    std::snprintf(when,
                  sizeof when,
                  "t = %.0f ms",
                  millisecond_per_second * time);
    return when;
  }

  std::vector<std::string>
  SavedState::fields()
  {
    std::vector<std::string> fields = ep_frame_fields();
    fields.insert(fields.end(),
                  mechanics_frame_fields().begin(),
                  mechanics_frame_fields().end());
    return fields;
  }

  void
  SavedState::write(const fs::path &run_folder) const
  {
    solver::io::QuadSurface out = vtu_surface(mechanics);
    out.time                    = time;
    solver::io::write_surface_vtu(surface_file(run_folder, "mechanics", tag()),
                                  out);
    out      = vtu_surface(ep);
    out.time = ep_time;
    solver::io::write_surface_vtu(surface_file(run_folder, "ep", tag()), out);
  }

  SavedState
  SavedState::read(const fs::path &run_folder, const unsigned frame)
  {
    SavedState state;
    state.frame = frame;
    state.mechanics =
      read_surface(surface_file(run_folder, "mechanics", state.tag()),
                   state.time,
                   {"|d|", "d_x", "d_y", "d_z", "S_ff", "S_ss", "S_nn"});
    state.ep = read_surface(surface_file(run_folder, "ep", state.tag()),
                            state.ep_time,
                            {"V", "Ca_i"});
    return state;
  }

  const solver::geometry::BoundarySurface &
  SavedState::surface(const std::string &field) const
  {
    const auto &ep_fields = ep_frame_fields();
    return std::find(ep_fields.begin(), ep_fields.end(), field) !=
               ep_fields.end()
             ? ep
             : mechanics;
  }

  render::Image
  SavedState::render(const std::string       &field,
                     const FrameStyle        &style,
                     render::SurfaceRenderer &renderer) const
  {
    if (&surface(field) == &ep)
      return render_ep_frame(
        ep, field, millisecond_per_second * ep_time, style, renderer);
    if (field == "fibers" && !has_fibers())
      throw std::runtime_error("state " + tag() + " has no fibers");
    return render_mechanics_frame(mechanics, field, when(), style, renderer);
  }

  void
  SavedState::write_frames(const FrameStyle        &style,
                           render::SurfaceRenderer &renderer,
                           const fs::path          &folder) const
  {
    for (const std::string &field : fields())
      if (field != "fibers" || has_fibers())
        render::write_png(folder / (field + "_" + tag() + ".png"),
                          render(field, style, renderer));
  }
} // namespace app
