// Time loop of the all-0D circulation.
#include "solver/circulation/circulation_simulation.h"

#include "solver/core/input_error.h"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace solver::circulation
{
  namespace
  {
    /// Why component i of c is unphysical, or nullptr. Volumes are in mL and
    /// flows in mL/s: 1e7 of either is far beyond any circulation.
    const char *
    diverged(const CirculationState &c, const unsigned i)
    {
      if (!std::isfinite(c[i]))
        return "is not finite";
      if (std::abs(c[i]) > 1e7)
        return "exceeds 1e7 in magnitude";
      if (CirculationState::unit(i) == std::string("mL") && c[i] < 0)
        return "is a negative volume";
      return nullptr;
    }
  } // namespace

  std::vector<double>
  CirculationTrace::component(const unsigned    i,
                              const std::size_t begin,
                              const std::size_t end) const
  {
    std::vector<double> values;
    values.reserve(end - begin);
    for (std::size_t k = begin; k < end; ++k)
      values.push_back(states[k][i]);
    return values;
  }

  namespace
  {
    /// The shortest decimal form that reads back as the same double.
    std::string
    exact(const double value)
    {
      char buffer[32];
      const auto [end, error] =
        std::to_chars(buffer, buffer + sizeof buffer, value);
      return std::string(buffer, error == std::errc() ? end : buffer);
    }

    const char *const derived_columns[] = {"p_LA [mmHg]",
                                           "p_LV [mmHg]",
                                           "p_RA [mmHg]",
                                           "p_RV [mmHg]",
                                           "Q_MV [mL/s]",
                                           "Q_AV [mL/s]",
                                           "Q_TV [mL/s]",
                                           "Q_PV [mL/s]"};

    std::vector<std::string>
    csv_columns()
    {
      std::vector<std::string> columns{"time [s]"};
      for (unsigned i = 0; i < CirculationState::n_components; ++i)
        columns.push_back(std::string(CirculationState::name(i)) + " [" +
                          std::string(CirculationState::unit(i)) + "]");
      columns.insert(columns.end(),
                     std::begin(derived_columns),
                     std::end(derived_columns));
      return columns;
    }
  } // namespace

  void
  CirculationTrace::write_csv(std::ostream &out, const unsigned interval) const
  {
    const std::vector<std::string> columns = csv_columns();
    for (std::size_t c = 0; c < columns.size(); ++c)
      out << (c ? "," : "") << columns[c];
    out << '\n';
    for (std::size_t k = 0; k < size(); k += interval)
      {
        out << exact(time[k]);
        for (const double value : states[k].values)
          out << ',' << exact(value);
        const ChamberPressures &p = pressures[k];
        const ValveFlows       &q = flows[k];
        for (const double value :
             {p.p_LA, p.p_LV, p.p_RA, p.p_RV, q.Q_MV, q.Q_AV, q.Q_TV, q.Q_PV})
          out << ',' << exact(value);
        out << '\n';
      }
  }

  CirculationTrace
  CirculationTrace::read_csv(std::istream &in, const std::string &file)
  {
    const std::vector<std::string> columns = csv_columns();
    std::string                    header;
    std::getline(in, header);
    std::string expected;
    for (std::size_t c = 0; c < columns.size(); ++c)
      expected += (c ? "," : "") + columns[c];
    if (header != expected)
      throw core::InputError(file,
                             1,
                             "header",
                             "not a heartloop trace (expected the columns " +
                               expected + ")");
    CirculationTrace trace;
    std::string      line;
    for (unsigned number = 2; std::getline(in, line); ++number)
      {
        std::vector<double> row;
        const char         *begin = line.data();
        const char         *end   = line.data() + line.size();
        while (row.size() < columns.size())
          {
            double value             = 0;
            const auto [next, error] = std::from_chars(begin, end, value);
            const bool last          = row.size() + 1 == columns.size();
            if (error != std::errc() ||
                (last ? next != end : next == end || *next != ','))
              throw core::InputError(file,
                                     number,
                                     columns[row.size()],
                                     "not a number, or a wrong column count");
            row.push_back(value);
            begin = next + 1;
          }
        trace.time.push_back(row[0]);
        CirculationState state;
        for (unsigned i = 0; i < CirculationState::n_components; ++i)
          state[i] = row[1 + i];
        trace.states.push_back(state);
        const double *rest = row.data() + 1 + CirculationState::n_components;
        trace.pressures.push_back({rest[0], rest[1], rest[2], rest[3]});
        trace.flows.push_back({rest[4], rest[5], rest[6], rest[7]});
      }
    return trace;
  }

  CirculationSimulation::CirculationSimulation(
    const CirculationParameters &parameters,
    const core::TimeParameters  &time)
      : time_(time)
      , left_ventricle_(parameters.left_ventricle, time.heartbeat_period)
      , right_ventricle_(parameters.right_ventricle, time.heartbeat_period)
      , circulation_(parameters,
                     time.heartbeat_period,
                     left_ventricle_,
                     right_ventricle_)
  {
  }

  CirculationTrace
  CirculationSimulation::run(
    const CirculationState                 &initial,
    const std::function<void(double time)> &on_step) const
  {
    const unsigned    n_steps_per_beat = time_.n_steps_per_beat();
    const std::size_t n_steps = std::size_t(n_steps_per_beat) * time_.n_beats;
    // The step that divides the period exactly, free of rounding drift.
    const double dt = time_.heartbeat_period / n_steps_per_beat;

    CirculationTrace trace;
    for (auto *samples : {&trace.time, &trace.blood_volume})
      samples->reserve(n_steps + 1);
    trace.states.reserve(n_steps + 1);
    trace.pressures.reserve(n_steps + 1);
    trace.flows.reserve(n_steps + 1);

    const auto record = [&](const double t, const CirculationState &c) {
      const ChamberPressures p = circulation_.chamber_pressures(t, c);
      trace.time.push_back(t);
      trace.states.push_back(c);
      trace.pressures.push_back(p);
      trace.flows.push_back(circulation_.valve_flows(p, c));
      trace.blood_volume.push_back(circulation_.total_blood_volume(c));
    };

    CirculationState c = initial;
    record(0, c);
    for (std::size_t step = 0; step < n_steps; ++step)
      {
        const double t = step * dt;
        circulation_.advance(t, dt, c);
        const double t_new = (step + 1) * dt;
        for (unsigned i = 0; i < CirculationState::n_components; ++i)
          {
            const char *problem = diverged(c, i);
            if (problem == nullptr)
              continue;
            std::ostringstream message;
            message << "circulation diverged: " << CirculationState::name(i)
                    << ' ' << problem << " at t = " << t_new << " s (beat "
                    << 1 + step / n_steps_per_beat << ", step " << step + 1
                    << "); try a smaller time/time step";
            trace.failure = message.str();
            return trace;
          }
        record(t_new, c);
        if (on_step)
          on_step(t_new);
      }
    return trace;
  }
} // namespace solver::circulation
