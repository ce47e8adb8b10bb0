// The conductivity calibration (solver/ep/conduction_velocity.h): the
// strand velocity against the continuum's sqrt(sigma) law, calibrated
// velocities on a slab (another discretization) at two element sizes, and
// bad targets refused.
#include "solver/core/input_error.h"
#include "solver/ep/conduction_velocity.h"

#include <deal.II/base/mpi.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>

namespace
{
  using solver::ep::ConductionVelocityParameters;
  using solver::ep::MonodomainParameters;

  /// A cache folder of the running test's own (the tests may run in
  /// parallel processes).
  std::filesystem::path
  cache_folder()
  {
    return std::filesystem::temp_directory_path() /
           ("heartloop_cv_test_" +
            std::string(
              ::testing::UnitTest::GetInstance()->current_test_info()->name()));
  }

  TEST(ConductionVelocity, StrandVelocityGrowsAsTheSquareRootOfSigma)
  {
    const MonodomainParameters p = MonodomainParameters::defaults();
    const double               v1 =
      solver::ep::strand_conduction_velocity(p, 0.25, 1.07, MPI_COMM_WORLD);
    const double v4 =
      solver::ep::strand_conduction_velocity(p, 0.25, 4.28, MPI_COMM_WORLD);
    std::cout << "strand at 0.25 mm: " << v1 << " m/s (sigma 1.07 mS/cm), "
              << v4 << " m/s (4.28)\n";
    EXPECT_GT(v1, 0.3);
    EXPECT_LT(v1, 1.0);
    // Four times sigma, twice the speed, up to the discretization.
    EXPECT_NEAR(v4 / v1, 2.0, 0.15);
  }

  TEST(ConductionVelocity, CalibratedVelocitiesWithin3PercentOnASlab)
  {
    MonodomainParameters          p  = MonodomainParameters::defaults();
    ConductionVelocityParameters &cv = p.conduction_velocity;
    cv.calibrate                     = true;
    cv.targets               = ConductionVelocityParameters::Targets::given;
    cv.myocardium_velocities = {{0.6, 0.4, 0.25}};
    cv.fast_layer_velocities = {{1.2, 0.8, 0.5}};
    std::filesystem::remove_all(cache_folder());
    for (const double h : {0.5, 1.0})
      {
        const auto c = solver::ep::calibrate_conductivities(p,
                                                            h,
                                                            cache_folder(),
                                                            MPI_COMM_WORLD);
        EXPECT_FALSE(c.loaded_from_cache);
        const std::array<double, 3> sigma{{c.myocardium.longitudinal,
                                           c.myocardium.transversal,
                                           c.myocardium.normal}};
        for (unsigned k = 0; k < 3; ++k)
          {
            // Another discretization: a slab four elements wide.
            const double v = solver::ep::strand_conduction_velocity(
              p, h, sigma[k], MPI_COMM_WORLD, 4);
            std::cout << h << " mm, direction " << k << ": sigma " << sigma[k]
                      << " mS/cm, strand " << c.myocardium_velocities[k]
                      << " m/s, slab " << v << " m/s, target "
                      << cv.myocardium_velocities[k] << '\n';
            EXPECT_NEAR(v,
                        cv.myocardium_velocities[k],
                        0.03 * cv.myocardium_velocities[k]);
          }
        // The second time from the cache, the same numbers.
        const auto again = solver::ep::calibrate_conductivities(p,
                                                                h,
                                                                cache_folder(),
                                                                MPI_COMM_WORLD);
        EXPECT_TRUE(again.loaded_from_cache);
        EXPECT_EQ(again.myocardium.longitudinal, c.myocardium.longitudinal);
        EXPECT_EQ(again.fast_layer.normal, c.fast_layer.normal);
      }
  }

  /// The default targets are the scene's conductivities on the converged
  /// strand (0.05 mm, 0.005 ms): on a fine mesh with a finer step (0.05 mm,
  /// 0.0025 ms) the calibration barely moves them.
  TEST(ConductionVelocity, FineMeshChangesSigmaByLessThan5Percent)
  {
    MonodomainParameters p          = MonodomainParameters::defaults();
    p.conduction_velocity.calibrate = true;
    p.time_step                     = 0.0025;
    const auto c                    = solver::ep::calibrate_conductivities(p,
                                                        0.05,
                                                        cache_folder(),
                                                        MPI_COMM_WORLD);
    const std::array<std::pair<double, double>, 6> pairs{
      {{c.myocardium.longitudinal, p.myocardium.longitudinal},
       {c.myocardium.transversal, p.myocardium.transversal},
       {c.myocardium.normal, p.myocardium.normal},
       {c.fast_layer.longitudinal, p.fast_layer.longitudinal},
       {c.fast_layer.transversal, p.fast_layer.transversal},
       {c.fast_layer.normal, p.fast_layer.normal}}};
    std::cout << "converged targets: myocardium " << c.myocardium_targets[0]
              << " / " << c.myocardium_targets[1] << " / "
              << c.myocardium_targets[2] << " m/s, fast layer "
              << c.fast_layer_targets[0] << " / " << c.fast_layer_targets[1]
              << " / " << c.fast_layer_targets[2] << " m/s\n";
    for (const auto &[calibrated, scene] : pairs)
      {
        std::cout << "sigma " << scene << " -> " << calibrated
                  << " mS/cm at 0.05 mm, 0.0025 ms\n";
        EXPECT_NEAR(calibrated, scene, 0.05 * scene);
      }
  }

  TEST(ConductionVelocity, UnreachableTargetNamesTheEntry)
  {
    MonodomainParameters          p  = MonodomainParameters::defaults();
    ConductionVelocityParameters &cv = p.conduction_velocity;
    cv.calibrate                     = true;
    cv.targets               = ConductionVelocityParameters::Targets::given;
    cv.myocardium_velocities = {{30, 0.4, 0.25}}; // 100 sigma gives ~6 m/s
    cv.fast_layer_velocities = {{1.2, 0.8, 0.5}};
    try
      {
        solver::ep::calibrate_conductivities(p,
                                             1.0,
                                             cache_folder(),
                                             MPI_COMM_WORLD);
        FAIL() << "30 m/s reached";
      }
    catch (const solver::core::InputError &error)
      {
        EXPECT_EQ(error.entry(),
                  "electrophysiology/conduction velocity/myocardium "
                  "velocities");
        EXPECT_NE(std::string(error.what()).find("cannot be reached"),
                  std::string::npos);
      }
  }
} // namespace
