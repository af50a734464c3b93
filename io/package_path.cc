#include "io/package_path.h"

#include <sys/stat.h>

#include <climits>
#include <cstdlib>

#include "core/error.h"

namespace mcsp {
namespace {

bool IsFile(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

bool IsDirectory(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string Dirname(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? std::string("/") : path.substr(0, slash);
}

std::string Basename(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string Join(const std::string& dir, const std::string& rest) {
  if (dir.empty()) return rest;
  return dir.back() == '/' ? dir + rest : dir + "/" + rest;
}

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

std::vector<std::string> RosPackagePath() {
  std::vector<std::string> out;
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (env == nullptr) return out;
  const std::string value(env);
  size_t start = 0;
  while (start <= value.size()) {
    const size_t colon = value.find(':', start);
    const std::string part =
        value.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    if (!part.empty()) {
      // Every mesh of every URDF is looked for under every root: bound what that can cost.
      MCSP_THROW_UNLESS(out.size() < kMaxPackagePathEntries,
                        "ROS_PACKAGE_PATH: more than " + std::to_string(kMaxPackagePathEntries) +
                            " folders; at most that many are searched");
      MCSP_THROW_UNLESS(part.size() <= kMaxPackagePathEntryLength,
                        "ROS_PACKAGE_PATH: a folder name of " + std::to_string(part.size()) +
                            " characters; at most " + std::to_string(kMaxPackagePathEntryLength) +
                            " are accepted");
      out.push_back(part);
    }
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return out;
}

std::string ResolveMeshPath(const std::string& uri, const std::string& urdf_path,
                            const PackageSearch& search, const std::string& where) {
  MCSP_THROW_UNLESS(!uri.empty(), where + ": <mesh> has an empty filename");
  std::vector<std::string> tried;
  auto found = [&](const std::string& path) {
    tried.push_back(path);
    return IsFile(path);
  };
  auto fail = [&]() -> std::string {
    std::string msg = where + ": mesh '" + uri + "' not found; tried";
    for (const std::string& t : tried) msg += " " + t;
    if (tried.empty()) msg += " nothing";
    if (StartsWith(uri, "package://")) {
      msg +=
          " (name the package's folder in the scenario: package_path, or package { name "
          "path }, or ROS_PACKAGE_PATH)";
    }
    throw InputError(msg);
  };

  if (StartsWith(uri, "package://")) {
    const std::string spec = uri.substr(10);
    const size_t slash = spec.find('/');
    MCSP_THROW_UNLESS(slash != std::string::npos && slash > 0 && slash + 1 < spec.size(),
                      where + ": '" + uri + "' is not package://NAME/PATH");
    const std::string name = spec.substr(0, slash);
    const std::string rest = spec.substr(slash + 1);
    for (const auto& [package, folder] : search.packages) {
      if (package == name && found(Join(folder, rest))) return tried.back();
    }
    std::vector<std::string> roots = search.roots;
    for (const std::string& r : RosPackagePath()) roots.push_back(r);
    for (const std::string& root : roots) {
      if (Basename(root) == name && found(Join(root, rest))) return tried.back();
      if (IsDirectory(Join(root, name)) && found(Join(Join(root, name), rest))) return tried.back();
    }
    // The URDF's folders, as absolute paths so that the walk reaches every parent.
    std::string start = Dirname(urdf_path);
    if (char* real = ::realpath(start.c_str(), nullptr)) {
      start = real;
      std::free(real);
    }
    for (std::string dir = start;; dir = Dirname(dir)) {
      if (Basename(dir) == name && found(Join(dir, rest))) return tried.back();
      if (dir == "/" || dir == "." || Dirname(dir) == dir) break;
    }
    return fail();
  }
  if (StartsWith(uri, "file://")) {
    if (found(uri.substr(7))) return tried.back();
    return fail();
  }
  MCSP_THROW_UNLESS(uri.find("://") == std::string::npos,
                    where + ": mesh '" + uri + "': only package://, file:// and paths are read");
  const std::string path = uri[0] == '/' ? uri : Join(Dirname(urdf_path), uri);
  if (found(path)) return path;
  return fail();
}

}  // namespace mcsp
