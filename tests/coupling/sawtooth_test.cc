// The sawtooth of a lagging 3D-0D coupling (docs/coupling.md): the README's
// demo set-up (10 mm biventricle, EP refined once, Delta t = 5 ms) run into
// ejection with the monolithic coupling; p_LV must not alternate from step
// to step by more than 0.5 mmHg (issue 18). Its staggered counterpart
// alternates by 0.66 mmHg (LV) and 1.24 mmHg (RV) in that demo's ejection
// (docs/verification/demo/README.md); the alternation of the staggered
// iteration itself is tested cheaply in volume_constraint_test.cc. Two
// ranks only (a 2-rank ctest): 40 coupled steps.
#include "solver/coupling/coupled_model.h"

#include "app/scene/heartloop_parameters.h"
#include "solver/analysis/ventricle_biomarkers.h"
#include "solver/core/scene.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <iostream>
#include <vector>

namespace
{
  using solver::circulation::CirculationState;

  TEST(Sawtooth, MonolithicCouplingEjectsWithoutAlternation)
  {
    solver::core::Scene      scene(app::HeartloopParameters::declare);
    app::HeartloopParameters parameters;
    scene.read("scenes/demo.prm");
    scene.override_entry("coupling/circulation coupling=monolithic");
    scene.override_entry("coupling/reference configuration/recover=false");
    // The demo's calibrated conductivities [mS/cm] (its run prints them),
    // given: no calibration in the test.
    scene.override_entry(
      "electrophysiology/conduction velocity/calibrate=false");
    for (const auto &[entry, value] :
         std::vector<std::pair<std::string, std::string>>{
           {"myocardium conductivity/longitudinal", "2.62"},
           {"myocardium conductivity/transversal", "1.72"},
           {"myocardium conductivity/normal", "1.04"},
           {"fast layer conductivity/longitudinal", "6.09"},
           {"fast layer conductivity/transversal", "3.74"},
           {"fast layer conductivity/normal", "1.98"}})
      scene.override_entry("electrophysiology/" + entry + "=" + value);
    parameters.parse(scene);

    solver::coupling::CoupledModel coupled(parameters, MPI_COMM_WORLD);
    coupled.refine_and_generate_fibers();
    solver::coupling::Electromechanics &model =
      coupled.start(parameters.circulation.initial_state);
    model.inflate_to_end_diastole();

    // 0.2 s: isovolumic contraction, the aortic valve opens near 0.1 s.
    std::vector<double> p_lv;
    std::vector<bool>   aortic;
    for (unsigned n = 0; n < 40; ++n)
      {
        ASSERT_TRUE(model.step().newton.converged);
        const auto pressures = model.chamber_pressures();
        p_lv.push_back(pressures.p_LV);
        aortic.push_back(pressures.p_LV >
                         model.circulation_state()[CirculationState::p_AR_SYS]);
      }
    unsigned n_open = 0;
    for (const bool open : aortic)
      n_open += open;
    ASSERT_GE(n_open, 10u) << "the run must reach ejection";
    const double alternation =
      solver::analysis::pressure_alternation(p_lv, aortic);
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::cout << "p_LV alternation in ejection: " << alternation
                << " mmHg over " << n_open << " open steps\n";
    EXPECT_LE(alternation, 0.5);
  }
} // namespace
