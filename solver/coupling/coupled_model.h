// The 3D-0D model assembled from its parameters (paper Secs. 2-3): the
// meshes, the stress-free reference configuration, the fibers, the
// Electromechanics and its end-diastolic inflation. No printing, no files:
// what each stage did comes back as a plain struct.
#pragma once

#include "solver/activation/rdq18_ann.h"
#include "solver/circulation/circulation_state.h"
#include "solver/circulation/ventricle_emulator.h"
#include "solver/coupling/electromechanics.h"
#include "solver/coupling/model_parameters.h"
#include "solver/coupling/reference_configuration.h"
#include "solver/ep/conduction_velocity.h"
#include "solver/ep/ttp06_cell.h"
#include "solver/fibers/fiber_field.h"

#include <deal.II/base/point.h>
#include <deal.II/distributed/tria.h>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace solver::coupling
{
  /// The stress-free reference configuration Omega_0 (paper Sec. 2.3).
  struct ReferenceRecovery
  {
    double resting_permissivity; ///< of the force model at rest [-]
    double residual_tension;     ///< T~_a P_0 [Pa]
    std::vector<ReferenceIteration> iterations;
    double imaged_lv_volume;    ///< LV cavity of the imaged mesh [m^3]
    double reference_lv_volume; ///< LV cavity of Omega_0 [m^3]
    double wall_time;           ///< [s]
  };

  /// The end-diastolic inflation from Omega_0 to the circulation's V_LV,
  /// V_RV (paper Sec. 2.3).
  struct Inflation
  {
    std::vector<ConstrainedStepReport> steps;
    /// (V [mL], p [mmHg]) after each step, LV and RV: a simulated EDPVR.
    std::array<std::vector<circulation::PressureVolumeSample>, 2> edpvr;
  };

  class CoupledModel
  {
  public:
    /// The mechanics mesh and, with coupling/ep refinements > 0, the EP
    /// mesh (refined from it by refine_and_generate_fibers()); the force
    /// model's weights. @throws core::InputError for bad input (nothing
    /// computed yet).
    CoupledModel(const ModelParameters &parameters, MPI_Comm comm);
    ~CoupledModel();

    /// The cells' initial state (single-cell prepacing, paper Sec. 3.3);
    /// without it, TTP06's own initial state.
    void
    set_cell_state(const ep::Ttp06State &cells)
    {
      cells_ = cells;
    }

    /// T~_a P_0 [Pa] and the resting permissivity of the reference
    /// configuration's residual active tension (Sec. 2.3: the cells'
    /// resting calcium, SL = 2.2 um).
    std::pair<double, double>
    residual_tension() const;

    /// Moves the coarse mesh (and the EP mesh, not yet refined) to Omega_0
    /// by the fixed point of ReferenceConfiguration. @throws on failure.
    ReferenceRecovery
    recover_reference_configuration();

    /// Omega_0 given by its coarse vertices (a checkpoint's).
    void
    move_to_reference(const std::vector<dealii::Point<3>> &vertices);

    /// Refines the EP mesh (coupling/ep refinements) and generates the
    /// fibers on both meshes: after Omega_0 is in place. With
    /// electrophysiology/conduction velocity/calibrate, the conductivities
    /// are then calibrated to the EP mesh (calibration()).
    /// @throws core::InputError for targets the EP mesh cannot reach.
    void
    refine_and_generate_fibers();

    /// The conductivity calibration, if the scene asked for one.
    const std::optional<ep::ConductivityCalibration> &
    calibration() const
    {
      return calibration_;
    }

    /// A new Electromechanics at @p state, not inflated (a checkpoint's
    /// state replaces the inflation). @throws core::InputError.
    Electromechanics &
    start(const circulation::CirculationState &state);

    /// The quasi-static inflation of the started model to the volumes of
    /// its circulation state. @throws mechanics::NewtonDivergence when they
    /// cannot be reached.
    Inflation
    inflate();

    Electromechanics &
    electromechanics()
    {
      return *model_;
    }

    const dealii::parallel::distributed::Triangulation<3> &
    mechanics_mesh() const
    {
      return mechanics_mesh_;
    }

    /// The EP mesh: the mechanics mesh itself without refinements.
    const dealii::parallel::distributed::Triangulation<3> &
    ep_mesh() const
    {
      return parameters_.coupling.ep_refinements > 0 ? ep_mesh_
                                                     : mechanics_mesh_;
    }

    const fibers::FiberField &
    fibers() const
    {
      return *fibers_;
    }

  private:
    const ModelParameters                          &parameters_;
    std::optional<ep::Ttp06State>                   cells_;
    dealii::parallel::distributed::Triangulation<3> mechanics_mesh_, ep_mesh_;
    std::optional<activation::Rdq18Ann>             network_;
    std::optional<fibers::FiberField>               fibers_, fine_fibers_;
    /// The scene's electrophysiology, with calibrated conductivities.
    ep::MonodomainParameters                   electrophysiology_;
    std::optional<ep::ConductivityCalibration> calibration_;
    std::unique_ptr<ElectromechanicsSetup>     setup_;
    std::unique_ptr<Electromechanics>          model_;
  };
} // namespace solver::coupling
