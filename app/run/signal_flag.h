// SIGINT and SIGTERM as a request to stop after the current step.
#pragma once

#include <deal.II/base/mpi.h>

#include <csignal>

namespace app
{
  /**
   * While it exists, SIGINT and SIGTERM set a flag instead of ending the
   * process; a second signal of either kind ends it as usual. The time loop
   * asks raised() after every step, so that all ranks stop at the same step.
   */
  class SignalFlag
  {
  public:
    SignalFlag();
    ~SignalFlag();

    SignalFlag(const SignalFlag &) = delete;
    SignalFlag &
    operator=(const SignalFlag &) = delete;

    /// Whether any rank got a signal. Collective.
    bool
    raised(MPI_Comm comm) const;

    /// The signal received (0: none), on this rank.
    static int
    signal();

  private:
    struct sigaction previous_interrupt_, previous_terminate_;
  };
} // namespace app
