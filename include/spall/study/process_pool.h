#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace spall::study
{
  /** How one child process ended. */
  struct ProcessOutcome
  {
    /** Its exit status; 128 + N if killed by signal N. */
    int exit_status = 0;
    double wall_seconds = 0.;
  };

  /**
   * The runs of a study as child processes, several at once: each gets its command line
   * and a log file for its standard output and error. What is still running when the
   * pool goes (the study failed) is terminated.
   */
  class ProcessPool
  {
  public:
    ProcessPool () = default;
    ProcessPool (const ProcessPool &) = delete;
    ProcessPool &operator= (const ProcessPool &) = delete;
    ~ProcessPool ();

    /** Starts @p argv (argv[0] looked up in PATH) as job @p id; throws std::runtime_error if it cannot. */
    void start (std::size_t id, const std::vector<std::string> &argv, const std::string &log_file);

    /**
     * Waits for one running job to end: its id and outcome; nothing if @p stop says
     * so first (polled 20 times a second: a signal to the study).
     */
    std::optional<std::pair<std::size_t, ProcessOutcome>> wait_any (const std::function<bool ()> &stop);

    std::size_t n_running () const { return running.size (); }

  private:
    struct Job
    {
      std::size_t id;
      std::chrono::steady_clock::time_point started;
    };
    std::map<pid_t, Job> running;
  };
} // namespace spall::study
