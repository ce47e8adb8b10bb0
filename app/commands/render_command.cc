// Frames after the run: VTU -> outer surface -> SurfaceRenderer -> PNG.
#include "app/commands/render_command.h"
#include "app/commands/option_checks.h"

#include "app/exit_codes.h"
#include "app/scene/scene_loading.h"

#include "app/outputs/run_folder.h"
#include "app/outputs/size_option.h"
#include "render/backends/figure_renderer.h"
#include "render/backends/png_file.h"
#include "render/backends/surface_renderer.h"
#include "solver/io/vtu_surface_reader.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <tuple>

namespace app
{
  CLI::App *
  add_render_command(CLI::App &app, RenderOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "render",
      "Render a run's frames again, or the surface of any .vtu\n\n"
      "Render frames again. RUN_DIR (a coupled run's folder): the run's "
      "frames from its saved states (vtu/*_surface_NNNN.vtu, traces.csv), "
      "identical to images/ with the run's settings, into "
      "RUN_DIR/rendered/FIELD_NNNN.png. FILE.vtu (any of heartloop's, or "
      "another code's hexahedra, tetrahedra or surfaces): its outer surface "
      "coloured by a point field, lit, with a colour bar.");
    command
      ->add_option("VTU_OR_RUN_DIR", options.vtu_file, "a .vtu file or RUN_DIR")
      ->required();
    command->add_option(
      "--field",
      options.field,
      "VTU: point array to colour by (default: none, a grey surface); "
      "RUN_DIR: potential, calcium, displacement, S_ff, S_ss, S_nn, fibers "
      "or pv_loop (default: all)");
    command->add_option("--frames",
                        options.frames,
                        "RUN_DIR: saved states N or A-B (default: all)");
    command->add_option("--size",
                        options.size,
                        "WxH [px] (default: the run's plots/width and height; "
                        "VTU: --width x --height)");
    command->add_option("--component",
                        options.component,
                        "component of a vector array (default 0)");
    command->add_option("--camera,--view", options.view, "camera preset")
      ->check(CLI::IsMember({"anterior", "posterior", "basal", "apical"}));
    command
      ->add_option("--colormap",
                   options.colormap,
                   "sequential (magnitudes) or diverging (signed fields); "
                   "default: VTU sequential, RUN_DIR the field's own")
      ->check(CLI::IsMember({"sequential", "diverging"}));
    command
      ->add_option("--range",
                   options.range,
                   "colour range MIN,MAX (default: the data range)")
      ->check(finite_number)
      ->delimiter(',')
      ->expected(2);
    command->add_flag("--slice",
                      options.slice,
                      "cut at mid height (long axis z), keep the apical half, "
                      "view from the base");
    command->add_option("--title",
                        options.title,
                        "title (default: the field name)");
    command->add_option("--unit", options.unit, "unit shown on the colour bar");
    command->add_option("--width", options.width, "[px]")
      ->check(CLI::Range(64u, 8000u));
    command->add_option("--height", options.height, "[px]")
      ->check(CLI::Range(64u, 8000u));
    command->add_option("--out",
                        options.output,
                        "VTU: PNG to write (default frame.png); RUN_DIR: "
                        "folder (default RUN_DIR/rendered)");
    return command;
  }

  namespace
  {
    /// "N" or "A-B" of [0, n) -> the first and last state; empty: all.
    std::pair<unsigned, unsigned>
    parse_frames(const std::string &frames, const unsigned n)
    {
      if (frames.empty())
        return {0, n - 1};
      unsigned           first = 0, last = 0;
      char               dash = 0;
      std::string        rest;
      std::istringstream in(frames);
      bool               ok = static_cast<bool>(in >> first);
      last                  = first;
      if (ok && in >> dash)
        ok = dash == '-' && (in >> last) && !(in >> rest);
      if (!ok || first > last || last >= n)
        throw std::runtime_error("--frames " + frames +
                                 ": expected N or A-B within the run's " +
                                 std::to_string(n) + " saved states (0-" +
                                 std::to_string(n - 1) + ")");
      return {first, last};
    }

    const std::map<std::string, render::CameraPreset> &
    camera_presets()
    {
      static const std::map<std::string, render::CameraPreset> presets = {
        {"anterior", render::CameraPreset::anterior},
        {"posterior", render::CameraPreset::posterior},
        {"basal", render::CameraPreset::basal},
        {"apical", render::CameraPreset::apical}};
      return presets;
    }
  } // namespace

  int
  render_run_frames(const RenderOptions &options)
  {
    namespace fs = std::filesystem;
    std::optional<RunFolder>      run;
    std::vector<std::string>      fields;
    FrameStyle                    style;
    std::pair<unsigned, unsigned> frames;
    fs::path                      out;
    try
      {
        run.emplace(options.vtu_file);
        style = run_style(run->parameters());
        if (!options.size.empty())
          std::tie(style.width, style.height) =
            parse_size(options.size, 64, 64, 8000);
        style.camera = camera_presets().at(options.view);
        style.slice  = options.slice;
        if (!options.colormap.empty())
          style.colormap = options.colormap == "diverging"
                             ? render::ColormapKind::diverging
                             : render::ColormapKind::sequential;
        if (options.range.size() == 2)
          style.range =
            std::array<float, 2>{{static_cast<float>(options.range[0]),
                                  static_cast<float>(options.range[1])}};
        fields = SavedState::fields();
        fields.push_back("pv_loop");
        if (!options.field.empty())
          {
            if (std::find(fields.begin(), fields.end(), options.field) ==
                fields.end())
              {
                std::string known;
                for (const auto &field : fields)
                  known += (known.empty() ? "" : ", ") + field;
                throw std::runtime_error("--field " + options.field +
                                         ": not a frame of a run (" + known +
                                         ")");
              }
            fields = {options.field};
          }
        if (std::find(fields.begin(), fields.end(), "pv_loop") !=
              fields.end() &&
            !run->has_trace())
          {
            if (!options.field.empty())
              throw std::runtime_error(
                (run->folder() / "traces.csv").string() +
                ": missing (written at the end of the run): no pv_loop");
            fields.pop_back();
          }
        frames = parse_frames(options.frames, run->n_states());
        out    = options.output.empty() ? run->folder() / "rendered"
                                        : fs::path(options.output);
        if (const std::string refusal = output_refusal("--out", out, true);
            !refusal.empty())
          throw std::runtime_error(refusal);
      }
    catch (const std::exception &error)
      {
        std::cerr << "heartloop: error: " << error.what() << '\n';
        return bad_input;
      }

    try
      {
        fs::create_directories(out);
        const float             font_size = run->parameters().plots.font_size;
        render::SurfaceRenderer renderer(font_size);
        render::FigureRenderer  plotter(font_size);
        for (unsigned frame = frames.first; frame <= frames.second; ++frame)
          {
            const SavedState state = run->state(frame);
            for (const std::string &field : fields)
              {
                const fs::path file =
                  out / (field + "_" + state.tag() + ".png");
                if (field == "pv_loop")
                  {
                    render::Figure figure = run->pv_loop_frame(state);
                    figure.width          = style.width;
                    figure.height         = style.height;
                    render::write_png(file, plotter.render(figure));
                  }
                else if (field != "fibers" || state.has_fibers())
                  render::write_png(file, state.render(field, style, renderer));
              }
          }
      }
    catch (const std::exception &error)
      {
        std::cerr << "heartloop: run failed: " << error.what() << '\n';
        return run_failure;
      }
    std::cout << out.string() << '\n';
    return success;
  }

  int
  render_frame(const RenderOptions &options)
  {
    if (options.range.size() == 2 && !(options.range[0] < options.range[1]))
      {
        std::cerr << "heartloop: error: --range " << options.range[0] << ','
                  << options.range[1] << ": MIN must be below MAX\n";
        return bad_input;
      }
    if (std::filesystem::is_directory(options.vtu_file))
      return render_run_frames(options);
    if (!options.size.empty() || !options.frames.empty())
      {
        std::cerr << "heartloop: error: --size and --frames need a RUN_DIR; "
                     "for a VTU use --width and --height\n";
        return bad_input;
      }
    const std::string output =
      options.output.empty() ? "frame.png" : options.output;
    if (const std::string refusal = output_refusal("--out", output, false);
        !refusal.empty())
      {
        std::cerr << "heartloop: error: " << refusal << '\n';
        return bad_input;
      }
    solver::io::TriangleSurface surface;
    try
      {
        surface = solver::io::read_vtu_surface(options.vtu_file);
        if (!options.field.empty())
          {
            const auto found = surface.point_data.find(options.field);
            if (found == surface.point_data.end())
              {
                std::string known;
                for (const auto &[name, values] : surface.point_data)
                  known += (known.empty() ? "" : ", ") + name;
                throw std::runtime_error(
                  options.vtu_file + ": no point array '" + options.field +
                  "' (it has " + (known.empty() ? "none" : known) + ")");
              }
            if (options.component >= surface.n_components.at(options.field))
              throw std::runtime_error(
                options.vtu_file + ": '" + options.field + "' has " +
                std::to_string(surface.n_components.at(options.field)) +
                " component(s)");
          }
      }
    catch (const std::exception &error)
      {
        std::cerr << "heartloop: error: " << error.what() << '\n';
        return bad_input;
      }

    try
      {
        render::SurfaceMesh mesh;
        for (const auto &p : surface.points)
          mesh.points.push_back({{static_cast<float>(p[0]),
                                  static_cast<float>(p[1]),
                                  static_cast<float>(p[2])}});
        mesh.triangles = surface.triangles;
        render::View3D view;
        view.width  = options.width;
        view.height = options.height;
        view.title  = options.title.empty() ? options.field : options.title;
        view.camera.preset = options.slice ? render::CameraPreset::basal
                                           : camera_presets().at(options.view);
        view.colormap      = options.colormap == "diverging"
                               ? render::ColormapKind::diverging
                               : render::ColormapKind::sequential;
        if (!options.field.empty())
          {
            const unsigned           n = surface.n_components.at(options.field);
            render::PointScalarField scalar{options.field, options.unit, {}};
            const auto &values = surface.point_data.at(options.field);
            for (std::size_t i = 0; i < surface.points.size(); ++i)
              scalar.values.push_back(
                static_cast<float>(values[n * i + options.component]));
            mesh.scalar = std::move(scalar);
          }
        if (options.range.size() == 2)
          {
            view.scalar_min = static_cast<float>(options.range[0]);
            view.scalar_max = static_cast<float>(options.range[1]);
          }
        if (options.slice)
          view.clip = render::mid_ventricular_slice(mesh, view.camera);
        render::SurfaceRenderer renderer(18.0f);
        render::write_png(output, renderer.render(mesh, view));
      }
    catch (const std::exception &error)
      {
        std::cerr << "heartloop: run failed: " << error.what() << '\n';
        return run_failure;
      }
    std::cout << output << '\n';
    return success;
  }
} // namespace app
