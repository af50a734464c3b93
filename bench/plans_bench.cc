// mcsp-bench-plans [SCENARIO...] [--in-process | --workers N] [--planner continuous|discrete]
//                  [--time-limit S] [--json-dir DIR] [--markdown]:
// plans each scenario (by default the paper's five) and prints one row per scenario beside the
// paper's Table I figures (N robots, dim C, steps, tree size, time) and the ratio of times. By
// default each plan runs through the DDS fleet: mcsp-plan --workers N, from this program's
// folder, its statistics read from the file it writes (--stats), found or not.
// --simulate-workers 1,2,4,... [--latency-ms L] predicts instead: the search in this process
// through the fleet's scheduler on a virtual clock (coordinator/simulated_fleet.h), each
// distinct query solved once here; one row per worker count with the predicted wall time, the
// speed-up over the in-process search and the efficiency (speed-up per worker process).
#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.h"
#include "coordinator/child_process.h"
#include "coordinator/in_process_evaluator.h"
#include "coordinator/local_fleet.h"
#include "coordinator/plan_motion.h"
#include "coordinator/simulated_fleet.h"
#include "coordinator/stance_planner.h"
#include "core/error.h"
#include "core/scenario.h"
#include "io/plan_io.h"
#include "io/scenario_loader.h"
#include "solver/heap_reuse.h"

namespace {

struct PaperRow {
  const char* figure;
  int robots, dim, steps, tree;
  double time_s;
};

// Table I of Bouyarmane & Kheddar (ICRA 2011), by our scenario names.
const std::map<std::string, PaperRow>& TableOne() {
  static const std::map<std::string, PaperRow> t = {
      {"biped_terrain", {"Fig. 5", 1, 46, 32, 51, 133}},
      {"dexterous_ball", {"Fig. 6", 5, 30, 17, 846, 830}},
      {"table_carry", {"Fig. 7", 3, 98, 26, 47, 318}},
      {"box_turn", {"Fig. 8", 2, 52, 24, 144, 230}},
      {"monkey_bars", {"Fig. 9", 1, 46, 33, 91, 750}},
  };
  return t;
}

struct BenchOptions {
  std::vector<std::string> scenarios;
  mcsp::PlannerKind planner = mcsp::PlannerKind::kContinuous;
  bool in_process = false;
  int workers = 1;
  double time_limit = 0.0;  // 0: the scenario's own
  std::string json_dir;     // where to write each plan's JSON (for mcsp-view --png)
  bool markdown = false;
  std::vector<int> simulate_workers;  // joint solver workers per simulated run; empty: none
  double latency_ms = 0.0;            // one way, request and result, in the simulation
  int look_ahead_stances = 0;         // DdsEvaluatorOptions::queued_look_ahead
  int look_ahead_depth = 1;           // DdsEvaluatorOptions::look_ahead_depth
  bool motion = false;                // also the plan's quasi-static motion (issue 22)
};

std::string JsonPath(const BenchOptions& o, const mcsp::Scenario& sc) {
  return o.json_dir.empty() ? "" : o.json_dir + "/" + sc.name + ".json";
}

mcsp::Plan PlanInProcess(const BenchOptions& o, const mcsp::Scenario& sc) {
  const mcsp::SolverOptions options = mcsp::SolverOptionsFor(sc.options);
  mcsp::InProcessEvaluator evaluator(sc.system, options);
  mcsp::PlannerRunOptions run;
  run.time_limit_s = o.time_limit;
  const mcsp::Plan plan = mcsp::RunStancePlanner(o.planner, sc, &evaluator, options, run);
  const std::string json = JsonPath(o, sc);
  if (!json.empty() && plan.status == mcsp::PlanStatus::kSolved)
    mcsp::WriteTextFile(json, mcsp::PlanToJson(sc, plan));
  return plan;
}

// mcsp-plan through the fleet; its statistics come back in a file.
mcsp::Plan PlanThroughFleet(const BenchOptions& o, const std::string& path,
                            const mcsp::Scenario& sc) {
  char dir_template[] = "/tmp/mcsp-bench-XXXXXX";
  const char* dir = mkdtemp(dir_template);
  if (!dir) throw mcsp::InputError("mcsp-bench-plans: cannot make a folder in /tmp");
  const std::string stats = std::string(dir) + "/stats.pbtxt";
  std::vector<std::string> args = {mcsp::ExecutableDir() + "/mcsp-plan",
                                   path,
                                   "--workers",
                                   std::to_string(o.workers),
                                   "--planner",
                                   mcsp::ToString(o.planner),
                                   "--quiet",
                                   "--stats",
                                   stats};
  if (o.time_limit > 0) args.insert(args.end(), {"--time-limit", std::to_string(o.time_limit)});
  const std::string json = JsonPath(o, sc);
  if (!json.empty()) args.insert(args.end(), {"--json", json});
  // The child's own summary line goes to stderr with its logs: stdout holds the table alone.
  mcsp::SpawnOptions spawn;
  spawn.stdout_to_stderr = true;
  const pid_t pid = mcsp::SpawnChild(args[0], {args.begin() + 1, args.end()}, spawn);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  // Exit 0 (found) and 1 (not within the limits) both leave statistics; others do not.
  if (!WIFEXITED(status) || WEXITSTATUS(status) > 1) {
    throw mcsp::InputError("mcsp-bench-plans: mcsp-plan " + path + " failed (exit status " +
                           std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
  }
  mcsp::Plan plan = mcsp::ReadRunStatistics(stats);
  std::remove(stats.c_str());
  rmdir(dir);
  return plan;
}

// Same stances, postures and changes, step for step.
bool SamePlan(const mcsp::Plan& a, const mcsp::Plan& b) {
  if (a.status != b.status || a.steps.size() != b.steps.size()) return false;
  for (size_t i = 0; i < a.steps.size(); ++i) {
    const mcsp::PlanStep& x = a.steps[i];
    const mcsp::PlanStep& y = b.steps[i];
    if (x.change != y.change || x.q.size() != y.q.size()) return false;
    for (size_t r = 0; r < x.q.size(); ++r) {
      if (x.q[r] != y.q[r]) return false;
    }
  }
  return true;
}

bool SameMotion(const std::vector<mcsp::TransitionMotion>& a,
                const std::vector<mcsp::TransitionMotion>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i].status != b[i].status || a[i].samples.size() != b[i].samples.size()) return false;
    for (size_t k = 0; k < a[i].samples.size(); ++k)
      if (a[i].samples[k].q != b[i].samples[k].q) return false;
  }
  return true;
}

// The plan's motion in-process and through each simulated fleet: transitions are independent,
// so more workers than two should still be busy.
void SimulateMotion(const BenchOptions& o, const mcsp::Scenario& sc, const mcsp::Plan& plan,
                    mcsp::SolveRecord* record) {
  mcsp::RecordedEvaluator serial(record);
  const std::vector<mcsp::TransitionMotion> base =
      mcsp::SolvePlanMotion(sc.system, plan, &serial, sc.motion);
  const double t1 = serial.busy_seconds();
  int solved = 0, solves = 0;
  for (const mcsp::TransitionMotion& m : base) {
    solved += m.solved() ? 1 : 0;
    solves += m.solves;
  }
  const char* row = o.markdown
                        ? "| %s motion | %s | %d | %d of %zu | %d | %.1f | %.2f× | %.2f | %s |\n"
                        : "%-15s %-21s %7d %3d/%-3zu %6d %9.1f %7.2fx %6.2f %s\n";
  std::printf(row, sc.name.c_str(), "in-process", 1, solved, base.size(), solves, t1, 1.0, 1.0,
              "-");
  for (int w : o.simulate_workers) {
    std::vector<mcsp::SimulatedWorker> workers = mcsp::LocalFleetWorkers(sc.system, w);
    const int processes = static_cast<int>(workers.size());
    if (processes == 0) continue;
    mcsp::SimulationOptions sim;
    sim.latency_s = o.latency_ms / 1000.0;
    const mcsp::MotionSimulationOutcome out =
        mcsp::SimulateMotion(sc, plan, sc.motion, std::move(workers), record, sim);
    const double speedup = out.wall_s > 0 ? t1 / out.wall_s : 0.0;
    const std::string fleet = std::to_string(processes) + " workers";
    std::printf(row, sc.name.c_str(), fleet.c_str(), processes, solved, base.size(), solves,
                out.wall_s, speedup, speedup / processes,
                SameMotion(base, out.motion) ? "same" : "DIFFERENT");
    std::fflush(stdout);
  }
}

// The in-process search and each simulated fleet, one table per scenario.
void Simulate(const BenchOptions& o, const mcsp::Scenario& sc) {
  const mcsp::SolverOptions options = mcsp::SolverOptionsFor(sc.options);
  mcsp::SolveRecord record(sc.system, options);
  mcsp::PlannerRunOptions run;
  run.time_limit_s = o.time_limit;
  mcsp::RecordedEvaluator serial(&record);
  const mcsp::Plan base = mcsp::RunStancePlanner(o.planner, sc, &serial, options, run);
  const double t1 = serial.busy_seconds();
  const char* row = o.markdown ? "| %s | %s | %d | %d | %d | %.1f | %.2f× | %.2f | %s |\n"
                               : "%-15s %-21s %7d %5d %6d %9.1f %7.2fx %6.2f %s\n";
  if (o.markdown) {
    std::printf(
        "| scenario | fleet | workers | steps | solves | time (s) | speed-up | efficiency | "
        "plan |\n|---|---|--:|--:|--:|--:|--:|--:|---|\n");
  } else {
    std::printf("%-15s %-21s %7s %5s %6s %9s %8s %6s %s\n", "scenario", "fleet", "workers", "steps",
                "solves", "time s", "speedup", "effic.", "plan");
  }
  std::printf(row, sc.name.c_str(), "in-process", 1, base.stats.steps, base.stats.solves(), t1, 1.0,
              1.0, mcsp::ToString(base.status));
  for (int w : o.simulate_workers) {
    std::vector<mcsp::SimulatedWorker> workers = mcsp::LocalFleetWorkers(sc.system, w);
    const int processes = static_cast<int>(workers.size());
    if (processes == 0) {
      throw mcsp::InputError("mcsp-bench-plans: --simulate-workers 0 for " + sc.name +
                             ": no robot has an agent, so no worker would be left");
    }
    mcsp::SimulationOptions sim;
    sim.latency_s = o.latency_ms / 1000.0;
    sim.scheduler.queued_look_ahead = o.look_ahead_stances;
    sim.scheduler.look_ahead_depth = o.look_ahead_depth;
    const mcsp::SimulationOutcome out =
        mcsp::SimulatePlan(o.planner, sc, options, std::move(workers), &record, sim, run);
    const double speedup = out.wall_s > 0 ? t1 / out.wall_s : 0.0;
    const int agents = processes - w;
    const std::string fleet =
        (agents > 0 ? std::to_string(agents) + (agents > 1 ? " agents + " : " agent + ") : "") +
        (w > 0 ? std::to_string(w) + (w > 1 ? " solvers" : " solver") : "no solver");
    std::printf(row, sc.name.c_str(), fleet.c_str(), processes, out.plan.stats.steps,
                out.plan.stats.solves(), out.wall_s, speedup, speedup / processes,
                SamePlan(base, out.plan) ? "same" : "DIFFERENT");
    std::fflush(stdout);
  }
  if (o.motion && base.status == mcsp::PlanStatus::kSolved) SimulateMotion(o, sc, base, &record);
  std::fprintf(stderr, "%s: %d distinct queries solved, %.1f s of solving\n", sc.name.c_str(),
               record.solved(), record.total_seconds());
}

void PrintHeader(const BenchOptions& o) {
  if (o.markdown) {
    std::printf(
        "| scenario | status | N | dim C | steps | tree | solves | time (s) | paper | N | dim C | "
        "steps | tree | time (s) | paper / ours |\n"
        "|---|---|--:|--:|--:|--:|--:|--:|---|--:|--:|--:|--:|--:|--:|\n");
    return;
  }
  std::printf("%-15s %-10s %3s %4s %5s %5s %6s %8s | %-6s %3s %4s %5s %5s %7s | %7s\n", "scenario",
              "status", "N", "dimC", "steps", "tree", "solves", "time s", "paper", "N", "dimC",
              "steps", "tree", "time s", "speedup");
}

void PrintRow(const BenchOptions& o, const mcsp::Scenario& sc, const mcsp::Plan& plan) {
  int robots = 0;
  for (const mcsp::RobotModel& m : sc.system.robots()) {
    if (m.kind() != mcsp::RobotKind::kEnvironment) ++robots;
  }
  const mcsp::PlanStatistics& st = plan.stats;
  const auto it = TableOne().find(sc.name);
  const PaperRow* r = it == TableOne().end() ? nullptr : &it->second;
  // A ratio only for a plan found: a run stopped by its time limit says nothing of speed.
  const bool solved = plan.status == mcsp::PlanStatus::kSolved;
  if (o.markdown) {
    std::printf("| %s | %s | %d | %d | %d | %d | %d | %.1f |", sc.name.c_str(),
                mcsp::ToString(plan.status), robots, sc.system.total_nv(), st.steps, st.tree_size,
                st.solves(), st.wall_time_s);
    if (r) {
      std::printf(" %s | %d | %d | %d | %d | %.0f |", r->figure, r->robots, r->dim, r->steps,
                  r->tree, r->time_s);
      if (solved) {
        std::printf(" %.1f× |\n", r->time_s / st.wall_time_s);
      } else {
        std::printf(" — |\n");
      }
    } else {
      std::printf(" — | | | | | | |\n");
    }
  } else {
    std::printf("%-15s %-10s %3d %4d %5d %5d %6d %8.1f", sc.name.c_str(),
                mcsp::ToString(plan.status), robots, sc.system.total_nv(), st.steps, st.tree_size,
                st.solves(), st.wall_time_s);
    if (r) {
      std::printf(" | %-6s %3d %4d %5d %5d %7.0f |", r->figure, r->robots, r->dim, r->steps,
                  r->tree, r->time_s);
      if (solved) {
        std::printf(" %6.1fx\n", r->time_s / st.wall_time_s);
      } else {
        std::printf(" %7s\n", "-");
      }
    } else {
      std::printf(" | %-6s\n", "-");
    }
  }
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  mcsp::KeepFreedHeapForReuse();
  BenchOptions o;
  mcsp::cli::Command cmd(
      "mcsp-bench-plans",
      "mcsp-bench-plans [SCENARIO...] [--in-process | --workers N]\n"
      "                        [--planner continuous|discrete] [--time-limit S]\n"
      "                        [--json-dir DIR] [--markdown]\n"
      "                        [--simulate-workers N,N,... [--latency-ms L]\n"
      "                        [--look-ahead-stances K] [--look-ahead-depth D] [--motion]]",
      "  Plans each scenario (default: the paper's five in scenarios/) and prints one\n"
      "  row each beside Table I of Bouyarmane & Kheddar (ICRA 2011).");
  CLI::App& app = cmd.app();
  app.add_option("SCENARIO", o.scenarios, "scenario files (default: the paper's five)")
      ->type_name("");
  mcsp::cli::AddInteger(app, "--workers", &o.workers, 0, 64,
                        "through the DDS fleet, mcsp-plan --workers N (default 1)")
      ->type_name("N");
  app.add_flag("--in-process", o.in_process, "in this process, no DDS");
  app.add_option_function<std::string>(
         "--planner",
         [&o](const std::string& v) {
           try {
             o.planner = mcsp::ParsePlannerKind(v, "--planner");
           } catch (const mcsp::InputError& e) {
             throw CLI::ValidationError(e.what());
           }
         },
         "continuous (Algorithm 2, default) or discrete (Algorithm 1 baseline)")
      ->type_name("P");
  mcsp::cli::AddReal(app, "--time-limit", &o.time_limit,
                     mcsp::cli::PositiveSeconds(mcsp::kMaxTimeLimitS),
                     "override each scenario's time limit")
      ->type_name("S");
  app.add_option("--json-dir", o.json_dir,
                 "write each plan found as DIR/<scenario>.json (mcsp-view --png)")
      ->type_name("DIR");
  app.add_flag("--markdown", o.markdown, "the table as Markdown (for the README)");
  app.add_option_function<std::string>(
         "--simulate-workers",
         [&o](const std::string& v) {
           std::string item;
           for (size_t i = 0; i <= v.size(); ++i) {
             if (i < v.size() && v[i] != ',') {
               item += v[i];
               continue;
             }
             o.simulate_workers.push_back(static_cast<int>(
                 mcsp::cli::ParseInteger("--simulate-workers", item, 0, 1024, "worker counts")));
             item.clear();
           }
         },
         "predict instead: the scheduler on a virtual clock with these numbers of joint solver\n"
         "                              workers (besides one agent per robot), e.g. 0,1,2,4,8")
      ->type_name("N,N,...");
  mcsp::cli::AddReal(app, "--latency-ms", &o.latency_ms, {0.0, 10000.0, false, false, "ms"},
                     "simulated one-way latency of requests and results (default 0)")
      ->type_name("L");
  app.add_flag("--motion", o.motion,
               "with --simulate-workers: also the plan's quasi-static motion, in-process and\n"
               "through each simulated fleet");
  mcsp::cli::AddInteger(app, "--look-ahead-stances", &o.look_ahead_stances, 0, 64,
                        "simulated scheduler: mcsp-plan --look-ahead-stances K (default 0)")
      ->type_name("K");
  mcsp::cli::AddInteger(app, "--look-ahead-depth", &o.look_ahead_depth, 1, 16,
                        "simulated scheduler: mcsp-plan --look-ahead-depth D (default 1)")
      ->type_name("D");
  app.footer("  Exit 0 done, 2 bad input or a plan that failed to run.");
  if (const std::optional<int> exit = cmd.Parse(argc, argv)) return *exit;
  try {
    if (o.scenarios.empty()) {
      for (const char* name :
           {"biped_terrain", "dexterous_ball", "table_carry", "box_turn", "monkey_bars"}) {
        o.scenarios.push_back(std::string(MCSP_SOURCE_DIR) + "/scenarios/" + name + ".pbtxt");
      }
    }
    if (!o.json_dir.empty()) {
      // Made up front: an hour of planning should not end on a directory that is not there.
      std::error_code ec;
      std::filesystem::create_directories(o.json_dir, ec);
      if (ec)
        throw mcsp::InputError("mcsp-bench-plans: --json-dir " + o.json_dir + ": " + ec.message());
    }
    if (o.simulate_workers.empty()) PrintHeader(o);
    for (const std::string& path : o.scenarios) {
      const mcsp::Scenario sc = mcsp::LoadScenarioFile(path).scenario;
      if (!o.simulate_workers.empty()) {
        Simulate(o, sc);
        continue;
      }
      const mcsp::Plan plan = o.in_process ? PlanInProcess(o, sc) : PlanThroughFleet(o, path, sc);
      PrintRow(o, sc, plan);
    }
  } catch (const mcsp::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
