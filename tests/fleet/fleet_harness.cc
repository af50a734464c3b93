#include "tests/fleet/fleet_harness.h"

#include <dirent.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/child_process.h"
#include "coordinator/in_process_evaluator.h"

namespace mcsp::testing {

std::string BinDir() { return std::string(MCSP_BINARY_DIR) + "/bin"; }
std::string SourceDir() { return MCSP_SOURCE_DIR; }
std::string ScenarioPath(const std::string& name) { return SourceDir() + "/scenarios/" + name; }

std::string UniqueTag(const std::string& test) {
  // Within the tag rule (transport::CheckTag): a parameterised test's name holds '/', and
  // the name is cut so that the unique tail always fits.
  std::string name = test.substr(0, 80);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '-';
  }
  return "test-" + name + "-" + std::to_string(getpid()) + "-" +
         std::to_string(std::chrono::steady_clock::now().time_since_epoch().count() % 1000000);
}

void UseLoopbackProfile() {
  setenv("CYCLONEDDS_URI", ("file://" + SourceDir() + "/deploy/cyclonedds/loopback.xml").c_str(),
         1);
}

std::string MakeTempDir() {
  char tmpl[] = "/tmp/mcsp-fleet-test-XXXXXX";
  const char* d = mkdtemp(tmpl);
  return d ? d : "/tmp";
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Child::Child(const std::string& exe, const std::vector<std::string>& args, const std::string& log)
    : log_(log) {
  SpawnOptions o;
  o.death_signal = SIGKILL;  // a test that dies leaves nothing running
  o.output_file = log;
  pid_ = SpawnChild(exe, args, o);
}

Child::~Child() {
  if (pid_ > 0 && status_ < 0) {
    kill(pid_, SIGCONT);
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

Child::Child(Child&& o) noexcept : pid_(o.pid_), status_(o.status_), log_(std::move(o.log_)) {
  o.pid_ = -1;
}

Child& Child::operator=(Child&& o) noexcept {
  std::swap(pid_, o.pid_);
  std::swap(status_, o.status_);
  std::swap(log_, o.log_);
  return *this;
}

bool Child::running() { return pid_ > 0 && Wait(0) < 0; }

void Child::Signal(int sig) {
  if (pid_ > 0 && status_ < 0) kill(pid_, sig);
}

int Child::Wait(double timeout_s) {
  if (pid_ <= 0) return -1;
  if (status_ >= 0) return status_;
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    int st = 0;
    if (waitpid(pid_, &st, WNOHANG) == pid_) {
      status_ = ExitCodeOf(st);
      return status_;
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >= timeout_s)
      return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

bool WaitFor(const std::function<bool()>& pred, double timeout_s) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!pred()) {
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > timeout_s)
      return pred();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

std::vector<pid_t> ProcessesWith(const std::string& needle) {
  std::vector<pid_t> out;
  DIR* d = opendir("/proc");
  if (!d) return out;
  while (dirent* e = readdir(d)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0 || pid == getpid()) continue;
    std::string cmd = ReadFile("/proc/" + std::string(e->d_name) + "/cmdline");
    for (char& c : cmd)
      if (c == '\0') c = ' ';
    // A zombie has an empty command line: it is gone, only not yet reaped.
    if (cmd.find(needle) != std::string::npos) out.push_back(pid);
  }
  closedir(d);
  return out;
}

Plan PlanInProcess(const Scenario& sc) {
  const SolverOptions options = SolverOptionsFor(sc.options);
  InProcessEvaluator evaluator(sc.system, options);
  BestFirstStancePlanner planner(sc, &evaluator, options);
  PlannerRunOptions run;
  run.time_limit_s = 600;
  return planner.Run(run);
}

namespace {
std::string StanceDifference(const Stance& a, const Stance& b) {
  if (a.size() != b.size()) return "stance sizes differ";
  for (size_t i = 0; i < a.size(); ++i) {
    const Contact& x = a.contacts()[i];
    const Contact& y = b.contacts()[i];
    if (x.pair != y.pair || x.placement.x != y.placement.x || x.placement.y != y.placement.y ||
        x.placement.theta != y.placement.theta)
      return "contact " + std::to_string(i) + " differs";
  }
  return {};
}
}  // namespace

std::string PlanDifference(const Plan& a, const Plan& b) {
  if (a.status != b.status)
    return std::string("status ") + ToString(a.status) + " vs " + ToString(b.status);
  if (a.steps.size() != b.steps.size())
    return "steps " + std::to_string(a.steps.size()) + " vs " + std::to_string(b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    const PlanStep& x = a.steps[i];
    const PlanStep& y = b.steps[i];
    const std::string where = "step " + std::to_string(i) + ": ";
    if (x.change != y.change) return where + "change '" + x.change + "' vs '" + y.change + "'";
    for (auto [s, t] : {std::pair{&x.stance, &y.stance}, std::pair{&x.geometry, &y.geometry},
                        std::pair{&x.force_stance, &y.force_stance}}) {
      const std::string d = StanceDifference(*s, *t);
      if (!d.empty()) return where + d;
    }
    if (x.q.size() != y.q.size()) return where + "robot counts differ";
    for (size_t r = 0; r < x.q.size(); ++r) {
      if (x.q[r].size() != y.q[r].size()) return where + "configuration sizes differ";
      for (Eigen::Index k = 0; k < x.q[r].size(); ++k)
        if (x.q[r][k] != y.q[r][k])
          return where + "robot " + std::to_string(r) + " coordinate " + std::to_string(k) +
                 " differs";
    }
  }
  return {};
}

}  // namespace mcsp::testing
