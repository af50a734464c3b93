#include "agents/worker_main.h"

#include <cstdlib>
#include <iostream>
#include <string>

#include "agents/worker_loop.h"
#include "solver/heap_reuse.h"
#include "transport/dds_configuration.h"
#include "transport/process_lifetime.h"

namespace mcsp {
namespace {

void PrintUsage(std::ostream& os, transport::WorkerRole role) {
  if (role == transport::WorkerRole::kAgent) {
    os << "usage: mcsp-agent --robot NAME [--id ID] [--domain D] [--tag T] [--verbose]\n"
          "  The per-robot agent: solves the single-robot components of robot NAME (and\n"
          "  overflow work) for every plan published on the domain.\n";
  } else {
    os << "usage: mcsp-solver [--id ID] [--domain D] [--tag T] [--verbose]\n"
          "  A joint solver worker: solves coupled components (robots sharing contacts) and\n"
          "  overflow work for every plan published on the domain. Run any number, on any host.\n";
  }
  os << "  --id ID      worker id (default <role>[-robot]-<host>-<pid>); a restart under the\n"
        "               same id is a new incarnation of that worker\n"
        "  --domain D   DDS domain id (default 0)\n"
        "  --tag T      Discovery/Tag: only processes with the same tag see each other\n"
        "  --verbose    a log line per solve\n"
        "  DDS configuration: CYCLONEDDS_URI (profiles in deploy/cyclonedds/).\n"
        "  Stops cleanly on SIGINT/SIGTERM (within 5 s).\n";
}

}  // namespace

int WorkerMain(int argc, char** argv, transport::WorkerRole role) {
  KeepFreedHeapForReuse();  // a solving process
  WorkerOptions o;
  o.role = role;
  const char* name = role == transport::WorkerRole::kAgent ? "mcsp-agent" : "mcsp-solver";
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << name << ": " << s << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (s == "-h" || s == "--help") {
      PrintUsage(std::cout, role);
      return 0;
    } else if (s == "--robot" && role == transport::WorkerRole::kAgent) {
      o.robot = value();
    } else if (s == "--id") {
      o.worker_id = value();
    } else if (s == "--domain") {
      const std::string v = value();
      char* end = nullptr;
      const long d = std::strtol(v.c_str(), &end, 10);
      if (*end != '\0' || d < 0 || d > 232) {
        std::cerr << name << ": --domain wants an id 0..232, got '" << v << "'\n";
        return 2;
      }
      o.domain.domain_id = static_cast<uint32_t>(d);
    } else if (s == "--tag") {
      o.domain.tag = value();
      if (const transport::ConfigurationCheck check = transport::CheckTag(o.domain.tag);
          !check.accepted()) {
        std::cerr << name << ": --tag: " << check.message << "\n";
        return 2;
      }
    } else if (s == "--verbose") {
      o.verbose = true;
    } else {
      std::cerr << name << ": unknown argument " << s << "\n";
      PrintUsage(std::cerr, role);
      return 2;
    }
  }
  if (role == transport::WorkerRole::kAgent && o.robot.empty()) {
    std::cerr << name << ": --robot NAME is required\n";
    PrintUsage(std::cerr, role);
    return 2;
  }
  if (const transport::ConfigurationCheck check = transport::CheckEnvironmentConfiguration();
      !check.accepted()) {
    std::cerr << name << ": " << check.message << "\n";
    return 2;
  }
  const std::atomic<bool>* stop = transport::InstallStopSignals();
  return RunWorker(o, stop);
}

}  // namespace mcsp
