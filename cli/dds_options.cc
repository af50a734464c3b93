#include "cli/dds_options.h"

#include "cli/command.h"
#include "transport/dds_configuration.h"

namespace mcsp::cli {

CLI::Option* AddDomain(CLI::App& app, uint32_t* domain, const std::string& help) {
  return app
      .add_option_function<std::string>(
          "--domain",
          [domain](const std::string& text) {
            *domain = static_cast<uint32_t>(
                ParseInteger("--domain", text, 0, kMaxDomainId, "a domain id"));
          },
          help)
      ->type_name("D");
}

CLI::Option* AddTag(CLI::App& app, std::string* tag, const std::string& help) {
  return app
      .add_option_function<std::string>(
          "--tag",
          [tag](const std::string& text) {
            if (const transport::ConfigurationCheck check = transport::CheckTag(text);
                !check.accepted())
              throw CLI::ValidationError("--tag: " + check.message);
            *tag = text;
          },
          help)
      ->type_name("T");
}

CLI::Option* AddLogLevel(CLI::App& app, LogLevel* level) {
  return app
      .add_option_function<std::string>(
          "--log-level",
          [level](const std::string& v) {
            for (const LogLevel l : {LogLevel::kWarning, LogLevel::kInfo, LogLevel::kDebug})
              if (v == ToString(l)) *level = l;
          },
          "warning: only what needs acting on (refusals, strangers, lost\n"
          "workers); info (default): also ready, plans loaded and ended,\n"
          "workers joining and leaving; debug: also a line per solve")
      ->check(CLI::IsMember(
          {ToString(LogLevel::kWarning), ToString(LogLevel::kInfo), ToString(LogLevel::kDebug)}))
      ->type_name("LEVEL");
}

}  // namespace mcsp::cli
