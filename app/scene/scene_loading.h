// The first steps every 3D command shares: scene, overrides, parameters,
// mesh, output folder; every input error reported before any output.
#pragma once

#include "app/scene/heartloop_parameters.h"

#include "solver/core/scene.h"
#include "solver/ep/conduction_velocity.h"
#include "solver/ep/ttp06_cell.h"
#include "solver/geometry/tetrahedral_import.h"

#include <deal.II/distributed/tria.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace app
{
  /**
   * Reads @p scene_file, applies @p overrides and parses every module (a
   * mesh file is taken relative to the scene). On bad input prints one line
   * (on the root rank) and returns false.
   */
  bool
  load_scene(const std::string              &scene_file,
             const std::vector<std::string> &overrides,
             solver::core::Scene            &scene,
             HeartloopParameters            &parameters);

  /**
   * load_scene(), then builds the biventricular mesh (a mesh file is taken
   * relative to the scene). On bad input prints one line (on the root rank) and
   * returns false. @p import, if given, receives what the import of a
   * tetrahedral file found (nothing for other meshes); such an import says its
   * size and time on one line.
   */
  bool
  load_scene_and_mesh(
    const std::string                               &scene_file,
    const std::vector<std::string>                  &overrides,
    solver::core::Scene                             &scene,
    HeartloopParameters                             &parameters,
    dealii::parallel::distributed::Triangulation<3> &triangulation,
    std::optional<solver::geometry::ImportReport>   *import = nullptr);

  /// Why heartloop could not write @p target (a folder if @p folder, else a
  /// file) given by command-line @p option, found before anything is
  /// computed: it exists as the other kind, a file's folder does not exist,
  /// a folder's nearest existing ancestor is not a folder, or that folder is
  /// not writable. The refusal as "<option> <target>: <why>", "" if it can
  /// be written.
  std::string
  output_refusal(const std::string           &option,
                 const std::filesystem::path &target,
                 bool                         folder);

  /// @p given, or out/<scene name>/@p command; false (with one line printed)
  /// if it cannot be written there (output_refusal).
  bool
  choose_output_folder(const std::string     &given,
                       const std::string     &scene_file,
                       const std::string     &command,
                       std::filesystem::path &folder);

  /// Creates @p folder (and @p folder/images) and writes scene.resolved.prm
  /// into it. Root rank only.
  void
  create_output_folder(const solver::core::Scene   &scene,
                       const std::filesystem::path &folder);

  /// The prepaced cell (paper Sec. 3.3: beats of the heart period at the
  /// single cell), computed or loaded from the cache on rank 0, broadcast;
  /// one line on stderr says which.
  solver::ep::Ttp06State
  prepaced_cell(const HeartloopParameters &parameters, MPI_Comm comm);

  /// One line on stderr (rank 0): the calibrated conductivities, the
  /// velocities they reach and where they came from.
  void
  report_calibration(const solver::ep::ConductivityCalibration &calibration,
                     MPI_Comm                                   comm);
} // namespace app
