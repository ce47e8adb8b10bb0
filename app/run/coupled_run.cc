// The 3D-0D run: set-up, end-diastolic inflation, SIS loop, records.
#include "app/run/coupled_run.h"

#include "app/exit_codes.h"
#include "app/outputs/circulation_outputs.h"
#include "app/outputs/wall_outputs.h"
#include "app/run/checkpoint_sink.h"
#include "app/run/frame_sink.h"
#include "app/run/limit_cycle_report.h"
#include "app/run/saved_state_sink.h"
#include "app/run/signal_flag.h"
#include "app/run/trace_sink.h"
#include "app/run/vtu_series_sink.h"
#include "app/scene/scene_loading.h"
#include "solver/core/input_error.h"
#include "solver/core/memory.h"
#include "solver/core/progress_reporter.h"
#include "solver/core/units.h"
#include "solver/io/atomic_file.h"

#include <deal.II/base/mpi.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace app
{
  namespace
  {
    namespace fs = std::filesystem;
    using solver::circulation::CirculationState;
    using solver::mechanics::NewtonDivergence;

    /// Omega_0's record in coupled_report.json.
    nlohmann::ordered_json
    reference_json(const solver::coupling::ReferenceRecovery &recovery)
    {
      nlohmann::ordered_json json;
      json["resting_permissivity"] = recovery.resting_permissivity;
      json["residual_tension_Pa"]  = recovery.residual_tension;
      json["wall_s"]               = recovery.wall_time;
      for (const auto &it : recovery.iterations)
        {
          json["mismatch_mm"].push_back(solver::core::millimetre_per_metre *
                                        it.mismatch);
          json["newton_iterations"].push_back(it.newton_iterations);
        }
      json["imaged_lv_volume_mL"] =
        solver::core::millilitre_per_cubic_metre * recovery.imaged_lv_volume;
      json["reference_lv_volume_mL"] =
        solver::core::millilitre_per_cubic_metre * recovery.reference_lv_volume;
      return json;
    }

    /// @p word as one shell word: as it is if it holds no character a shell
    /// treats specially, else in single quotes.
    std::string
    shell_quoted(const std::string &word)
    {
      if (!word.empty() &&
          word.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopq"
                                 "rstuvwxyz0123456789_./=:,+-@%") ==
            std::string::npos)
        return word;
      std::string quoted = "'";
      for (const char c : word)
        quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      return quoted + "'";
    }

    /// The steps of length @p interval [s] at time step @p dt (at least 1).
    unsigned
    steps_in(const double interval, const double dt)
    {
      return std::max(1u, static_cast<unsigned>(std::lround(interval / dt)));
    }
  } // namespace

  CoupledRun::CoupledRun(solver::core::Scene       &scene,
                         const HeartloopParameters &parameters,
                         const CirculationState    &initial_state,
                         std::string                scene_file,
                         std::vector<std::string>   overrides,
                         fs::path                   out,
                         const bool                 resume)
      : scene_(scene)
      , parameters_(parameters)
      , initial_state_(initial_state)
      , scene_file_(std::move(scene_file))
      , overrides_(std::move(overrides))
      , out_(std::move(out))
      , resume_(resume)
      , comm_(MPI_COMM_WORLD)
      , is_root_(dealii::Utilities::MPI::this_mpi_process(comm_) == 0)
      , checkpoints_(out_, comm_)
  {
    std::ostringstream resolved;
    scene_.print(resolved);
    resolved_scene_ = resolved.str();
  }

  CoupledRun::~CoupledRun() = default;

  void
  CoupledRun::say(const std::string &what) const
  {
    if (is_root_)
      std::cerr << "heartloop: " << what << '\n';
  }

  int
  CoupledRun::bad_input(const solver::core::InputError &error) const
  {
    say("error: " + std::string(scene_.locate(error).what()));
    return app::bad_input;
  }

  int
  CoupledRun::run()
  {
    if (const int code = set_up(); code != success)
      return code;
    loop();
    write_records();
    return finish();
  }

  int
  CoupledRun::set_up()
  {
    // 0. Resuming: the records of the latest checkpoint, checked against
    // the scene before anything is built (a refusal takes no set-up time).
    if (resume_)
      try
        {
          checkpoint_ = checkpoints_.latest();
          record_     = checkpoints_.read_record(*checkpoint_, resolved_scene_);
          say("resuming from " + checkpoint_->string() +
              " at t = " + std::to_string(record_->trace.time.back()) + " s");
        }
      catch (const solver::core::InputError &error)
        {
          return bad_input(error);
        }

    // 1. Meshes, the force model's weights: bad input before output.
    try
      {
        coupled_.emplace(parameters_, comm_);
      }
    catch (const solver::core::InputError &error)
      {
        return bad_input(error);
      }
    if (parameters_.electrophysiology.ionic_model ==
          solver::ep::MonodomainParameters::IonicModel::ttp06 &&
        parameters_.ep_run.prepacing_beats > 0)
      coupled_->set_cell_state(prepaced_cell(parameters_, comm_));
    const auto &mechanics_mesh = coupled_->mechanics_mesh();

    // 1b. Resuming: the mesh of the checkpoint is the scene's.
    if (resume_ &&
        record_->coarse_vertices.size() != mechanics_mesh.n_vertices())
      return bad_input(solver::core::InputError(
        "--resume",
        checkpoint_->string() + " holds " +
          std::to_string(record_->coarse_vertices.size()) +
          " mesh vertices, the scene's mesh has " +
          std::to_string(mechanics_mesh.n_vertices())));

    // 2. The stress-free reference configuration (paper Sec. 2.3); the EP
    // mesh, nested in it, is refined from Omega_0. A resumed run takes it
    // from the checkpoint.
    nlohmann::ordered_json &report = progress_.report;
    const auto &reference = parameters_.coupling.reference_configuration;
    if (record_)
      {
        report = record_->report;
        if (reference.recover)
          coupled_->move_to_reference(record_->coarse_vertices);
      }
    else if (reference.recover)
      {
        say("recovering the stress-free reference configuration (p~ = " +
            std::to_string(reference.lv_pressure) + " / " +
            std::to_string(reference.rv_pressure) + " Pa, T~_a P_0 = " +
            std::to_string(coupled_->residual_tension().first) + " Pa) ...");
        try
          {
            report["reference_configuration"] =
              reference_json(coupled_->recover_reference_configuration());
            const auto        &json = report["reference_configuration"];
            std::ostringstream line;
            line << "Omega_0 in " << json["mismatch_mm"].size()
                 << " iterations (vertex mismatch "
                 << json["mismatch_mm"].back().get<double>() << " mm), LV "
                 << json["imaged_lv_volume_mL"].get<double>() << " -> "
                 << json["reference_lv_volume_mL"].get<double>() << " mL";
            say(line.str());
          }
        catch (const std::exception &failure)
          {
            say("error: " + std::string(failure.what()));
            return run_failure;
          }
      }
    try
      {
        coupled_->refine_and_generate_fibers();
      }
    catch (const solver::core::InputError &error)
      {
        return bad_input(error);
      }
    if (coupled_->calibration())
      report_calibration(*coupled_->calibration(), comm_);

    // 3. The model at the circulation's state, inflated to its volumes; a
    // resumed run takes the checkpoint's state instead (the inflation and
    // the limit-cycle procedure were done before it was written).
    if (record_)
      try
        {
          model_ = &coupled_->start(initial_state_);
          checkpoints_.read_model(*checkpoint_, *model_);
          return success;
        }
      catch (const solver::core::InputError &error)
        {
          return bad_input(error);
        }
    if (const int code = start_model(initial_state_); code != success)
      return code;

    // 3b. The limit cycle by the 3D-0D-3D procedure (Sec. 3.3), then the
    // model again from the emulator's state.
    if (!parameters_.coupling.limit_cycle.emulator)
      return success;
    const solver::coupling::LimitCycleApproach approach =
      approach_limit_cycle(*model_, parameters_, edpvr_, is_root_);
    report["limit_cycle"] = limit_cycle_report(approach);
    if (!approach.failure.empty())
      {
        // What exists: the procedure's report.
        if (is_root_)
          {
            fs::create_directories(out_);
            report["failure"] = approach.failure;
            solver::io::AtomicFile::write(out_ / "coupled_report.json",
                                          report.dump(2) + "\n");
          }
        say("run failed: " + approach.failure + "; coupled_report.json in " +
            out_.string());
        return run_failure;
      }
    say("restarting the 3D-0D model from the emulator's limit cycle");
    return start_model(approach.restart);
  }

  int
  CoupledRun::start_model(const CirculationState &state)
  {
    try
      {
        model_ = &coupled_->start(state);
      }
    catch (const solver::core::InputError &error)
      {
        return bad_input(error);
      }
    const std::array<double, 2> unloaded = model_->volumes_mL();
    try
      {
        const solver::coupling::Inflation inflation  = coupled_->inflate();
        unsigned                          iterations = 0;
        for (const auto &step : inflation.steps)
          iterations += step.newton.iterations;
        for (unsigned k = 0; k < 2; ++k)
          edpvr_[k].insert(edpvr_[k].end(),
                           inflation.edpvr[k].begin(),
                           inflation.edpvr[k].end());
        // The passive EDPVR from the unloaded state (V [mL], p [mmHg]),
        // a point per step.
        nlohmann::ordered_json edpvr;
        for (unsigned k = 0; k < 2; ++k)
          {
            nlohmann::ordered_json points = nlohmann::ordered_json::array();
            points.push_back({unloaded[k], 0.0});
            for (const auto &sample : inflation.edpvr[k])
              points.push_back({sample.volume, sample.pressure});
            edpvr[k == 0 ? "lv_mL_mmHg" : "rv_mL_mmHg"] = points;
          }
        progress_.report["inflation"] = {
          {"steps", inflation.steps.size()},
          {"newton_iterations", iterations},
          {"lv_pressure_mmHg", model_->pressures_mmHg()[0]},
          {"rv_pressure_mmHg", model_->pressures_mmHg()[1]},
          {"edpvr", edpvr}};
      }
    catch (const NewtonDivergence &failure)
      {
        std::ostringstream message;
        message << "the end-diastolic inflation does not reach V_LV = "
                << state[CirculationState::V_LV]
                << " mL, V_RV = " << state[CirculationState::V_RV]
                << " mL from the unloaded geometry (LV " << unloaded[0]
                << " mL, RV " << unloaded[1] << " mL): " << failure.what()
                << "; choose volumes this geometry can hold";
        // Located at the scene line that set V_LV (or --set), or the one
        // that replaced it by the 0D limit cycle's.
        return bad_input(solver::core::InputError(
          parameters_.circulation.start_at_limit_cycle
            ? "circulation/initial state/start at the 0D limit cycle"
            : "circulation/initial state/V_LV",
          message.str()));
      }
    return success;
  }

  void
  CoupledRun::loop()
  {
    const solver::coupling::CouplingParameters &coupling = parameters_.coupling;
    if (is_root_)
      {
        fs::create_directories(out_ / "vtu");
        if (coupling.frames)
          fs::create_directories(out_ / "images");
        solver::io::AtomicFile::write(out_ / "scene.resolved.prm",
                                      resolved_scene_);
      }

    // The set-up's transients freed, their pages back to the system.
    solver::core::log_memory("after the set-up", comm_);
    solver::core::release_free_memory();
    solver::core::log_memory("after the set-up, freed pages returned", comm_);

    // The sinks, in the order they are fed.
    const solver::fibers::FiberField &fibers = coupled_->fibers();
    auto traces = std::make_unique<TraceSink>(*model_, out_);
    auto series = std::make_unique<VtuSeriesSink>(out_, fibers);
    auto states = std::make_unique<SavedStateSink>(out_,
                                                   coupled_->mechanics_mesh(),
                                                   coupled_->ep_mesh(),
                                                   fibers);
    traces_     = traces.get();
    series_     = series.get();
    std::unique_ptr<FrameSink> frames;
    if (coupling.frames)
      frames = std::make_unique<FrameSink>(out_ / "images",
                                           parameters_,
                                           *states,
                                           *traces);
    const double   dt = model_->time_step();
    const unsigned checkpoint_every =
      coupling.checkpoint_interval > 0
        ? steps_in(coupling.checkpoint_interval, dt)
        : 0;
    auto checkpoints = std::make_unique<CheckpointSink>(
      checkpoints_,
      resolved_scene_,
      checkpoint_every,
      coupling.checkpoints_kept,
      coupled_->mechanics_mesh(),
      std::vector<const RunSink *>{traces.get(), series.get()});
    const auto add = [this](const char *name, std::unique_ptr<RunSink> sink) {
      sinks_.push_back({name, std::move(sink)});
    };
    add("traces_and_wall_probe", std::move(traces));
    add("vtu", std::move(series));
    add("saved_states", std::move(states));
    if (frames)
      add("frames", std::move(frames));
    add("checkpoints", std::move(checkpoints));

    RunMoment    now{*model_, progress_};
    const double duration =
      coupling.duration > 0
        ? coupling.duration
        : parameters_.time.n_beats * parameters_.time.heartbeat_period;
    const unsigned n_steps = static_cast<unsigned>(std::lround(duration / dt));
    const unsigned every   = steps_in(coupling.output_interval, dt);
    solver::core::ProgressReporter progress(duration,
                                            parameters_.time.heartbeat_period);
    if (record_)
      {
        for (const auto &timed : sinks_)
          timed.sink->restore(*record_);
        progress_.steps           = record_->steps;
        progress_.frame           = record_->frame;
        progress_.previous_wall_s = record_->wall_s;
        progress_.output_wall_s   = record_->output_wall_s;
        progress_.step            = record_->step;
        progress.set_start_time(model_->time());
      }
    else
      {
        feed(&RunSink::sample, now);
        output_frame(now);
      }

    // The step in progress is finished before a signal stops the run.
    const SignalFlag signals;
    const unsigned   first_step = progress_.step + 1;
    for (unsigned n = first_step; n <= n_steps; ++n)
      {
        try
          {
            const auto step = model_->step();
            progress_.steps.push_back(
              {{"t_s", model_->time()},
               {"newton", step.newton.iterations},
               {"gmres", step.newton.linear_iterations}});
          }
        catch (const std::exception &error)
          {
            failure_ = error.what();
            break;
          }
        progress_.step = n;
        if (n == first_step)
          solver::core::log_memory("after the first step", comm_);
        feed(&RunSink::sample, now);
        if (n % every == 0 || n == n_steps)
          output_frame(now);
        if (is_root_)
          progress.update(model_->time());
        stopped_ = signals.raised(comm_);
        now.last = stopped_ || n == n_steps;
        feed(&RunSink::step_done, now);
        if (stopped_)
          break;
      }
    if (is_root_ && failure_.empty() && !stopped_)
      progress.finish();
    else if (is_root_)
      progress.interrupt();
    if (!failure_.empty())
      output_frame(now); // the last accepted mechanics state, the EP state
    feed(&RunSink::finish, now);
  }

  void
  CoupledRun::feed(void (RunSink::*hook)(RunMoment &), RunMoment &now)
  {
    for (TimedSink &timed : sinks_)
      {
        const auto started = std::chrono::steady_clock::now();
        ((*timed.sink).*hook)(now);
        const double seconds = std::chrono::duration<double>(
                                 std::chrono::steady_clock::now() - started)
                                 .count();
        progress_.output_wall_s += seconds;
        timed.wall_s += seconds;
      }
  }

  void
  CoupledRun::output_frame(RunMoment &now)
  {
    feed(&RunSink::frame, now);
    ++progress_.frame;
    solver::core::log_memory("after an output", comm_);
    solver::core::release_free_memory(); // the output's DataOut patches
  }

  void
  CoupledRun::write_records()
  {
    const std::pair<double, double> activation =
      total_activation_time(model_->electrophysiology());
    const std::vector<std::size_t> peaks =
      dealii::Utilities::MPI::all_gather(comm_,
                                         solver::core::peak_resident_bytes());
    if (!is_root_)
      return;
    const auto                                 &trace    = traces_->trace();
    const auto                                 &series   = series_->series();
    const solver::coupling::CouplingParameters &coupling = parameters_.coupling;
    solver::core::TimeParameters                time     = parameters_.time;
    time.time_step                                       = model_->time_step();

    nlohmann::ordered_json biomarkers =
      biomarkers_json(trace, time, scene_file_);
    biomarkers["tissue"] = wall_biomarkers_json(trace,
                                                traces_->wall(),
                                                time.n_steps_per_beat(),
                                                activation);
    solver::io::AtomicFile::write(out_ / "biomarkers.json",
                                  biomarkers.dump(2) + "\n");
    // The output frame closest to end systole, for report.md.
    std::string end_systole_frame;
    if (coupling.frames && !series.empty())
      {
        const double end_systole =
          biomarkers["tissue"]["end_systole_s"].get<double>();
        std::size_t closest = 0;
        for (std::size_t k = 0; k < series.size(); ++k)
          if (std::abs(series[k].first - end_systole) <
              std::abs(series[closest].first - end_systole))
            closest = k;
        char tag[16];
        std::snprintf(tag, sizeof tag, "%04zu", closest);
        end_systole_frame = tag;
      }
    write_report(biomarkers, out_, end_systole_frame);
    if (parameters_.plots.enabled && trace.size() > 1)
      {
        HeartloopParameters plotted = parameters_;
        plotted.time                = time;
        write_plots(trace, plotted, out_ / "plots");
      }

    nlohmann::ordered_json &report = progress_.report;
    const auto             &split  = model_->time_split();
    report["dofs"] = {{"mechanics", model_->mechanics().dof_handler().n_dofs()},
                      {"ep",
                       model_->electrophysiology().dof_handler().n_dofs()}};
    report["ranks"]       = dealii::Utilities::MPI::n_mpi_processes(comm_);
    report["time_step_s"] = time.time_step;
    report["substeps"]    = coupling.substeps;
    report["wall_time_s"] = {{"total", progress_.wall_s()},
                             {"electrophysiology", split.electrophysiology},
                             {"of_which_deformation_recovery",
                              model_->deformation_recovery_time()},
                             {"activation", split.activation},
                             {"mechanics", split.mechanics},
                             {"circulation", split.circulation},
                             {"output", progress_.output_wall_s}};
    // Of the outputs, per sink: this process's part only (from its resume).
    nlohmann::ordered_json by_sink;
    for (const TimedSink &timed : sinks_)
      by_sink[timed.name] = timed.wall_s;
    report["wall_time_s"]["output_by_sink_since_start"] = by_sink;
    report["peak_resident_GB_per_rank"] = nlohmann::ordered_json::array();
    for (const std::size_t bytes : peaks)
      report["peak_resident_GB_per_rank"].push_back(bytes / 1e9);
    if (record_)
      report["resumed_from"] = checkpoint_->string();
    report["steps"]   = progress_.steps;
    report["failure"] = failure_;
    solver::io::AtomicFile::write(out_ / "coupled_report.json",
                                  report.dump(2) + "\n");
  }

  int
  CoupledRun::finish()
  {
    // mpirun aborts the job when the first rank exits with a non-zero code:
    // no rank leaves before rank 0's records are complete.
    MPI_Barrier(comm_);
    if (!failure_.empty())
      {
        say("run failed: " + failure_ + "; outputs so far in " + out_.string());
        return run_failure;
      }
    if (stopped_)
      {
        char when[64];
        std::snprintf(when, sizeof when, "%.4g", model_->time());
        // The command as it can be pasted: same ranks, same --set.
        const unsigned n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm_);
        std::string    resume =
          n_ranks > 1
               ? "mpirun -np " + std::to_string(n_ranks) + " heartloop run "
               : "heartloop run ";
        resume += shell_quoted(scene_file_);
        for (const auto &assignment : overrides_)
          resume += " --set " + shell_quoted(assignment);
        resume += " --resume " + shell_quoted(out_.string());
        say(std::string("interrupted (signal ") +
            std::to_string(SignalFlag::signal()) + ") at t = " + when +
            " s; checkpoint and outputs so far in " + out_.string() +
            "; continue with: " + resume);
        return interrupted;
      }
    if (is_root_)
      std::cout << fs::absolute(out_).lexically_normal().string() << '\n';
    return success;
  }

  int
  run_coupled(solver::core::Scene            &scene,
              const HeartloopParameters      &parameters,
              const CirculationState         &initial_state,
              const std::string              &scene_file,
              const std::vector<std::string> &overrides,
              const fs::path                 &out,
              const bool                      resume)
  {
    return CoupledRun(scene,
                      parameters,
                      initial_state,
                      scene_file,
                      overrides,
                      out,
                      resume)
      .run();
  }
} // namespace app
