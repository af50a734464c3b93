// Where a URDF's mesh file is: `package://NAME/rest`, `file:///abs`, an absolute path, or a path
// relative to the URDF file. ROS users name files inside packages; mcsp finds a package NAME
// as, in order: an explicit mapping NAME -> folder; a folder NAME under a search root (or a
// search root that is itself called NAME); a folder called NAME that holds the URDF (its
// parents, nearest first), as when a robot's URDF sits inside its own package's tree.
// Search roots come from the scenario, then from ROS_PACKAGE_PATH.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace mcsp {

struct PackageSearch {
  std::vector<std::pair<std::string, std::string>> packages;  // (NAME, folder)
  std::vector<std::string> roots;                             // folders that hold packages
};

// The search roots of ROS_PACKAGE_PATH (':'-separated), or none. Throws InputError naming the
// variable for more than kMaxPackagePathEntries folders or one longer than PATH_MAX.
inline constexpr size_t kMaxPackagePathEntries = 256;
inline constexpr size_t kMaxPackagePathEntryLength = 4096;
std::vector<std::string> RosPackagePath();

// The path of the file `uri` names, from the URDF at urdf_path. Throws InputError naming
// `where` and every place tried when it cannot be found.
std::string ResolveMeshPath(const std::string& uri, const std::string& urdf_path,
                            const PackageSearch& search, const std::string& where);

}  // namespace mcsp
