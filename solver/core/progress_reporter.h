// Progress of a long run: one updating line on a terminal, plain periodic
// log lines otherwise.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace solver::core
{
  /**
   * Reports beat, simulated time, wall time and ETA. On a terminal the line
   * is redrawn in place (at most every 0.1 s); otherwise a plain line is
   * written at most every @p log_interval seconds of wall time and at the
   * end. Only the rank that owns the reporter writes.
   */
  class ProgressReporter
  {
  public:
    /// @param[in] stream Not owned (usually stderr).
    ProgressReporter(double     end_time,
                     double     heartbeat_period,
                     std::FILE *stream       = stderr,
                     double     log_interval = 5.0);

    /// A resumed run starts at @p t [s]: the ETA counts from there.
    void
    set_start_time(double t)
    {
      start_time_ = t;
    }

    /// Report that simulated time @p t [s] has been reached.
    void
    update(double t);

    /// Final line with the total wall time.
    void
    finish();

    /// Ends a progress line left open on a terminal, so that a message
    /// written next starts on a line of its own.
    void
    interrupt();

    /// "1 h 02 min", "3.4 s": wall durations for people.
    static std::string
    format_duration(double seconds);

  private:
    using Clock = std::chrono::steady_clock;

    void
    write(double t, bool final);

    double            end_time_;
    double            start_time_ = 0;
    double            heartbeat_period_;
    std::FILE        *stream_;
    double            log_interval_;
    bool              terminal_;
    Clock::time_point start_;
    Clock::time_point last_write_;
    bool              line_open_ = false;
  };
} // namespace solver::core
