// What mcsp-replay --info prints about a recording: where and when it was made, its time
// range, and per topic the type, message and key-only sample counts, QoS and schema.
#pragma once

#include <ostream>

#include "transport/mcap/recording_file.h"

namespace mcsp::mcap {

void PrintRecordingInfo(const Recording& recording, std::ostream& out);

// One line per sample: time from the first sample, topic, sequence, kind (data, data+dispose,
// dispose, unregister), instance state, writer, size.
void PrintSamples(const Recording& recording, std::ostream& out);

}  // namespace mcsp::mcap
