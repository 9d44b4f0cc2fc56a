#pragma once

#include <stdexcept>
#include <string>

namespace spall::base
{
  /**
   * A mistake in the user's input (scene file, command line, referenced file). The
   * message is meant for the user: it names the file, the entry and what is allowed.
   * The program prints it without a stack trace and exits with status 2.
   */
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * A run that went numerically wrong (energy growth, NaN). The message names the
   * step, the time and the knob to turn. The program exits with status 3.
   */
  class UnstableRun : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /** Throws InputError(message) unless @p condition holds. */
  inline void
  check_input (const bool condition, const std::string &message)
  {
    if (!condition)
      throw InputError (message);
  }
} // namespace spall::base
