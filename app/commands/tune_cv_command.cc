// The conductivity calibration over element sizes: tables of sigma and the
// velocities reached (solver/ep/conduction_velocity.h).
#include "app/commands/tune_cv_command.h"
#include "app/commands/option_checks.h"

#include "app/exit_codes.h"
#include "app/scene/heartloop_parameters.h"
#include "app/scene/scene_loading.h"
#include "solver/core/input_error.h"
#include "solver/ep/conduction_velocity.h"
#include "solver/io/atomic_file.h"

#include <deal.II/base/mpi.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace app
{
  namespace
  {
    namespace fs = std::filesystem;

    std::string
    triple(const std::array<double, 3> &v, const char *spec = "%.3g")
    {
      char text[96];
      std::snprintf(text, sizeof text, spec, v[0]);
      std::string out = text;
      for (unsigned k = 1; k < 3; ++k)
        {
          std::snprintf(text, sizeof text, spec, v[k]);
          out += std::string(" / ") + text;
        }
      return out;
    }

    std::string
    seconds(const double value)
    {
      char text[32];
      std::snprintf(text, sizeof text, "%.1f", value);
      return text;
    }

    std::array<double, 3>
    as_array(const solver::ep::Conductivities &s)
    {
      return {{s.longitudinal, s.transversal, s.normal}};
    }
  } // namespace

  CLI::App *
  add_tune_cv_command(CLI::App &app, TuneCvOptions &options)
  {
    CLI::App *command = app.add_subcommand(
      "tune-cv",
      "Calibrate the conductivities to the EP element size\n\n"
      "Finds, for each EP element size, the conductivities (myocardium and "
      "fast layer, along f0, s0, n0) that give the target conduction "
      "velocities on a strand discretized as the 3D run is (Q1, the scene's "
      "time step and cells); the targets are those of "
      "electrophysiology/conduction velocity (default: the scene's "
      "conductivities on a converged strand). Writes cv_calibration.md and "
      ".json; results are cached as the prepaced cells are. A scene uses "
      "them with electrophysiology/conduction velocity/calibrate = true.");
    command->add_option("SCENE", options.scene_file, "scene file (.prm)")
      ->required();
    command
      ->add_option("--sizes",
                   options.sizes,
                   "EP element sizes [mm] (default: the scene's EP mesh, its "
                   "mean edge length)")
      ->check(positive_number)
      ->delimiter(',');
    command->add_option("--out",
                        options.output_directory,
                        "output folder (default: out/<scene name>/tune-cv)");
    command->add_option("--set",
                        options.overrides,
                        "override an entry: section/entry=value (repeatable)");
    return command;
  }

  int
  tune_cv(const TuneCvOptions &options)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    const bool is_root  = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

    solver::core::Scene scene(HeartloopParameters::declare);
    HeartloopParameters parameters;
    dealii::parallel::distributed::Triangulation<3> triangulation(comm);
    fs::path                                        out;
    std::vector<double>                             sizes = options.sizes;
    if (sizes.empty())
      {
        // The scene's EP mesh: the mesh, refined as the coupled run does.
        if (!load_scene_and_mesh(options.scene_file,
                                 options.overrides,
                                 scene,
                                 parameters,
                                 triangulation))
          return bad_input;
        if (parameters.coupling.enabled)
          triangulation.refine_global(parameters.coupling.ep_refinements);
        sizes = {solver::ep::mean_edge_length(triangulation)};
      }
    else
      try
        {
          scene.read(options.scene_file);
          for (const std::string &entry : options.overrides)
            scene.override_entry(entry);
          parameters.parse(scene);
          for (const double size : sizes)
            if (!(size > 0))
              throw solver::core::InputError("--sizes",
                                             "element sizes must be positive");
        }
      catch (const std::exception &error)
        {
          if (is_root)
            std::cerr << "heartloop: error: " << error.what() << '\n';
          return bad_input;
        }
    if (!choose_output_folder(
          options.output_directory, options.scene_file, "tune-cv", out))
      return bad_input;

    std::ostringstream table;
    table << "# Conductivity calibration\n\n"
          << "Scene `" << options.scene_file
          << "`; sigma [mS/cm] and the strand velocities [m/s] along f0 / s0 "
             "/ n0 (solver/ep/conduction_velocity.h).\n\n"
          << "| EP element [mm] | sigma myocardium | v myocardium | sigma "
             "fast layer | v fast layer | strand runs | wall [s] |\n"
          << "|---|---|---|---|---|---|---|\n";
    nlohmann::ordered_json json = nlohmann::ordered_json::array();
    solver::ep::Velocities myocardium_targets{}, fast_targets{};
    double                 largest_met = 0;
    for (const double size : sizes)
      {
        char h[32];
        std::snprintf(h, sizeof h, "%.3g", size);
        try
          {
            const solver::ep::ConductivityCalibration c =
              solver::ep::calibrate_conductivities(
                parameters.electrophysiology,
                size,
                parameters.ep_run.cell_cache_folder,
                comm);
            report_calibration(c, comm);
            myocardium_targets = c.myocardium_targets;
            fast_targets       = c.fast_layer_targets;
            largest_met        = std::max(largest_met, size);
            table << "| " << h << " | " << triple(as_array(c.myocardium))
                  << " | " << triple(c.myocardium_velocities) << " | "
                  << triple(as_array(c.fast_layer)) << " | "
                  << triple(c.fast_layer_velocities) << " | " << c.strand_runs
                  << " | "
                  << (c.loaded_from_cache ? std::string("cached")
                                          : seconds(c.wall_time))
                  << " |\n";
            json.push_back(
              {{"element_size_mm", size},
               {"myocardium_sigma_mS_per_cm", as_array(c.myocardium)},
               {"myocardium_velocities_m_per_s", c.myocardium_velocities},
               {"fast_layer_sigma_mS_per_cm", as_array(c.fast_layer)},
               {"fast_layer_velocities_m_per_s", c.fast_layer_velocities},
               {"myocardium_targets_m_per_s", c.myocardium_targets},
               {"fast_layer_targets_m_per_s", c.fast_layer_targets},
               {"strand_runs", c.strand_runs},
               {"wall_s", c.wall_time}});
          }
        catch (const solver::core::InputError &error)
          {
            if (is_root)
              std::cerr << "heartloop: " << h
                        << " mm: " << scene.locate(error).what() << '\n';
            table << "| " << h << " | not reached: " << error.what()
                  << " | | | | | |\n";
            json.push_back(
              {{"element_size_mm", size}, {"not_reached", error.what()}});
          }
      }
    table << "\nTargets: myocardium " << triple(myocardium_targets)
          << " m/s, fast layer " << triple(fast_targets) << " m/s. ";
    if (largest_met > 0)
      table << "Largest element size meeting every target within 5 %: "
            << largest_met << " mm (of those tried).\n";
    else
      table << "No element size tried meets the targets.\n";
    if (is_root)
      {
        fs::create_directories(out);
        solver::io::AtomicFile::write(out / "cv_calibration.md", table.str());
        solver::io::AtomicFile::write(out / "cv_calibration.json",
                                      json.dump(2) + "\n");
        std::cout << table.str();
      }
    return largest_met > 0 ? success : bad_input;
  }
} // namespace app
