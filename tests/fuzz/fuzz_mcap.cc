// libFuzzer target: MCAP bytes through the reader (header, summary, a strict and a tolerant
// scan of every record), as mcsp-replay and mcsp-record --info read a recording.
#include <cstddef>
#include <cstdint>
#include <string>

#include "transport/mcap/reader.h"

namespace {

struct Everything : mcsp::mcap::RecordVisitor {
  size_t bytes = 0;
  void OnMessage(const mcsp::mcap::Message& m) override { bytes += m.data.size(); }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const mcsp::mcap::Reader reader("fuzz.mcap",
                                    std::string(reinterpret_cast<const char*>(data), size));
    try {
      reader.ReadSummary();
    } catch (const mcsp::mcap::McapError&) {
    }
    for (const bool tolerant : {false, true}) {
      try {
        Everything v;
        reader.Scan(v, tolerant);
      } catch (const mcsp::mcap::McapError&) {
      }
    }
  } catch (const mcsp::mcap::McapError&) {
  }
  return 0;
}
