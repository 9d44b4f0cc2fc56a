#include <spall/scene/interruption.h>

#include <csignal>

namespace spall::scene
{
  namespace
  {
    volatile std::sig_atomic_t signal_received = 0;
    void (*previous_term) (int) = SIG_DFL;
    void (*previous_int) (int) = SIG_DFL;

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
    previous_term = std::signal (SIGTERM, note_signal);
    previous_int = std::signal (SIGINT, note_signal);
  }

  InterruptionGuard::~InterruptionGuard ()
  {
    std::signal (SIGTERM, previous_term);
    std::signal (SIGINT, previous_int);
  }

  int
  InterruptionGuard::received ()
  {
    return signal_received;
  }
} // namespace spall::scene
