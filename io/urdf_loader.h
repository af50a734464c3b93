// URDF -> RobotModel through urdfdom. Errors name the file, the element and, where it can be
// found, the line.
#pragma once

#include <string>
#include <vector>

#include "core/robot_model.h"

namespace mcsp {

struct UrdfBodies {
  std::string robot_name;          // the <robot name="...">
  std::vector<Body> bodies;        // root first, parents before children
  std::vector<std::string> notes;  // things skipped, e.g. mesh geometries
};

// Parses URDF text. source names the file in error messages. Throws InputError on malformed
// XML, a missing link, a joint without limits, or an unsupported joint inside the tree. A
// massless root attached to the real base by a floating joint (a "world" link) is dropped: the
// free flyer comes from the robot kind, not from the URDF.
UrdfBodies ParseUrdf(const std::string& xml, const std::string& source);
UrdfBodies ParseUrdfFile(const std::string& path);

// Reads the whole file or throws InputError naming it.
std::string ReadTextFile(const std::string& path);

// ParseUrdfFile and build the model.
RobotModel LoadUrdfModel(const std::string& path, const std::string& name, RobotKind kind,
                         const Isometry3& X_WB = Isometry3::Identity());

}  // namespace mcsp
