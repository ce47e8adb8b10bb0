// RDQ18-ANN: the published equilibrium, the demo calcium transient of the
// authors' repository (GitHub FrancescoRegazzoni/cardiac-activation-ann),
// the active tension, and the errors for damaged weight files and bad
// parameters.
#include "solver/activation/activation_parameters.h"
#include "solver/activation/active_force_model.h"
#include "solver/activation/calcium_transient.h"
#include "solver/activation/rdq18_ann.h"
#include "solver/core/input_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

using namespace solver::activation;
using solver::core::InputError;

namespace
{
  Rdq18Ann
  built_in_network()
  {
    return Rdq18Ann::load(ActivationParameters::default_weights_folder());
  }

  struct Peak
  {
    double permissivity; ///< [-]
    double time;         ///< [s]
  };

  /// Forward Euler from the initial state through the demo transient at SL =
  /// 2.2 um for 0.6 s; the calcium is taken at the start of each step.
  Peak
  demo_peak(const double dt)
  {
    const Rdq18Ann         network = built_in_network();
    const CalciumTransient calcium; // c0 0.1, cmax 1.1, tau 0.02/0.05, t0 0.01
    ActiveForceModel       model(network, ActivationParameters::defaults(), 1);
    model.set_state(0, {network.initial_state()[0]});
    model.set_state(1, {network.initial_state()[1]});
    const auto n_steps = static_cast<unsigned>(std::lround(0.6 / dt));
    const std::vector<double> sarcomere_length{2.2};
    Peak                      peak{model.permissivity(0), 0};
    for (unsigned n = 0; n < n_steps; ++n)
      {
        model.advance(dt, {calcium(n * dt)}, sarcomere_length);
        if (model.permissivity(0) > peak.permissivity)
          peak = {model.permissivity(0), (n + 1) * dt};
      }
    return peak;
  }

  /// A copy of the built-in weights folder in a fresh temporary folder.
  std::filesystem::path
  copy_of_weights(const std::string &name)
  {
    const std::filesystem::path folder =
      std::filesystem::temp_directory_path() /
      ("heartloop_activation_test_" + name);
    std::filesystem::remove_all(folder);
    std::filesystem::copy(ActivationParameters::default_weights_folder(),
                          folder);
    return folder;
  }

  void
  write(const std::filesystem::path &file, const std::string &text)
  {
    std::ofstream stream(file);
    stream << text;
  }

  /// The InputError that loading @p folder throws.
  InputError
  load_error(const std::filesystem::path &folder)
  {
    try
      {
        Rdq18Ann::load(folder.string());
      }
    catch (const InputError &error)
      {
        return error;
      }
    ADD_FAILURE() << "no InputError for " << folder;
    return InputError("", "");
  }
} // namespace

TEST(Rdq18Ann, InitialStateIsEquilibrium)
{
  const Rdq18Ann  network = built_in_network();
  Rdq18Ann::State ds_dt;
  network.rhs(network.initial_state(), 0.1, 2.2, ds_dt);
  EXPECT_LT(std::hypot(ds_dt[0], ds_dt[1]), 1e-12);
  EXPECT_DOUBLE_EQ(network.initial_state()[0], 0.00149278707634298);
  EXPECT_EQ(network.initial_state()[1], 0);
  EXPECT_EQ(Rdq18Ann::permissivity({{0.3, 0.7}}), 0.3);
}

TEST(Rdq18Ann, DemoTransientPeak)
{
  const Peak peak = demo_peak(1e-3);
  std::cout << "dt = 1 ms: P_max = " << peak.permissivity
            << " at t = " << peak.time << " s\n";
  RecordProperty("P_max_dt_1ms", std::to_string(peak.permissivity));
  RecordProperty("t_max_dt_1ms", std::to_string(peak.time));
  EXPECT_NEAR(peak.permissivity, 0.240, 5e-3);
  EXPECT_NEAR(peak.time, 0.126, 2e-3);
}

TEST(Rdq18Ann, DemoTransientPeakConvergesInTime)
{
  const Peak coarse = demo_peak(1e-3);
  const Peak fine   = demo_peak(1e-4);
  std::cout << "dt = 0.1 ms: P_max = " << fine.permissivity
            << " at t = " << fine.time << " s\n";
  RecordProperty("P_max_dt_0.1ms", std::to_string(fine.permissivity));
  RecordProperty("t_max_dt_0.1ms", std::to_string(fine.time));
  EXPECT_NEAR(fine.permissivity, coarse.permissivity, 2e-3);
}

TEST(CalciumTransient, PeakAndRest)
{
  const CalciumTransient calcium{0.1, 1.1, 0.02, 0.05, 0.01};
  EXPECT_EQ(calcium(0), 0.1);
  EXPECT_EQ(calcium(0.0099), 0.1);
  EXPECT_NEAR(calcium(0.01), 0.1, 1e-15);
  const double t_peak = calcium.t0 + calcium.peak_delay();
  EXPECT_NEAR(calcium(t_peak), 1.1, 1e-12);
  EXPECT_LT(calcium(t_peak - 1e-3), calcium(t_peak));
  EXPECT_LT(calcium(t_peak + 1e-3), calcium(t_peak));

  // Swapped time constants give the same positive transient.
  const CalciumTransient swapped{0.1, 1.1, 0.05, 0.02, 0.01};
  EXPECT_NEAR(swapped(t_peak), 1.1, 1e-12);
  EXPECT_NEAR(swapped(0.1), calcium(0.1), 1e-14);
}

TEST(ActiveForceModel, ActiveTension)
{
  ActivationParameters parameters = ActivationParameters::defaults();
  EXPECT_EQ(parameters.maximum_tension, 840e3);
  EXPECT_EQ(parameters.contractility_ratio, 0.6);
  EXPECT_EQ(parameters.reference_sarcomere_length, 2.0);
  ActiveForceModel model(built_in_network(), parameters, 3);
  model.set_state(0, {0.25, 0.5, 1.0});
  EXPECT_DOUBLE_EQ(model.active_tension(0, 1.0), 840e3 * 0.25);
  EXPECT_DOUBLE_EQ(model.active_tension(1, 0.0), 840e3 * 0.5 * 0.6);
  EXPECT_DOUBLE_EQ(model.active_tension(2, 0.5), 840e3 * (0.5 + 0.6 * 0.5));
  EXPECT_DOUBLE_EQ(model.sarcomere_length(1.0), 2.0);
  EXPECT_DOUBLE_EQ(model.sarcomere_length(1.21), 2.2);
}

TEST(ActiveForceModel, InitializeReachesSteadyState)
{
  const Rdq18Ann   network = built_in_network();
  ActiveForceModel model(network, ActivationParameters::defaults(), 4);
  model.initialize(0.1, 2.0);
  for (unsigned i = 0; i < model.n_points(); ++i)
    {
      const Rdq18Ann::State s{{model.state(0)[i], model.state(1)[i]}};
      Rdq18Ann::State       ds_dt;
      network.rhs(s, 0.1, 2.0, ds_dt);
      EXPECT_LT(std::hypot(ds_dt[0], ds_dt[1]), 1e-12);
    }
  // The published equilibrium is found again.
  const Rdq18Ann::State s = ActiveForceModel::steady_state(network, 0.1, 2.2);
  EXPECT_NEAR(s[0], network.initial_state()[0], 1e-10);
  EXPECT_NEAR(s[1], network.initial_state()[1], 1e-10);
}

TEST(Rdq18Ann, LengthDependence)
{
  const Rdq18Ann network = built_in_network();
  const double   long_sarcomere =
    ActiveForceModel::steady_state(network, 1.0, 2.2)[0];
  const double short_sarcomere =
    ActiveForceModel::steady_state(network, 1.0, 1.9)[0];
  std::cout << "steady P at Ca = 1 uM: " << long_sarcomere << " (SL 2.2 um), "
            << short_sarcomere << " (SL 1.9 um)\n";
  EXPECT_GT(long_sarcomere, short_sarcomere);
}

TEST(Rdq18Ann, DamagedWeightFiles)
{
  {
    const auto folder = copy_of_weights("truncated");
    write(folder / "weights_1.csv",
          "1,2,3,4,5,6\n1,2,3,4,5,6\n1,2,3,4,5\n1,2,3,4,5,6\n1,2,3,4,5,6\n"
          "1,2,3,4,5,6\n");
    const InputError error = load_error(folder);
    EXPECT_NE(error.file().find("weights_1.csv"), std::string::npos);
    EXPECT_EQ(error.line(), 3u);
    EXPECT_EQ(error.entry(), "weights_1.csv row 3");
    std::filesystem::remove_all(folder);
  }
  {
    const auto folder = copy_of_weights("not_a_number");
    write(folder / "weights_2.csv", "1,2,3,4,5,6\n\n1,x2,3,4,5,6\n");
    const InputError error = load_error(folder);
    EXPECT_NE(error.file().find("weights_2.csv"), std::string::npos);
    EXPECT_EQ(error.line(), 3u);
    EXPECT_EQ(error.entry(), "weights_2.csv row 2 column 2");
    std::filesystem::remove_all(folder);
  }
  {
    const auto folder = copy_of_weights("missing_rows");
    write(folder / "biases_0.csv", "1\n2\n3\n");
    const InputError error = load_error(folder);
    EXPECT_NE(error.file().find("biases_0.csv"), std::string::npos);
    EXPECT_EQ(error.line(), 3u);
    std::filesystem::remove_all(folder);
  }
  {
    const auto folder = copy_of_weights("missing_file");
    std::filesystem::remove(folder / "initial_state.csv");
    const InputError error = load_error(folder);
    EXPECT_NE(error.file().find("initial_state.csv"), std::string::npos);
    std::filesystem::remove_all(folder);
  }
  {
    // Biases one per line load as well as on one row.
    const auto folder = copy_of_weights("column");
    write(folder / "biases_2.csv", "-12.3252815427869\n-7.98245632382205\n");
    const Rdq18Ann  column = Rdq18Ann::load(folder.string());
    const Rdq18Ann  row    = built_in_network();
    Rdq18Ann::State a, b;
    column.rhs({{0.1, 0.2}}, 0.5, 2.1, a);
    row.rhs({{0.1, 0.2}}, 0.5, 2.1, b);
    EXPECT_EQ(a, b);
    std::filesystem::remove_all(folder);
  }
}

TEST(ActivationParameters, BadValuesNameTheEntry)
{
  const auto error_entry = [](const std::string &entry,
                              const std::string &value) -> std::string {
    dealii::ParameterHandler prm;
    ActivationParameters::declare(prm);
    prm.enter_subsection("activation");
    prm.set(entry, value);
    prm.leave_subsection();
    ActivationParameters parameters;
    try
      {
        parameters.parse(prm);
      }
    catch (const InputError &error)
      {
        return error.entry();
      }
    return "";
  };
  EXPECT_EQ(error_entry("maximum tension", "0"), "activation/maximum tension");
  EXPECT_EQ(error_entry("maximum tension", "-1e3"),
            "activation/maximum tension");
  EXPECT_EQ(error_entry("reference sarcomere length", "0"),
            "activation/reference sarcomere length");
  EXPECT_EQ(error_entry("contractility ratio", "0"),
            "activation/contractility ratio");
  EXPECT_EQ(error_entry("contractility ratio", "1.2"),
            "activation/contractility ratio");
  EXPECT_EQ(error_entry("contractility ratio", "1"), "");
  EXPECT_EQ(error_entry("weights folder", "/nonexistent/folder"),
            "activation/weights folder");

  dealii::ParameterHandler prm;
  CalciumTransient::declare(prm);
  prm.enter_subsection("calcium transient");
  prm.set("tau2", "0.02");
  prm.leave_subsection();
  CalciumTransient transient;
  try
    {
      transient.parse(prm);
      ADD_FAILURE() << "tau1 = tau2 accepted";
    }
  catch (const InputError &error)
    {
      EXPECT_EQ(error.entry(), "calcium transient/tau2");
    }
}

TEST(ActiveForceModel, VectorizedStepMatchesScalarRhs)
{
  // The vectorized loop of advance() (libmvec tanh, FMA) against rhs().
  const Rdq18Ann      network = built_in_network();
  constexpr unsigned  n       = 37; // not a multiple of the vector width
  ActiveForceModel    model(network, ActivationParameters::defaults(), n);
  std::vector<double> s1(n), s2(n), calcium(n), sarcomere_length(n);
  for (unsigned i = 0; i < n; ++i)
    {
      s1[i]               = 0.02 * i;
      s2[i]               = 0.5 - 0.01 * i;
      calcium[i]          = 0.1 + 0.03 * i;
      sarcomere_length[i] = 1.8 + 0.013 * i;
    }
  model.set_state(0, s1);
  model.set_state(1, s2);
  constexpr double dt = 1e-3;
  model.advance(dt, calcium, sarcomere_length);
  for (unsigned i = 0; i < n; ++i)
    {
      Rdq18Ann::State ds_dt;
      network.rhs({{s1[i], s2[i]}}, calcium[i], sarcomere_length[i], ds_dt);
      EXPECT_NEAR(model.state(0)[i], s1[i] + dt * ds_dt[0], 1e-13);
      EXPECT_NEAR(model.state(1)[i], s2[i] + dt * ds_dt[1], 1e-13);
    }
}
