// Signal handlers that only set a flag (async-signal-safe).
#include "app/run/signal_flag.h"

namespace app
{
  namespace
  {
    volatile std::sig_atomic_t received = 0;

    extern "C" void
    remember(const int signal)
    {
      received = signal;
    }
  } // namespace

  SignalFlag::SignalFlag()
  {
    received                = 0;
    struct sigaction action = {};
    action.sa_handler       = remember;
    action.sa_flags         = SA_RESETHAND; // a second signal: the default
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_interrupt_);
    sigaction(SIGTERM, &action, &previous_terminate_);
  }

  SignalFlag::~SignalFlag()
  {
    sigaction(SIGINT, &previous_interrupt_, nullptr);
    sigaction(SIGTERM, &previous_terminate_, nullptr);
  }

  bool
  SignalFlag::raised(const MPI_Comm comm) const
  {
    return dealii::Utilities::MPI::max(received != 0 ? 1 : 0, comm) > 0;
  }

  int
  SignalFlag::signal()
  {
    return received;
  }
} // namespace app
