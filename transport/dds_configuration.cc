#include "transport/dds_configuration.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "core/error.h"
#include "core/input_file.h"

namespace mcsp::transport {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// Every <Tag>...</Tag> of an XML text (element names are case-insensitive to Cyclone).
std::string TagsProblem(const std::string& xml, const std::string& where) {
  const std::string lower = Lower(xml);
  for (size_t at = lower.find("<tag>"); at != std::string::npos; at = lower.find("<tag>", at + 1)) {
    const size_t begin = at + 5;
    const size_t end = lower.find("</tag>", begin);
    const size_t length = (end == std::string::npos ? lower.size() : end) - begin;
    if (length > kMaxTagLength) {
      return where + ": a Discovery/Tag of " + std::to_string(length) + " characters; at most " +
             std::to_string(kMaxTagLength) + " are accepted";
    }
  }
  return "";
}

}  // namespace

std::string DdsConfigurationProblem(const std::string& uri) {
  if (uri.size() > kMaxDdsConfigurationBytes) {
    return "CYCLONEDDS_URI: " + std::to_string(uri.size()) + " bytes; at most " +
           std::to_string(kMaxDdsConfigurationBytes) + " are accepted";
  }
  // Inline XML anywhere in the value.
  if (std::string problem = TagsProblem(uri, "CYCLONEDDS_URI"); !problem.empty()) return problem;
  // Cyclone reads a comma-separated list of fragments, inline XML or a file's URI or path; a
  // comma may also sit inside inline XML (an address list), so only a fragment free of markup
  // is taken for a file.
  size_t start = 0;
  while (start <= uri.size()) {
    const size_t comma = uri.find(',', start);
    const std::string fragment =
        Trim(uri.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    const bool markup = fragment.find_first_of("<>") != std::string::npos;
    if (!fragment.empty() && !markup && fragment.find("${") == std::string::npos) {
      const std::string path = fragment.rfind("file://", 0) == 0 ? fragment.substr(7) : fragment;
      std::string text;
      try {
        text = ReadInputFile(path, static_cast<std::int64_t>(kMaxDdsConfigurationBytes),
                             "Cyclone configuration");
      } catch (const InputError& e) {
        return std::string("CYCLONEDDS_URI: ") + e.what();
      }
      if (std::string problem = TagsProblem(text, "CYCLONEDDS_URI: " + path); !problem.empty())
        return problem;
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return "";
}

std::string EnvironmentConfigurationProblem() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  return uri == nullptr ? "" : DdsConfigurationProblem(uri);
}

std::string DomainProblem(const DomainOptions& domain) {
  if (std::string problem = TagProblem(domain.tag); !problem.empty()) return "--tag: " + problem;
  return EnvironmentConfigurationProblem();
}

}  // namespace mcsp::transport
