#include "coordinator/local_fleet.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include "coordinator/child_process.h"
#include "core/error.h"
#include "transport/dds_configuration.h"

namespace mcsp {
namespace {

using Clock = std::chrono::steady_clock;

// The fleet's log folder (LocalFleetOptions::log_dir), or nothing when there is none.
class FleetLogs {
 public:
  explicit FleetLogs(const std::string& dir) : dir_(dir) {
    if (dir_.empty()) return;
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    index_.open(dir_ + "/fleet.txt", std::ios::trunc);
    if (ec || !index_) {
      throw InputError("mcsp-plan: --log-dir " + dir_ + ": cannot write there" +
                       (ec ? ": " + ec.message() : std::string()));
    }
  }
  // How to start the child with this id: its output into its log file.
  SpawnOptions For(const std::string& id, bool stderr_only = false) const {
    SpawnOptions o;
    if (!dir_.empty()) {
      o.output_file = dir_ + "/" + id + ".log";
      o.stderr_only = stderr_only;
    }
    return o;
  }
  void Started(const std::string& role, const std::string& id, pid_t pid) {
    if (dir_.empty()) return;
    index_ << role << ' ' << id << " pid " << pid << " log " << dir_ << '/' << id << ".log"
           << std::endl;
  }
  void Ended(const std::string& id, pid_t pid, int code) {
    if (dir_.empty()) return;
    index_ << id << " pid " << pid << " ended with status " << code << std::endl;
  }

 private:
  std::string dir_;
  std::ofstream index_;
};

}  // namespace

int RunLocalFleet(const LocalFleetOptions& o, const std::atomic<bool>* stop) {
  for (const char* exe : {"mcsp-coordinator", "mcsp-agent", "mcsp-solver"}) {
    const std::string path = o.bin_dir + "/" + exe;
    if (access(path.c_str(), X_OK) != 0)
      throw InputError("mcsp-plan: " + path + " not found; build the fleet's programs");
  }
  // Every child's configuration is checked before the first one starts.
  const std::string agent_uri = ChildConfiguration(o, "agent");
  const std::string solver_uri = ChildConfiguration(o, "solver");
  const std::string coordinator_uri = ChildConfiguration(o, "coordinator");
  const std::vector<std::string> dds = {"--domain",    std::to_string(o.domain), "--tag", o.tag,
                                        "--log-level", ToString(o.log_level)};
  FleetLogs logs(o.log_dir);
  std::map<pid_t, std::string> children;  // pid -> what it is (its worker id)
  auto worker_args = [&](std::vector<std::string> a) {
    a.insert(a.end(), dds.begin(), dds.end());
    if (o.verbose_workers) a.push_back("--verbose");
    return a;
  };
  std::string worker_ids;  // the coordinator uses these and no stranger on the tag
  auto add_id = [&](const std::string& id) {
    worker_ids += (worker_ids.empty() ? "" : ",") + id;
    return id;
  };
  try {
    // The children inherit the environment: each gets its role's configuration.
    setenv("CYCLONEDDS_URI", agent_uri.c_str(), 1);
    for (const std::string& robot : o.agent_robots) {
      const std::string id = add_id("agent-" + robot);
      const pid_t pid = SpawnChild(o.bin_dir + "/mcsp-agent",
                                   worker_args({"--robot", robot, "--id", id}), logs.For(id));
      children[pid] = id;
      logs.Started("agent", id, pid);
    }
    setenv("CYCLONEDDS_URI", solver_uri.c_str(), 1);
    for (int i = 0; i < o.workers; ++i) {
      const std::string id = add_id("solver-" + std::to_string(i + 1));
      const pid_t pid =
          SpawnChild(o.bin_dir + "/mcsp-solver", worker_args({"--id", id}), logs.For(id));
      children[pid] = id;
      logs.Started("solver", id, pid);
    }
  } catch (...) {
    for (auto& [pid, what] : children) kill(pid, SIGKILL);
    for (auto& [pid, what] : children) waitpid(pid, nullptr, 0);
    throw;
  }
  std::vector<std::string> ca = o.coordinator_args;
  ca.insert(ca.end(), dds.begin(), dds.end());
  ca.push_back("--expect-workers");
  ca.push_back(std::to_string(o.agent_robots.size() + static_cast<size_t>(o.workers)));
  ca.push_back("--accept-workers");
  ca.push_back(worker_ids);
  setenv("CYCLONEDDS_URI", coordinator_uri.c_str(), 1);
  const pid_t coordinator =
      SpawnChild(o.bin_dir + "/mcsp-coordinator", ca, logs.For("coordinator", true));
  children[coordinator] = "coordinator";
  logs.Started("coordinator", "coordinator", coordinator);

  int rc = 1;
  bool stopping = false;
  for (;;) {
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done > 0) {
      const std::string what = children[done];
      children.erase(done);
      logs.Ended(what, done, ExitCodeOf(status));
      if (done == coordinator) {
        rc = ExitCodeOf(status);
        break;
      }
      if (!stopping)
        std::fprintf(stderr, "mcsp-plan: %s (pid %d) ended with status %d\n", what.c_str(),
                     static_cast<int>(done), ExitCodeOf(status));
      continue;
    }
    if (stop->load() && !stopping) {
      stopping = true;
      for (auto& [pid, what] : children) kill(pid, SIGTERM);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // The coordinator is done: stop the workers, politely first.
  for (auto& [pid, what] : children) kill(pid, SIGTERM);
  const Clock::time_point t0 = Clock::now();
  while (!children.empty()) {
    int status = 0;
    const pid_t done = waitpid(-1, &status, WNOHANG);
    if (done > 0) {
      logs.Ended(children[done], done, ExitCodeOf(status));
      children.erase(done);
      continue;
    }
    if (std::chrono::duration<double>(Clock::now() - t0).count() > o.stop_grace_s) {
      for (auto& [pid, what] : children) {
        std::fprintf(stderr, "mcsp-plan: %s (pid %d) did not stop; killing it\n", what.c_str(),
                     static_cast<int>(pid));
        kill(pid, SIGKILL);
        waitpid(pid, nullptr, 0);
      }
      children.clear();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return rc;
}

std::string ChildConfiguration(const LocalFleetOptions& o, const std::string& role) {
  std::string uri = o.profile_uri;
  if (!o.security_dir.empty()) {
    const std::string fragment = o.security_dir + "/" + role + "/security.xml";
    if (access(fragment.c_str(), R_OK) != 0) {
      throw InputError("mcsp-plan: --security " + o.security_dir + ": no readable " + fragment +
                       " (make the identities with deploy/security/make-security.sh " +
                       o.security_dir + ")");
    }
    uri += (uri.empty() ? "" : ",") + std::string("file://") + fragment;
  }
  if (const transport::ConfigurationCheck check = transport::CheckDdsConfiguration(uri);
      !check.accepted())
    throw InputError("mcsp-plan: " + check.message);
  return uri;
}

std::string ExecutableDir() {
  char buf[PATH_MAX] = {0};
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  std::string p = n > 0 ? std::string(buf, static_cast<size_t>(n)) : std::string(".");
  const size_t slash = p.rfind('/');
  return slash == std::string::npos ? "." : p.substr(0, slash);
}

}  // namespace mcsp
