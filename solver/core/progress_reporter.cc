// Progress line with ETA.
#include "solver/core/progress_reporter.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace solver::core
{
  ProgressReporter::ProgressReporter(const double end_time,
                                     const double heartbeat_period,
                                     std::FILE   *stream,
                                     const double log_interval)
      : end_time_(end_time)
      , heartbeat_period_(heartbeat_period)
      , stream_(stream)
      , log_interval_(log_interval)
      , terminal_(isatty(fileno(stream)) != 0)
      , start_(Clock::now())
      , last_write_(start_)
  {
  }

  void
  ProgressReporter::update(const double t)
  {
    const double since_last =
      std::chrono::duration<double>(Clock::now() - last_write_).count();
    if (since_last >= (terminal_ ? 0.1 : log_interval_))
      write(t, false);
  }

  void
  ProgressReporter::finish()
  {
    write(end_time_, true);
  }

  void
  ProgressReporter::interrupt()
  {
    if (line_open_)
      std::fputc('\n', stream_);
    line_open_ = false;
  }

  std::string
  ProgressReporter::format_duration(const double seconds)
  {
    char text[32];
    if (seconds < 60)
      std::snprintf(text, sizeof text, "%.1f s", seconds);
    else if (seconds < 3600)
      std::snprintf(text,
                    sizeof text,
                    "%d min %02d s",
                    static_cast<int>(seconds) / 60,
                    static_cast<int>(seconds) % 60);
    else
      std::snprintf(text,
                    sizeof text,
                    "%d h %02d min",
                    static_cast<int>(seconds) / 3600,
                    (static_cast<int>(seconds) % 3600) / 60);
    return text;
  }

  void
  ProgressReporter::write(const double t, const bool final)
  {
    last_write_ = Clock::now();
    const double wall =
      std::chrono::duration<double>(last_write_ - start_).count();
    const double fraction = std::clamp(t / end_time_, 0.0, 1.0);
    // A run shorter than a beat is still in beat 1 of 1.
    const unsigned n_beats = std::max(1u,
                                      static_cast<unsigned>(std::ceil(
                                        end_time_ / heartbeat_period_ - 1e-9)));
    const unsigned beat =
      std::min(n_beats,
               1 + static_cast<unsigned>(std::floor(t / heartbeat_period_)));
    const double      done = t - start_time_, left = end_time_ - t;
    const std::string eta =
      final      ? "done"
      : done > 0 ? "ETA " + format_duration(wall * std::max(0.0, left) / done)
                 : "ETA --";
    std::fprintf(stream_,
                 "%sbeat %u/%u  t = %.3f s  %3.0f%%  wall %s  %s%s",
                 terminal_ ? "\r\033[K" : "",
                 beat,
                 n_beats,
                 t,
                 100 * fraction,
                 format_duration(wall).c_str(),
                 eta.c_str(),
                 terminal_ && !final ? "" : "\n");
    line_open_ = terminal_ && !final;
    std::fflush(stream_);
  }
} // namespace solver::core
