// Saved states and run folders (app/outputs): hand-made mechanics and EP
// surfaces written as a run writes them and read back, directly and through
// a RunFolder with its traces.csv, to the same doubles; a folder that is not
// a coupled run's, a missing or damaged state file, refused with its name.
#include "app/outputs/run_folder.h"
#include "app/outputs/saved_state.h"

#include "solver/circulation/circulation_simulation.h"
#include "solver/core/input_error.h"

#include "tests/support/temporary_folder.h"

#include <gtest/gtest.h>


#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace
{
  namespace fs = std::filesystem;
  using app::RunFolder;
  using app::SavedState;
  using solver::circulation::CirculationState;
  using solver::circulation::CirculationTrace;
  using solver::geometry::BoundarySurface;

  /// This file's temporary folders.
  struct TemporaryFolder : test_support::TemporaryFolder
  {
    TemporaryFolder()
        : test_support::TemporaryFolder("outputs_test")
    {
    }
  };

  /// A value that needs all 17 digits, different for every (seed, i).
  double
  awkward(const unsigned seed, const std::size_t i)
  {
    return std::sqrt(2.0 + seed) * std::pow(10.0, int(i % 7) - 3) / 3.0 *
           (i % 2 ? -1 : 1);
  }

  /// A 3 x 2 grid of quadrilaterals (12 points) bent out of its plane,
  /// with boundary ids 0..5 and @p fields at its points.
  BoundarySurface
  grid_surface(const std::vector<std::string> &fields, const unsigned seed)
  {
    BoundarySurface s;
    for (unsigned j = 0; j < 3; ++j)
      for (unsigned i = 0; i < 4; ++i)
        s.points.emplace_back(1e-2 * i / 3.0,
                              7e-3 * j / 3.0 + 1e-3 * seed,
                              1e-3 * std::sin(i + 2.0 * j));
    for (unsigned j = 0; j < 2; ++j)
      for (unsigned i = 0; i < 3; ++i)
        {
          s.quads.push_back(
            {{4 * j + i, 4 * j + i + 1, 4 * j + i + 5, 4 * j + i + 4}});
          s.ids.push_back(
            static_cast<dealii::types::boundary_id>((3 * j + i + seed) % 6));
        }
    for (std::size_t f = 0; f < fields.size(); ++f)
      for (std::size_t p = 0; p < s.points.size(); ++p)
        s.point_fields[fields[f]].push_back(
          awkward(seed + static_cast<unsigned>(f), p));
    s.point_fields[fields.front()][3] = -0.0;
    return s;
  }

  /// Every field a coupled run's surfaces carry.
  SavedState
  hand_made_state(const unsigned frame)
  {
    SavedState state;
    state.frame     = frame;
    state.time      = 0.1 * frame + 1.0 / 3; // not a short decimal
    state.ep_time   = state.time + 1e-17 * frame + 1e-3 / 7;
    state.mechanics = grid_surface({"|d|",
                                    "d_x",
                                    "d_y",
                                    "d_z",
                                    "S_ff",
                                    "S_ss",
                                    "S_nn",
                                    "J",
                                    "T_a",
                                    "f_x",
                                    "f_y",
                                    "f_z",
                                    "helix_angle"},
                                   frame);
    state.ep        = grid_surface({"V", "Ca_i"}, frame + 10);
    return state;
  }

  void
  expect_same_surface(const BoundarySurface &got,
                      const BoundarySurface &expected,
                      const std::string     &which)
  {
    ASSERT_EQ(got.points.size(), expected.points.size()) << which;
    for (std::size_t i = 0; i < expected.points.size(); ++i)
      for (unsigned c = 0; c < 3; ++c)
        EXPECT_EQ(got.points[i][c], expected.points[i][c])
          << which << " point " << i;
    EXPECT_EQ(got.quads, expected.quads) << which;
    EXPECT_EQ(got.ids, expected.ids) << which;
    ASSERT_EQ(got.point_fields.size(), expected.point_fields.size()) << which;
    for (const auto &[name, values] : expected.point_fields)
      {
        ASSERT_TRUE(got.point_fields.count(name)) << which << ' ' << name;
        const std::vector<double> &read = got.point_fields.at(name);
        ASSERT_EQ(read.size(), values.size()) << which << ' ' << name;
        for (std::size_t i = 0; i < values.size(); ++i)
          {
            EXPECT_EQ(read[i], values[i]) << which << ' ' << name << i;
            EXPECT_EQ(std::signbit(read[i]), std::signbit(values[i]))
              << which << ' ' << name << i;
          }
      }
  }

  void
  expect_same_state(const SavedState &got, const SavedState &expected)
  {
    EXPECT_EQ(got.frame, expected.frame);
    EXPECT_EQ(got.tag(), expected.tag());
    EXPECT_EQ(got.time, expected.time);
    EXPECT_EQ(got.ep_time, expected.ep_time);
    EXPECT_EQ(got.has_fibers(), expected.has_fibers());
    expect_same_surface(got.mechanics, expected.mechanics, "mechanics");
    expect_same_surface(got.ep, expected.ep, "ep");
  }

  /// A trace with a sample at each state's time (and between them).
  CirculationTrace
  trace_through(const std::vector<SavedState> &states)
  {
    CirculationTrace trace;
    for (const SavedState &state : states)
      for (const double t : {state.time, state.time + 0.05})
        {
          const std::size_t k = trace.size();
          trace.time.push_back(t);
          CirculationState c;
          for (unsigned i = 0; i < CirculationState::n_components; ++i)
            c[i] = awkward(i, k);
          trace.states.push_back(c);
          trace.pressures.push_back(
            {awkward(20, k), awkward(21, k), awkward(22, k), -0.0});
          trace.flows.push_back(
            {awkward(30, k), 0.0, 1e300 * awkward(31, k), M_PI});
          trace.blood_volume.push_back(0);
        }
    return trace;
  }

  /// RUN_DIR of a coupled run with @p n states (and its trace if @p trace).
  std::vector<SavedState>
  make_run(const fs::path &folder, const unsigned n, const bool trace)
  {
    fs::create_directories(folder / "vtu");
    std::ofstream(folder / "scene.resolved.prm")
      << "subsection coupling\n  set enabled = true\nend\n";
    std::vector<SavedState> states;
    for (unsigned frame = 0; frame < n; ++frame)
      {
        states.push_back(hand_made_state(frame));
        states.back().write(folder);
      }
    if (trace)
      {
        std::ofstream csv(folder / "traces.csv");
        trace_through(states).write_csv(csv, 1);
      }
    return states;
  }

  /// The error @p open throws as an InputError ("" if none).
  template <typename Open>
  std::string
  input_error_of(const Open &open)
  {
    try
      {
        open();
      }
    catch (const solver::core::InputError &error)
      {
        return error.what();
      }
    return "";
  }

  TEST(SavedState, TagsAndTimes)
  {
    EXPECT_EQ(SavedState::tag(0), "0000");
    EXPECT_EQ(SavedState::tag(42), "0042");
    EXPECT_EQ(SavedState::tag(12345), "12345");
    SavedState state;
    state.time = 0.0304;
    EXPECT_EQ(state.when(), "t = 30 ms");
  }

  TEST(SavedState, WrittenAndReadBackExactly)
  {
    const TemporaryFolder folder;
    fs::create_directories(folder.path() / "vtu");
    const SavedState written = hand_made_state(7);
    written.write(folder.path());
    EXPECT_TRUE(
      fs::is_regular_file(folder.path() / "vtu/mechanics_surface_0007.vtu"));
    EXPECT_TRUE(fs::is_regular_file(folder.path() / "vtu/ep_surface_0007.vtu"));
    const SavedState read = SavedState::read(folder.path(), 7);
    expect_same_state(read, written);
    EXPECT_TRUE(read.has_fibers());
    EXPECT_EQ(&read.surface("potential"), &read.ep);
    EXPECT_EQ(&read.surface("S_ff"), &read.mechanics);
  }

  TEST(SavedState, MissingOrDamagedFilesAreNamed)
  {
    const TemporaryFolder folder;
    fs::create_directories(folder.path() / "vtu");
    const auto error_of = [&](const unsigned frame) -> std::string {
      try
        {
          SavedState::read(folder.path(), frame);
        }
      catch (const std::runtime_error &error)
        {
          return error.what();
        }
      return "";
    };
    const fs::path mechanics = folder.path() / "vtu/mechanics_surface_0000.vtu";
    EXPECT_NE(error_of(0).find(mechanics.string()), std::string::npos)
      << error_of(0);

    // The EP file missing.
    hand_made_state(0).write(folder.path());
    const fs::path ep = folder.path() / "vtu/ep_surface_0000.vtu";
    fs::remove(ep);
    EXPECT_NE(error_of(0).find(ep.string()), std::string::npos) << error_of(0);

    // Not a VTU.
    std::ofstream(ep) << "<VTKFile type=\"UnstructuredGrid\"> broken";
    EXPECT_NE(error_of(0).find(ep.string()), std::string::npos) << error_of(0);

    // A mechanics surface without a field the frames need.
    SavedState state = hand_made_state(1);
    state.mechanics.point_fields.erase("S_nn");
    state.write(folder.path());
    const std::string no_field = error_of(1);
    EXPECT_NE(no_field.find("mechanics_surface_0001.vtu"), std::string::npos)
      << no_field;
    EXPECT_NE(no_field.find("S_nn"), std::string::npos) << no_field;
  }

  TEST(RunFolder, StatesAndTraceReadBackExactly)
  {
    const TemporaryFolder         folder;
    const std::vector<SavedState> written = make_run(folder.path(), 3, true);
    const RunFolder               run(folder.path());
    EXPECT_EQ(run.folder(), folder.path());
    EXPECT_TRUE(run.parameters().coupling.enabled);
    ASSERT_EQ(run.n_states(), 3u);
    for (unsigned frame = 0; frame < 3; ++frame)
      {
        const SavedState state = run.state(frame);
        expect_same_state(state, written[frame]);
        // The state's sample of the trace: the time matches exactly.
        ASSERT_TRUE(run.find_sample(state.time).has_value()) << frame;
        EXPECT_EQ(*run.find_sample(state.time), 2u * frame);
        EXPECT_EQ(run.sample_of(state), 2u * frame);
      }
    EXPECT_THROW(run.state(3), std::out_of_range);
    EXPECT_FALSE(run.find_sample(written[0].time + 1e-12).has_value());

    ASSERT_TRUE(run.has_trace());
    const CirculationTrace  expected = trace_through(written);
    const CirculationTrace &trace    = run.trace();
    ASSERT_EQ(trace.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k)
      {
        EXPECT_EQ(trace.time[k], expected.time[k]);
        for (unsigned i = 0; i < CirculationState::n_components; ++i)
          EXPECT_EQ(trace.states[k][i], expected.states[k][i]) << k << ' ' << i;
        const auto &p = trace.pressures[k], &q = expected.pressures[k];
        EXPECT_EQ(p.p_LA, q.p_LA);
        EXPECT_EQ(p.p_LV, q.p_LV);
        EXPECT_EQ(p.p_RA, q.p_RA);
        EXPECT_EQ(p.p_RV, q.p_RV);
        EXPECT_TRUE(std::signbit(p.p_RV));
        const auto &f = trace.flows[k], &g = expected.flows[k];
        EXPECT_EQ(f.Q_MV, g.Q_MV);
        EXPECT_EQ(f.Q_AV, g.Q_AV);
        EXPECT_EQ(f.Q_TV, g.Q_TV);
        EXPECT_EQ(f.Q_PV, g.Q_PV);
      }
  }

  TEST(RunFolder, StatesCountUpToTheFirstGapAndTraceIsOptional)
  {
    const TemporaryFolder folder;
    make_run(folder.path(), 2, false);
    hand_made_state(3).write(folder.path()); // 0, 1, 3: frame 2 missing
    const RunFolder run(folder.path());
    EXPECT_EQ(run.n_states(), 2u);
    EXPECT_FALSE(run.has_trace());
    EXPECT_FALSE(run.find_sample(run.state(0).time).has_value());
    EXPECT_THROW(run.sample_of(run.state(0)), std::runtime_error);
  }

  TEST(RunFolder, NotACoupledRunIsRefusedWithTheFile)
  {
    const TemporaryFolder folder;
    const fs::path        run = folder.path() / "run";

    std::string error = input_error_of([&] { RunFolder{run}; });
    EXPECT_NE(error.find(run.string()), std::string::npos) << error;
    EXPECT_NE(error.find("no such folder"), std::string::npos) << error;

    fs::create_directories(run / "vtu");
    error = input_error_of([&] { RunFolder{run}; });
    EXPECT_NE(error.find("scene.resolved.prm"), std::string::npos) << error;

    std::ofstream(run / "scene.resolved.prm")
      << "subsection coupling\n  set enabled = false\nend\n";
    error = input_error_of([&] { RunFolder{run}; });
    EXPECT_NE(error.find("coupling/enabled"), std::string::npos) << error;

    std::ofstream(run / "scene.resolved.prm")
      << "subsection coupling\n  set enabled = true\nend\n";
    error = input_error_of([&] { RunFolder{run}; });
    EXPECT_NE(error.find((run / "vtu").string()), std::string::npos) << error;
    EXPECT_NE(error.find("no saved states"), std::string::npos) << error;

    // A damaged traces.csv: its file, line and column.
    hand_made_state(0).write(run);
    std::ofstream(run / "traces.csv") << "time [s],oops\n1,2\n";
    error = input_error_of([&] { RunFolder{run}; });
    EXPECT_NE(error.find((run / "traces.csv").string() + ":1:"),
              std::string::npos)
      << error;
  }
} // namespace
