#include <spall/study/process_pool.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char **environ;

namespace spall::study
{
  ProcessPool::~ProcessPool ()
  {
    for (const auto &[pid, job] : running)
      kill (pid, SIGTERM);
    for (const auto &[pid, job] : running)
      waitpid (pid, nullptr, 0);
  }

  void
  ProcessPool::start (const std::size_t id, const std::vector<std::string> &argv, const std::string &log_file)
  {
    std::vector<char *> c_argv;
    for (const std::string &arg : argv)
      c_argv.push_back (const_cast<char *> (arg.c_str ()));
    c_argv.push_back (nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init (&actions);
    posix_spawn_file_actions_addopen (&actions, STDOUT_FILENO, log_file.c_str (), O_WRONLY | O_CREAT | O_TRUNC,
                                      0644);
    posix_spawn_file_actions_adddup2 (&actions, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addopen (&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    pid_t pid = 0;
    const int error = posix_spawnp (&pid, c_argv[0], &actions, nullptr, c_argv.data (), environ);
    posix_spawn_file_actions_destroy (&actions);
    if (error != 0)
      throw std::runtime_error ("cannot start '" + argv[0] + "': " + std::strerror (error));
    running[pid] = {id, std::chrono::steady_clock::now ()};
  }

  std::optional<std::pair<std::size_t, ProcessOutcome>>
  ProcessPool::wait_any (const std::function<bool ()> &stop)
  {
    if (running.empty ())
      throw std::logic_error ("ProcessPool::wait_any: nothing is running");
    int status = 0;
    pid_t pid = 0;
    while ((pid = waitpid (-1, &status, WNOHANG)) == 0 || (pid < 0 && errno == EINTR))
      {
        if (stop ())
          return std::nullopt;
        std::this_thread::sleep_for (std::chrono::milliseconds (50));
      }
    if (pid < 0)
      throw std::runtime_error (std::string ("waiting for the runs of the study failed: ") + std::strerror (errno));
    const auto found = running.find (pid);
    if (found == running.end ())
      throw std::runtime_error ("waitpid returned process " + std::to_string (pid) + ", which the study did not start");
    ProcessOutcome outcome;
    outcome.wall_seconds =
      std::chrono::duration<double> (std::chrono::steady_clock::now () - found->second.started).count ();
    outcome.exit_status = WIFEXITED (status) ? WEXITSTATUS (status) : 128 + WTERMSIG (status);
    const std::size_t id = found->second.id;
    running.erase (found);
    return std::make_pair (id, outcome);
  }
} // namespace spall::study
