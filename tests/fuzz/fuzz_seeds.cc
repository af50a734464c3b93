// Writes the seed inputs that are not files in the tree already: a small MCAP file by mcsp's
// own writer, and biped_flat's plan (planned in process) as .pbtxt and .pb.
// Usage: fuzz_seeds OUT_DIR (creates OUT_DIR/mcap and OUT_DIR/plan, which must exist).
#include <cstdio>
#include <string>

#include "coordinator/best_first_stance_planner.h"
#include "coordinator/in_process_evaluator.h"
#include "io/plan_io.h"
#include "io/scenario_loader.h"
#include "transport/mcap/writer.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds OUT_DIR\n");
    return 2;
  }
  const std::string out = argv[1];
  {
    mcsp::mcap::WriterOptions o;
    o.library = "fuzz_seeds";
    o.chunk_size = 256;
    mcsp::mcap::Writer w(out + "/mcap/seed.mcap", o);
    const uint16_t s = w.AddSchema("a::A", "omgidl", "module a { @final struct A { long x; }; };");
    const uint16_t c = w.AddChannel(s, "t/a", "cdr", {{"qos.reliability", "reliable"}});
    for (uint32_t i = 0; i < 20; ++i) {
      mcsp::mcap::Message m;
      m.channel_id = c;
      m.sequence = i;
      m.log_time = m.publish_time = 1000 + i;
      const std::string payload(8, static_cast<char>('a' + i));
      m.data = payload;
      w.WriteMessage(m);
    }
    w.Close();
  }
  const mcsp::Scenario sc =
      mcsp::LoadScenarioFile(std::string(MCSP_SOURCE_DIR) + "/scenarios/biped_flat.pbtxt").scenario;
  const mcsp::SolverOptions options = mcsp::SolverOptionsFor(sc.options);
  mcsp::InProcessEvaluator evaluator(sc.system, options);
  const mcsp::Plan plan = mcsp::BestFirstStancePlanner(sc, &evaluator, options).Run({});
  mcsp::WritePlanFile(out + "/plan/biped_flat.pbtxt", sc, plan);
  mcsp::WritePlanFile(out + "/plan/biped_flat.pb", sc, plan);
  return 0;
}
