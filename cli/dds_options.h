// The DDS options the fleet's programs share, declared alike everywhere: --domain D (a domain
// id 0..232, Cyclone's range) and --tag T (the Discovery/Tag, held to transport::CheckTag because
// it goes into Cyclone's XML configuration). Both are checked while parsing, so a bad one exits 2
// before any DDS call.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "core/log_level.h"

namespace mcsp::cli {

// The highest domain id: the RTPS port mapping (7400 + 250 x id, plus offsets) leaves no port
// above 65535 for a higher one.
inline constexpr int kMaxDomainId = 232;

// --domain D into *domain: "--domain wants a domain id in 0..232, got '233'". The option's
// count() says whether it was given.
CLI::Option* AddDomain(CLI::App& app, uint32_t* domain,
                       const std::string& help = "DDS domain id (default 0)");

// --tag T into *tag; refused with CheckTag's reason after "--tag: ". Empty is accepted (no tag).
CLI::Option* AddTag(
    CLI::App& app, std::string* tag,
    const std::string& help = "Discovery/Tag: only processes with the same tag see each other");

// --log-level warning|info|debug into *level (core/log_level.h says what each shows); --verbose,
// where a program has it, is debug.
CLI::Option* AddLogLevel(CLI::App& app, LogLevel* level);

}  // namespace mcsp::cli
