#include "deltaplc/plot/python.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

extern char** environ;

namespace deltaplc::plot {

std::string python_interpreter() {
  const char* env = std::getenv("DELTAPLC_PYTHON");
  return env && *env ? env : DELTAPLC_DEFAULT_PYTHON;
}

std::string tools_script(const std::string& relative) { return std::string(DELTAPLC_TOOLS_DIR) + "/" + relative; }

std::string run_python(const std::string& script, const std::vector<std::string>& args, std::string* out) {
  const std::string py = python_interpreter();
  if (access(py.c_str(), X_OK) != 0)
    return "no Python interpreter at " + py + " (run `make deps`, or set DELTAPLC_PYTHON)";
  std::vector<std::string> all{py, script};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  int fd[2] = {-1, -1};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (out) {
    if (pipe(fd) != 0) return std::string("pipe: ") + std::strerror(errno);
    posix_spawn_file_actions_adddup2(&fa, fd[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&fa, fd[0]);
    posix_spawn_file_actions_addclose(&fa, fd[1]);
  } else {
    posix_spawn_file_actions_adddup2(&fa, STDERR_FILENO, STDOUT_FILENO);  // keep our stdout clean (JSON)
  }
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, py.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (out) close(fd[1]);
  if (rc != 0) {
    if (out) close(fd[0]);
    return "cannot start " + py + ": " + std::strerror(rc);
  }
  if (out) {
    char buf[4096];
    ssize_t n;
    while ((n = read(fd[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR))
      if (n > 0) out->append(buf, std::size_t(n));
    close(fd[0]);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return std::string("waitpid: ") + std::strerror(errno);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  return script + " failed (" +
         (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                            : "signal " + std::to_string(WTERMSIG(status))) +
         ")";
}

std::string run_plot(const std::vector<std::string>& args) { return run_python(DELTAPLC_PLOT_SCRIPT, args); }

}  // namespace deltaplc::plot
