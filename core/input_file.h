// Files a user names are read only when they are regular files of bounded size: a path of
// /dev/zero, a FIFO or a directory would otherwise hang the reader or grow its memory without
// bound. Every reader of a named file (scenarios, URDFs, SRDFs, meshes, plans, recordings) goes
// through here.
#pragma once

#include <cstdint>
#include <string>

namespace mcsp {

// Scenario, URDF, SRDF and plan files: the largest of the paper's scenarios with its models is
// well under 1 MB, a 10,000-link URDF about 3 MB.
inline constexpr std::int64_t kMaxTextFileBytes = std::int64_t{64} << 20;
// Mesh files (read by assimp, which holds the whole scene in memory).
inline constexpr std::int64_t kMaxMeshFileBytes = std::int64_t{256} << 20;
// Recordings (read whole).
inline constexpr std::int64_t kMaxRecordingBytes = std::int64_t{4} << 30;

// Throws InputError naming the path unless it is a regular file (after symbolic links) of at
// most max_bytes; `what` names the kind of file in the message ("scenario", "mesh").
void CheckInputFile(const std::string& path, std::int64_t max_bytes, const std::string& what);

// CheckInputFile, then the whole file.
std::string ReadInputFile(const std::string& path, std::int64_t max_bytes, const std::string& what);

}  // namespace mcsp
