// What the multi-process tests share: child processes that are always reaped (SIGKILL on
// destruction, PR_SET_PDEATHSIG if the test itself dies), a unique Discovery/Tag per test, the
// loopback profile, and exact comparison of plans.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <chrono>
#include <functional>
#include <string>
#include <vector>

#include "core/plan.h"
#include "core/scenario.h"

namespace mcsp::testing {

std::string BinDir();  // build/bin
std::string SourceDir();
std::string ScenarioPath(const std::string& name);  // scenarios/NAME
// A tag no other test or run uses; it names the test.
std::string UniqueTag(const std::string& test);
// Points CYCLONEDDS_URI at deploy/cyclonedds/loopback.xml for this process and its children.
void UseLoopbackProfile();
std::string MakeTempDir();
std::string ReadFile(const std::string& path);

class Child {
 public:
  Child() = default;
  Child(const std::string& exe, const std::vector<std::string>& args, const std::string& log);
  ~Child();
  Child(Child&& o) noexcept;
  Child& operator=(Child&& o) noexcept;
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  void Signal(int sig);
  // The exit status (128 + signal if killed), or -1 if it has not ended within timeout_s.
  int Wait(double timeout_s);
  const std::string& log() const { return log_; }
  std::string Output() const { return ReadFile(log_); }

 private:
  pid_t pid_ = -1;
  int status_ = -1;
  std::string log_;
};

// Polls until pred() or the timeout; returns pred().
bool WaitFor(const std::function<bool()>& pred, double timeout_s);

// PIDs of live processes whose command line contains `needle`.
std::vector<pid_t> ProcessesWith(const std::string& needle);

// Plans in one process (the reference every fleet plan must equal).
Plan PlanInProcess(const Scenario& scenario);
// Empty if the two plans have the same stances, steps and configurations bit for bit.
std::string PlanDifference(const Plan& a, const Plan& b);

}  // namespace mcsp::testing
