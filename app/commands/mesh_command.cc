// The mesh command, as numbered steps: scene, mesh, measures, output.
#include "app/commands/mesh_command.h"

#include "app/exit_codes.h"
#include "app/outputs/surface_figures.h"
#include "app/scene/heartloop_parameters.h"
#include "app/scene/scene_loading.h"

#include "render/backends/png_file.h"
#include "render/backends/surface_renderer.h"
#include "solver/core/units.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/geometry/boundary_ids.h"
#include "solver/geometry/boundary_surface.h"
#include "solver/geometry/cavity_volume.h"
#include "solver/geometry/mesh_quality.h"
#include "solver/io/atomic_file.h"
#include "solver/io/parallel_vtu.h"

#include <deal.II/base/mpi.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/numerics/data_out.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace app
{
  namespace
  {
    namespace fs = std::filesystem;
    using namespace solver::geometry;
    using solver::core::millilitre_per_cubic_metre;
    using solver::core::millimetre_per_metre;
    using Triangulation = dealii::parallel::distributed::Triangulation<3>;

    const std::set<dealii::types::boundary_id> lv_endocardium = {
      boundary_id::lv_endocardium};
    const std::set<dealii::types::boundary_id> rv_endocardium = {
      boundary_id::rv_endocardium_free_wall,
      boundary_id::rv_endocardium_septum};

    /// The volume mesh with the owning rank and the scaled Jacobian per cell.
    void
    write_volume_vtu(const Triangulation &triangulation, const fs::path &file)
    {
      dealii::Vector<float> subdomain(triangulation.n_active_cells());
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          subdomain[cell->active_cell_index()] =
            static_cast<float>(triangulation.locally_owned_subdomain());
      dealii::DataOut<3> data_out;
      data_out.attach_triangulation(triangulation);
      data_out.add_data_vector(subdomain, "rank");
      data_out.build_patches();
      solver::io::write_vtu_atomically(data_out,
                                       file.string(),
                                       triangulation.get_communicator());
    }

    nlohmann::ordered_json
    lid_json(const CavityLid &lid)
    {
      return {{"point_mm",
               {millimetre_per_metre * lid.point[0],
                millimetre_per_metre * lid.point[1],
                millimetre_per_metre * lid.point[2]}},
              {"normal", {lid.normal[0], lid.normal[1], lid.normal[2]}}};
    }

    /// Area of each boundary id [mm^2], summed over the ranks.
    std::array<double, boundary_id::n_ids>
    boundary_areas(const Triangulation &triangulation)
    {
      std::array<double, boundary_id::n_ids> area{};
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned())
          for (const auto &face : cell->face_iterators())
            if (face->at_boundary() && face->boundary_id() < boundary_id::n_ids)
              area[face->boundary_id()] +=
                millimetre_per_metre * millimetre_per_metre * face->measure();
      for (double &a : area)
        a = dealii::Utilities::MPI::sum(a, triangulation.get_communicator());
      return area;
    }

    nlohmann::ordered_json
    area_json(const std::array<double, boundary_id::n_ids> &area)
    {
      nlohmann::ordered_json json;
      for (unsigned id = 0; id < boundary_id::n_ids; ++id)
        json[std::string(boundary_name(id))] = area[id];
      return json;
    }

    nlohmann::ordered_json
    import_json(const ImportReport &import)
    {
      const HeartFrame &frame = import.frame;
      return {
        {"format", import.format},
        {"points", import.n_points},
        {"tetrahedra", import.n_tetrahedra},
        {"quadratic_elements_vertices_used", import.n_quadratic},
        {"tetrahedra_reoriented", import.n_reoriented},
        {"mm_per_file_unit", import.scale},
        {"surface_tags", import.tags.source},
        {"surface_area_mm2", area_json(import.area)},
        {"lv_cavity_volume_mL", import.cavity_volume[0]},
        {"rv_cavity_volume_mL", import.cavity_volume[1]},
        {"automatic",
         {{"surface_patches", import.tags.n_patches},
          {"lv_wall_median_mm", import.tags.wall_thickness[0]},
          {"rv_wall_median_mm", import.tags.wall_thickness[1]}}},
        {"base_plane",
         {{"point_mm", frame.base_point},
          {"normal", frame.base_normal},
          {"flatness_mm", frame.base_flatness}}},
        {"apex_mm", frame.apex},
        {"long_axis_length_mm", frame.long_axis_length},
        {"frame",
         {{"comment",
           "x_heartloop = rotation (scale x_file - origin), in mm: the apex "
           "towards -z, the base in z = 0, the RV towards +x"},
          {"rotation", frame.rotation},
          {"origin_mm", frame.origin}}}};
    }

    /// --write-tetrahedra: the idealized geometry's tetrahedra.
    int
    write_tetrahedra(const BiventricleParameters &geometry,
                     const std::string           &file)
    {
      const bool is_root =
        dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
      if (geometry.source != BiventricleParameters::Source::idealized)
        {
          if (is_root)
            std::cerr << "heartloop: error: --write-tetrahedra: the scene's "
                         "geometry/source is not 'idealized'\n";
          return bad_input;
        }
      const std::string refusal =
        output_refusal("--write-tetrahedra", file, false);
      if (!refusal.empty())
        {
          if (is_root)
            std::cerr << "heartloop: error: " << refusal << '\n';
          return bad_input;
        }
      std::string failure;
      if (is_root)
        try
          {
            write_idealized_tetrahedra(geometry, file);
            std::cout << fs::absolute(file).lexically_normal().string() << '\n';
          }
        catch (const std::string &gmsh_message) // gmsh throws strings
          {
            failure = "gmsh: " + gmsh_message;
          }
        catch (const std::exception &error)
          {
            failure = error.what();
          }
      failure = dealii::Utilities::MPI::broadcast(MPI_COMM_WORLD, failure, 0);
      if (failure.empty())
        return success;
      if (is_root)
        std::cerr << "heartloop: mesh failed: --write-tetrahedra: " << failure
                  << '\n';
      return run_failure;
    }
  } // namespace

  CLI::App *
  add_mesh_command(CLI::App &app, MeshOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "mesh",
      "Build or read a scene's mesh and report its quality\n\n"
      "Build (idealized biventricle) or read (.msh, .vtu, .vtk) the "
      "mesh of a scene; report its quality and "
      "volumes (and, for a tetrahedral file, what the import found: "
      "surfaces, cavities, the base plane, the frame); write mesh.vtu, "
      "surface.vtu (boundary ids), mesh_report.json and "
      "images/mesh_tags_*.png into the output folder, whose "
      "path is printed last.");
    command
      ->add_option("SCENE", options.scene_file, "scene file (.prm or .json)")
      ->required();
    command->add_option("--out",
                        options.output_directory,
                        "output folder (default: out/<scene name>/mesh)");
    command->add_option("--set",
                        options.overrides,
                        "override an entry: section/entry=value (repeatable)");
    command
      ->add_option("--write-tetrahedra",
                   options.tetrahedra_file,
                   "write the scene's idealized biventricle as the "
                   "tetrahedra it is split from, untagged, in mm (a .vtu or "
                   ".vtk: a sample of a user's mesh), and nothing else")
      ->check([](const std::string &file) {
        const std::string extension = fs::path(file).extension();
        return extension == ".vtu" || extension == ".vtk"
                 ? std::string()
                 : std::string("must end in .vtu or .vtk");
      });
    return command;
  }

  int
  mesh(const MeshOptions &options)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool is_root  = dealii::Utilities::MPI::this_mpi_process(comm) == 0;
    const auto start    = std::chrono::steady_clock::now();

    // 1. Scene, mesh and output folder: every input error before any output.
    solver::core::Scene scene(HeartloopParameters::declare);
    HeartloopParameters parameters;
    Triangulation       triangulation(comm);
    fs::path            out;
    if (!options.tetrahedra_file.empty())
      return load_scene(options.scene_file,
                        options.overrides,
                        scene,
                        parameters)
               ? write_tetrahedra(parameters.geometry, options.tetrahedra_file)
               : bad_input;
    std::optional<ImportReport> import;
    if (!load_scene_and_mesh(options.scene_file,
                             options.overrides,
                             scene,
                             parameters,
                             triangulation,
                             &import))
      return bad_input;
    if (!choose_output_folder(
          options.output_directory, options.scene_file, "mesh", out))
      return bad_input;
    const double mesh_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();


    try
      {
        // 2. Measures: quality, volumes, the lids of the cavities.
        const MeshQuality quality = MeshQuality::measure(triangulation);
        const CavityLid   lv_lid =
          CavityVolume::lid_or_from_base(parameters.geometry.lv_lid,
                                         triangulation,
                                         lv_endocardium,
                                         boundary_id::base);
        const CavityLid rv_lid =
          CavityVolume::lid_or_from_base(parameters.geometry.rv_lid,
                                         triangulation,
                                         rv_endocardium,
                                         boundary_id::base);
        const double lv_volume =
          CavityVolume(lv_endocardium, lv_lid).reference(triangulation);
        const double rv_volume =
          CavityVolume(rv_endocardium, rv_lid).reference(triangulation);
        const BoundarySurface surface  = BoundarySurface::gather(triangulation);
        const auto triangulation_areas = boundary_areas(triangulation);
        dealii::DoFHandler<3> nodes(triangulation);
        nodes.distribute_dofs(dealii::FE_Q<3>(1));
        const auto n_nodes = nodes.n_dofs();

        // 3. Output: what ran, the report, the mesh files, the pictures.
        if (is_root)
          create_output_folder(scene, out);
        write_volume_vtu(triangulation, out / "mesh.vtu");
        if (is_root)
          {
            solver::io::write_surface_vtu(out / "surface.vtu",
                                          vtu_surface(surface));
            nlohmann::ordered_json report;
            report["scene"] = options.scene_file;
            report["ranks"] = dealii::Utilities::MPI::n_mpi_processes(comm);
            report["cells"] = triangulation.n_global_active_cells();
            report["nodes"] = n_nodes;
            report["displacement_dofs"] = 3 * n_nodes;
            report["boundary_quads"]    = surface.quads.size();
            report["myocardial_volume_mL"] =
              millilitre_per_cubic_metre * quality.myocardial_volume;
            report["lv_cavity_volume_mL"] =
              millilitre_per_cubic_metre * lv_volume;
            report["rv_cavity_volume_mL"] =
              millilitre_per_cubic_metre * rv_volume;
            report["min_scaled_jacobian"]  = quality.min_scaled_jacobian;
            report["mean_scaled_jacobian"] = quality.mean_scaled_jacobian;
            report["max_aspect_ratio"]     = quality.max_aspect_ratio;
            report["edge_length_mm"]       = {
                    {"min", millimetre_per_metre * quality.min_edge},
                    {"max", millimetre_per_metre * quality.max_edge}};
            report["lv_lid"]            = lid_json(lv_lid);
            report["rv_lid"]            = lid_json(rv_lid);
            report["boundary_area_mm2"] = area_json(triangulation_areas);
            if (import)
              report["import"] = import_json(*import);
            report["mesh_generation_seconds"] = mesh_seconds;
            solver::io::AtomicFile::write(out / "mesh_report.json",
                                          report.dump(2) + "\n");

            render::SurfaceRenderer   renderer(parameters.plots.font_size);
            const render::SurfaceMesh tags = tagged_surface(surface);
            for (const auto &[name, preset] :
                 {std::pair{"anterior", render::CameraPreset::anterior},
                  std::pair{"posterior", render::CameraPreset::posterior},
                  std::pair{"basal", render::CameraPreset::basal}})
              render::write_png(
                out / "images" / ("mesh_tags_" + std::string(name) + ".png"),
                renderer.render(tags,
                                biventricle_view(preset,
                                                 parameters.plots.width,
                                                 parameters.plots.height,
                                                 std::string("Boundary ids, ") +
                                                   name + " view")));

            std::printf("cells %llu, nodes %llu, min scaled Jacobian %.3f, max "
                        "aspect ratio %.2f\n"
                        "myocardium %.1f mL, LV cavity %.1f mL, RV cavity %.1f "
                        "mL (%.1f s)\n",
                        static_cast<unsigned long long>(
                          triangulation.n_global_active_cells()),
                        static_cast<unsigned long long>(n_nodes),
                        quality.min_scaled_jacobian,
                        quality.max_aspect_ratio,
                        millilitre_per_cubic_metre * quality.myocardial_volume,
                        millilitre_per_cubic_metre * lv_volume,
                        millilitre_per_cubic_metre * rv_volume,
                        mesh_seconds);
          }
      }
    catch (const std::exception &error)
      {
        if (is_root)
          std::cerr << "heartloop: mesh failed: " << error.what() << '\n';
        return run_failure;
      }
    if (is_root)
      std::cout << fs::absolute(out).lexically_normal().string() << '\n';
    return success;
  }
} // namespace app
