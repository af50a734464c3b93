#include "coordinator/child_process.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include "core/error.h"

namespace mcsp {

pid_t SpawnChild(const std::string& exe, const std::vector<std::string>& args,
                 const SpawnOptions& options) {
  // Built before fork: the child may only make async-signal-safe calls.
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(exe.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const char* output = options.output_file.empty() ? nullptr : options.output_file.c_str();
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw InputError("cannot start " + exe + ": fork failed");
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, options.death_signal);
    if (getppid() != parent) _exit(1);  // the parent is already gone
    if (output != nullptr) {
      const int fd = open(output, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
      if (fd >= 0) {
        if (!options.stderr_only) dup2(fd, STDOUT_FILENO);
        dup2(fd, STDERR_FILENO);
      }
    } else if (options.stdout_to_stderr) {
      dup2(STDERR_FILENO, STDOUT_FILENO);
    }
    execv(exe.c_str(), argv.data());
    static const char kCannotRun[] = "cannot run the program (execv failed)\n";
    (void)!write(STDERR_FILENO, kCannotRun, sizeof(kCannotRun) - 1);
    _exit(127);
  }
  return pid;
}

int ExitCodeOf(int wait_status) {
  if (WIFEXITED(wait_status)) return WEXITSTATUS(wait_status);
  if (WIFSIGNALED(wait_status)) return 128 + WTERMSIG(wait_status);
  return 1;
}

}  // namespace mcsp
