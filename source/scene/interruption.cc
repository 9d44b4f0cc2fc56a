#include <spall/scene/interruption.h>

#include <csignal>

namespace spall::scene
{
  namespace
  {
    volatile std::sig_atomic_t signal_received = 0;

    void
    note_signal (const int signal)
    {
      signal_received = signal;
      std::signal (signal, SIG_DFL); // the next one kills
    }
  } // namespace

  InterruptionGuard::InterruptionGuard ()
  {
    signal_received = 0;
    std::signal (SIGTERM, note_signal);
    std::signal (SIGINT, note_signal);
  }

  InterruptionGuard::~InterruptionGuard ()
  {
    std::signal (SIGTERM, SIG_DFL);
    std::signal (SIGINT, SIG_DFL);
  }

  int
  InterruptionGuard::received ()
  {
    return signal_received;
  }
} // namespace spall::scene
