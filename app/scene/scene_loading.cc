// Scene, mesh and output folder of the 3D commands.
#include "app/scene/scene_loading.h"

#include "solver/ep/prepaced_cell.h"
#include "solver/geometry/biventricle_mesh.h"
#include "solver/io/atomic_file.h"

#include <deal.II/base/mpi.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace app
{
  namespace
  {
    bool
    is_root()
    {
      return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    }
  } // namespace

  bool
  load_scene(const std::string              &scene_file,
             const std::vector<std::string> &overrides,
             solver::core::Scene            &scene,
             HeartloopParameters            &parameters)
  {
    try
      {
        scene.read(scene_file);
        for (const auto &assignment : overrides)
          scene.override_entry(assignment);
        parameters.parse(scene);
        if (!parameters.geometry.mesh_file.empty())
          parameters.geometry.mesh_file =
            scene
              .resolve_path("geometry/mesh file", parameters.geometry.mesh_file)
              .string();
      }
    catch (const std::exception &error)
      {
        if (is_root())
          std::cerr << "heartloop: error: " << error.what() << '\n';
        return false;
      }
    return true;
  }

  bool
  load_scene_and_mesh(
    const std::string                               &scene_file,
    const std::vector<std::string>                  &overrides,
    solver::core::Scene                             &scene,
    HeartloopParameters                             &parameters,
    dealii::parallel::distributed::Triangulation<3> &triangulation,
    std::optional<solver::geometry::ImportReport>   *import)
  {
    if (!load_scene(scene_file, overrides, scene, parameters))
      return false;
    try
      {
        const auto start = std::chrono::steady_clock::now();
        const auto report =
          solver::geometry::BiventricleMesh(parameters.geometry)
            .create(triangulation);
        if (report && is_root())
          {
            std::printf(
              "heartloop: %s: %zu tetrahedra imported (surface tags: %s) in "
              "%.1f s\n",
              parameters.geometry.mesh_file.c_str(),
              report->n_tetrahedra,
              report->tags.source.c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                            start)
                .count());
            if (report->n_quadratic > 0)
              std::printf("heartloop: %s: %zu quadratic elements, of which the "
                          "vertices are used\n",
                          parameters.geometry.mesh_file.c_str(),
                          report->n_quadratic);
          }
        if (import != nullptr)
          *import = report;
      }
    catch (const solver::core::InputError &error)
      {
        if (is_root())
          std::cerr << "heartloop: error: " << scene.locate(error).what()
                    << '\n';
        return false;
      }
    catch (const std::exception &error)
      {
        if (is_root())
          std::cerr << "heartloop: error: " << error.what() << '\n';
        return false;
      }
    return true;
  }

  bool
  choose_output_folder(const std::string     &given,
                       const std::string     &scene_file,
                       const std::string     &command,
                       std::filesystem::path &folder)
  {
    namespace fs              = std::filesystem;
    folder                    = given.empty()
                                  ? fs::path("out") / fs::path(scene_file).stem() / command
                                  : fs::path(given);
    const std::string refusal = output_refusal("--out", folder, true);
    if (refusal.empty())
      return true;
    if (is_root())
      std::cerr << "heartloop: error: " << refusal << '\n';
    return false;
  }

  std::string
  output_refusal(const std::string           &option,
                 const std::filesystem::path &target,
                 const bool                   folder)
  {
    namespace fs = std::filesystem;
    std::error_code ignored;
    const auto      refuse = [&](const std::string &why) {
      return option + " " + target.string() + ": " + why;
    };
    const bool is_folder = fs::is_directory(target, ignored);
    if (fs::exists(target, ignored) && folder != is_folder)
      return refuse(folder ? "exists and is not a folder" : "is a folder");
    // A file goes into a folder that exists; a folder is made with its
    // missing parents, in the nearest ancestor that exists.
    const fs::path parent =
      target.parent_path().empty() ? fs::path(".") : target.parent_path();
    if (!folder && !fs::is_directory(parent, ignored))
      return refuse("no folder " + parent.string());
    fs::path ancestor = folder && is_folder ? target : parent;
    while (!fs::exists(ancestor, ignored))
      ancestor =
        ancestor.has_parent_path() ? ancestor.parent_path() : fs::path(".");
    if (!fs::is_directory(ancestor, ignored))
      return refuse(ancestor.string() + " is not a folder");
    if (::access(ancestor.c_str(), W_OK) != 0)
      return refuse("cannot write in " + ancestor.string());
    return "";
  }

  void
  create_output_folder(const solver::core::Scene   &scene,
                       const std::filesystem::path &folder)
  {
    std::filesystem::create_directories(folder / "images");
    std::ostringstream resolved;
    scene.print(resolved);
    solver::io::AtomicFile::write(folder / "scene.resolved.prm",
                                  resolved.str());
  }
  solver::ep::Ttp06State
  prepaced_cell(const HeartloopParameters &parameters, const MPI_Comm comm)
  {
    const solver::ep::PrepacedCell cell =
      solver::ep::prepaced_cell(parameters.electrophysiology,
                                parameters.ep_run,
                                parameters.time.heartbeat_period,
                                comm);
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      std::fprintf(stderr,
                   "cells: %u prepacing beats %s %s\n",
                   cell.n_beats,
                   cell.loaded_from_cache ? "loaded from"
                                          : "computed, cached in",
                   cell.cache_file.c_str());
    return cell.state;
  }


  void
  report_calibration(const solver::ep::ConductivityCalibration &c,
                     const MPI_Comm                             comm)
  {
    if (dealii::Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    std::fprintf(stderr,
                 "conductivities calibrated to EP elements of %.3g mm: "
                 "sigma %.3g/%.3g/%.3g mS/cm (%.3g/%.3g/%.3g m/s, target "
                 "%.3g/%.3g/%.3g), fast layer %.3g/%.3g/%.3g mS/cm "
                 "(%.3g/%.3g/%.3g m/s, target %.3g/%.3g/%.3g); %s %s\n",
                 c.element_size,
                 c.myocardium.longitudinal,
                 c.myocardium.transversal,
                 c.myocardium.normal,
                 c.myocardium_velocities[0],
                 c.myocardium_velocities[1],
                 c.myocardium_velocities[2],
                 c.myocardium_targets[0],
                 c.myocardium_targets[1],
                 c.myocardium_targets[2],
                 c.fast_layer.longitudinal,
                 c.fast_layer.transversal,
                 c.fast_layer.normal,
                 c.fast_layer_velocities[0],
                 c.fast_layer_velocities[1],
                 c.fast_layer_velocities[2],
                 c.fast_layer_targets[0],
                 c.fast_layer_targets[1],
                 c.fast_layer_targets[2],
                 c.loaded_from_cache ? "loaded from" : "computed, cached in",
                 c.cache_file.string().c_str());
  }
} // namespace app
