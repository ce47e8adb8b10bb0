// The fibers command, as numbered steps: scene and mesh, generation per
// method, volume VTU, report, images.
#include "app/commands/fibers_command.h"

#include "app/exit_codes.h"
#include "app/outputs/surface_figures.h"
#include "app/scene/heartloop_parameters.h"
#include "app/scene/scene_loading.h"

#include "render/backends/png_file.h"
#include "render/backends/surface_renderer.h"
#include "solver/core/units.h"
#include "solver/fibers/fiber_generator.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/boundary_surface.h"
#include "solver/io/atomic_file.h"
#include "solver/io/parallel_vtu.h"

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/numerics/data_out.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>

namespace app
{
  namespace
  {
    namespace fs = std::filesystem;
    using solver::core::metre_per_millimetre;
    using solver::fibers::FiberField;
    using solver::fibers::Method;
    using Triangulation      = dealii::parallel::distributed::Triangulation<3>;
    using Vector             = dealii::TrilinosWrappers::MPI::Vector;
    constexpr double degrees = 180.0 / 3.14159265358979323846;

    std::vector<solver::geometry::NodalField>
    nodal_fields(const FiberField &field)
    {
      std::vector<solver::geometry::NodalField> fields = {
        {"phi", &field.phi},
        {"psi", &field.psi},
        {"xi_hat", &field.xi_hat},
        {"phi_fast", &field.phi_fast}};
      const char *axes = "xyz";
      for (unsigned c = 0; c < 3; ++c)
        {
          fields.push_back({std::string("f0_") + axes[c], &field.f0[c]});
          fields.push_back({std::string("s0_") + axes[c], &field.s0[c]});
          fields.push_back({std::string("t_") + axes[c], &field.transmural[c]});
        }
      return fields;
    }

    /// Glyphs at (a subset of) @p points, coloured by the helix angle (the
    /// long axis +z, the transmural direction the unit gradient of phi_fast).
    render::FiberGlyphs
    glyphs_at(const std::vector<dealii::Point<3>>              &points,
              const std::map<std::string, std::vector<double>> &values,
              const std::function<bool(std::size_t)>           &keep,
              const std::size_t                                 most)
    {
      std::vector<std::size_t> chosen;
      for (std::size_t i = 0; i < points.size(); ++i)
        if (keep(i))
          chosen.push_back(i);
      const std::size_t stride = std::max<std::size_t>(1, chosen.size() / most);
      render::FiberGlyphs        glyphs;
      const dealii::Tensor<1, 3> long_axis({0.0, 0.0, 1.0});
      for (std::size_t k = 0; k < chosen.size(); k += stride)
        {
          const std::size_t    i = chosen[k];
          dealii::Tensor<1, 3> f, t;
          const char          *axes = "xyz";
          for (unsigned c = 0; c < 3; ++c)
            {
              f[c] = values.at(std::string("f0_") + axes[c])[i];
              t[c] = values.at(std::string("t_") + axes[c])[i];
            }
          const auto &p = points[i];
          glyphs.starts.push_back({{static_cast<float>(picture_scale * p[0]),
                                    static_cast<float>(picture_scale * p[1]),
                                    static_cast<float>(picture_scale * p[2])}});
          glyphs.directions.push_back({{static_cast<float>(f[0]),
                                        static_cast<float>(f[1]),
                                        static_cast<float>(f[2])}});
          glyphs.helix_angles.push_back(static_cast<float>(
            degrees * solver::fibers::helix_angle(f, t, long_axis)));
        }
      return glyphs;
    }
  } // namespace

  CLI::App *
  add_fibers_command(CLI::App &app, FibersOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "fibers",
      "Generate the rule-based myofibers of a scene's mesh\n\n"
      "Generate the rule-based myofibers (paper Sec. 2.1) "
      "of a scene's mesh with one or all methods; "
      "write fibers.vtu (potentials and f0, s0, n0 per "
      "method), fibers_report.json and images/ into "
      "the output folder, whose path is printed last.");
    command
      ->add_option("SCENE", options.scene_file, "scene file (.prm or .json)")
      ->required();
    command
      ->add_option(
        "--method",
        options.method,
        "rrbm, brbm, drbm or all (default: the scene's fibers/method)")
      ->check(CLI::IsMember({"rrbm", "brbm", "drbm", "all"}));
    command->add_option("--out",
                        options.output_directory,
                        "output folder (default: out/<scene name>/fibers)");
    command->add_option("--set",
                        options.overrides,
                        "override an entry: section/entry=value (repeatable)");
    return command;
  }

  int
  fibers(const FibersOptions &options)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool is_root  = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

    // 1. Scene, mesh and output folder: every input error before any output.
    solver::core::Scene      scene(HeartloopParameters::declare);
    HeartloopParameters      parameters;
    Triangulation            triangulation(comm);
    fs::path                 out;
    std::vector<std::string> overrides = options.overrides;
    if (!options.method.empty() && options.method != "all")
      overrides.push_back("fibers/method=" + options.method);
    if (!load_scene_and_mesh(
          options.scene_file, overrides, scene, parameters, triangulation) ||
        !choose_output_folder(
          options.output_directory, options.scene_file, "fibers", out))
      return bad_input;
    std::vector<Method> methods = {parameters.fibers.method};
    if (options.method == "all")
      methods = {Method::rrbm, Method::brbm, Method::drbm};

    try
      {
        // 2. One field per method, timed.
        std::vector<FiberField> fields;
        nlohmann::ordered_json  report;
        report["scene"] = options.scene_file;
        report["ranks"] = dealii::Utilities::MPI::n_mpi_processes(comm);
        report["cells"] = triangulation.n_global_active_cells();
        for (const Method method : methods)
          {
            solver::fibers::FiberParameters p = parameters.fibers;
            p.method                          = method;
            const auto start = std::chrono::steady_clock::now();
            fields.push_back(
              solver::fibers::FiberGenerator(triangulation, p).generate());
            const double seconds = std::chrono::duration<double>(
                                     std::chrono::steady_clock::now() - start)
                                     .count();
            nlohmann::ordered_json solves = nlohmann::ordered_json::array();
            for (const auto &solve : fields.back().laplace_solves)
              solves.push_back({{"problem", solve.name},
                                {"cg_iterations", solve.n_iterations},
                                {"seconds", solve.wall_time}});
            const std::string name(solver::fibers::method_name(method));
            report["methods"][name] = {{"seconds", seconds},
                                       {"laplace", solves}};
            if (is_root)
              std::printf("%s: %.1f s, %zu Laplace problems\n",
                          name.c_str(),
                          seconds,
                          solves.size());
          }
        report["nodes"] = fields.front().dof_handler->n_dofs();

        // 3. The volume VTU: potentials once, directions per method.
        if (is_root)
          create_output_folder(scene, out);
        dealii::DoFHandler<3> vector_dofs(triangulation);
        vector_dofs.distribute_dofs(dealii::FESystem<3>(dealii::FE_Q<3>(1), 3));
        dealii::DataOut<3> data_out;
        const FiberField  &first = fields.front();
        data_out.add_data_vector(*first.dof_handler, first.psi, "psi");
        data_out.add_data_vector(*first.dof_handler, first.xi_hat, "xi_hat");
        data_out.add_data_vector(*first.dof_handler,
                                 first.phi_fast,
                                 "phi_fast");
        std::vector<Vector> directions; // kept alive until written
        directions.reserve(3 * fields.size());
        const std::vector<
          dealii::DataComponentInterpretation::DataComponentInterpretation>
          as_vector(
            3,
            dealii::DataComponentInterpretation::component_is_part_of_vector);
        for (std::size_t m = 0; m < fields.size(); ++m)
          {
            const std::string name(solver::fibers::method_name(methods[m]));
            data_out.add_data_vector(*fields[m].dof_handler,
                                     fields[m].phi,
                                     "phi_" + name);
            for (const auto &[label, direction] :
                 {std::pair{"f0_", &fields[m].f0},
                  std::pair{"s0_", &fields[m].s0},
                  std::pair{"n0_", &fields[m].n0}})
              {
                directions.push_back(
                  fields[m].as_vector_field(*direction, vector_dofs));
                data_out.add_data_vector(vector_dofs,
                                         directions.back(),
                                         std::vector<std::string>(3,
                                                                  label + name),
                                         as_vector);
              }
          }
        data_out.build_patches();
        solver::io::write_vtu_atomically(data_out,
                                         (out / "fibers.vtu").string(),
                                         comm);

        // 4. Images: potentials on the surface; fibers on the epicardium and
        //    through the mid-ventricular slice.
        render::SurfaceRenderer renderer(parameters.plots.font_size);
        const unsigned w = parameters.plots.width, h = parameters.plots.height;
        for (std::size_t m = 0; m < fields.size(); ++m)
          {
            const std::string name(solver::fibers::method_name(methods[m]));
            const auto surface = solver::geometry::BoundarySurface::gather(
              triangulation,
              fields[m].dof_handler.get(),
              nodal_fields(fields[m]));
            const auto cloud =
              solver::geometry::NodeCloud::gather(*fields[m].dof_handler,
                                                  nodal_fields(fields[m]));
            if (!is_root)
              continue;
            if (m == 0)
              for (const auto &[field, label] :
                   {std::pair{"phi", "phi (transmural)"},
                    std::pair{"psi", "psi (apico-basal)"},
                    std::pair{"xi_hat", "xi_hat (inter-ventricular)"},
                    std::pair{"phi_fast", "phi_fast (endocardial distance)"}})
                render::write_png(
                  out / "images" / (std::string(field) + ".png"),
                  renderer.render(
                    scalar_surface(surface, field, label, "-"),
                    biventricle_view(render::CameraPreset::anterior,
                                     w,
                                     h,
                                     std::string(label) + ", anterior view")));

            // Epicardial fibers, anterior view.
            std::vector<bool> on_epicardium(surface.points.size(), false);
            for (std::size_t q = 0; q < surface.quads.size(); ++q)
              if (surface.ids[q] == solver::geometry::boundary_id::epicardium)
                for (const unsigned v : surface.quads[q])
                  on_epicardium[v] = true;
            const auto epicardial = glyphs_at(
              surface.points,
              surface.point_fields,
              [&](const std::size_t i) { return on_epicardium[i]; },
              4000);
            render::View3D view =
              biventricle_view(render::CameraPreset::anterior,
                               w,
                               h,
                               "Fibers (" + name +
                                 "), epicardium, anterior view");
            view.colouring = render::View3D::Colouring::uniform;
            render::write_png(
              out / "images" / ("fibers_" + name + "_anterior.png"),
              renderer.render(tagged_surface(surface), view, &epicardial));

            // Mid-ventricular slice: nodes within one layer of the plane.
            double z_min = 0, z_max = -1e300;
            for (const auto &p : surface.points)
              z_min = std::min(z_min, p[2]), z_max = std::max(z_max, p[2]);
            const double z_mid = 0.5 * (z_min + z_max);
            const double layer =
              0.5 * parameters.geometry.mesh_size * metre_per_millimetre;
            const auto slice = glyphs_at(
              cloud.points,
              cloud.point_fields,
              [&](const std::size_t i) {
                const double z = cloud.points[i][2];
                return z <= z_mid &&
                       z > z_mid - layer; // the layer under the cut
              },
              6000);
            render::View3D slice_view =
              biventricle_view(render::CameraPreset::basal,
                               w,
                               h,
                               "Fibers (" + name + "), mid-ventricular slice");
            slice_view.colouring   = render::View3D::Colouring::uniform;
            slice_view.clip        = render::ClipPlane{};
            slice_view.clip->point = {
              {0, 0, static_cast<float>(picture_scale * z_mid)}};
            slice_view.clip->normal = {{0, 0, -1}};
            slice_view.clip->fill_cut =
              false; // the glyphs are in the wall, under the cut
            render::write_png(
              out / "images" / ("fibers_" + name + "_slice.png"),
              renderer.render(tagged_surface(surface), slice_view, &slice));
          }
        if (is_root)
          solver::io::AtomicFile::write(out / "fibers_report.json",
                                        report.dump(2) + "\n");
      }
    catch (const std::exception &error)
      {
        if (is_root)
          std::cerr << "heartloop: fibers failed: " << error.what() << '\n';
        return run_failure;
      }
    if (is_root)
      std::cout << fs::absolute(out).lexically_normal().string() << '\n';
    return success;
  }
} // namespace app
