// Which topics --topics GLOB... selects, for the recorder and the replayer alike: shell patterns
// (fnmatch, where '*' also matches '/'), any of which may match; none given selects every topic.
#pragma once

#include <string>
#include <vector>

namespace mcsp::transport {

bool TopicSelected(const std::vector<std::string>& globs, const std::string& topic);

}  // namespace mcsp::transport
