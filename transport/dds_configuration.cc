#include "transport/dds_configuration.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <utility>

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

ConfigurationCheck Refused(ConfigurationStatus status, std::string message) {
  return ConfigurationCheck{status, std::move(message)};
}

// Every <Tag>...</Tag> of an XML text (element names are case-insensitive to Cyclone).
ConfigurationCheck CheckConfiguredTags(const std::string& xml, const std::string& where) {
  const std::string lower = Lower(xml);
  for (size_t at = lower.find("<tag>"); at != std::string::npos; at = lower.find("<tag>", at + 1)) {
    const size_t begin = at + 5;
    const size_t end = lower.find("</tag>", begin);
    const size_t length = (end == std::string::npos ? lower.size() : end) - begin;
    if (length > kMaxTagLength) {
      return Refused(ConfigurationStatus::kConfiguredTagTooLong,
                     where + ": a Discovery/Tag of " + std::to_string(length) +
                         " characters; at most " + std::to_string(kMaxTagLength) + " are accepted");
    }
  }
  return {};
}

}  // namespace

const char* ToString(ConfigurationStatus s) {
  switch (s) {
    case ConfigurationStatus::kAccepted:
      return "accepted";
    case ConfigurationStatus::kTagTooLong:
      return "tag too long";
    case ConfigurationStatus::kTagCharacter:
      return "tag character";
    case ConfigurationStatus::kTooLarge:
      return "too large";
    case ConfigurationStatus::kRefusedFile:
      return "refused file";
    case ConfigurationStatus::kConfiguredTagTooLong:
      return "configured tag too long";
  }
  return "unknown";
}

ConfigurationCheck CheckTag(const std::string& tag) {
  if (tag.size() > kMaxTagLength) {
    return Refused(ConfigurationStatus::kTagTooLong,
                   "a tag of " + std::to_string(tag.size()) + " characters; at most " +
                       std::to_string(kMaxTagLength) + " are accepted");
  }
  for (const char c : tag) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok) {
      return Refused(ConfigurationStatus::kTagCharacter,
                     "a tag may hold only letters, digits, '.', '_' and '-' (it goes into "
                     "Cyclone's XML configuration), not '" +
                         std::string(1, c) + "'");
    }
  }
  return {};
}

ConfigurationCheck CheckDdsConfiguration(const std::string& uri) {
  if (uri.size() > kMaxDdsConfigurationBytes) {
    return Refused(ConfigurationStatus::kTooLarge,
                   "CYCLONEDDS_URI: " + std::to_string(uri.size()) + " bytes; at most " +
                       std::to_string(kMaxDdsConfigurationBytes) + " are accepted");
  }
  // Inline XML anywhere in the value.
  if (ConfigurationCheck inline_tags = CheckConfiguredTags(uri, "CYCLONEDDS_URI");
      !inline_tags.accepted())
    return inline_tags;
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
        return Refused(ConfigurationStatus::kRefusedFile,
                       std::string("CYCLONEDDS_URI: ") + e.what());
      }
      if (ConfigurationCheck file_tags = CheckConfiguredTags(text, "CYCLONEDDS_URI: " + path);
          !file_tags.accepted())
        return file_tags;
    }
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return {};
}

ConfigurationCheck CheckEnvironmentConfiguration() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  return uri == nullptr ? ConfigurationCheck{} : CheckDdsConfiguration(uri);
}

ConfigurationCheck CheckDomain(const DomainOptions& domain) {
  if (ConfigurationCheck tag = CheckTag(domain.tag); !tag.accepted()) {
    tag.message = "--tag: " + tag.message;
    return tag;
  }
  return CheckEnvironmentConfiguration();
}

}  // namespace mcsp::transport
