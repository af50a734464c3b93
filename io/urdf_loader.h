// URDF -> RobotModel through urdfdom. Errors name the file, the element and, where it can be
// found, the line.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/convex_hull.h"
#include "core/robot_model.h"

namespace mcsp {

struct UrdfBodies {
  std::string robot_name;          // the <robot name="...">
  std::vector<Body> bodies;        // root first, parents before children
  std::vector<std::string> notes;  // things worth telling, e.g. a dropped world link
  // Every <mesh filename> of the URDF, visual and collision, once each, in URDF order.
  std::vector<std::string> mesh_filenames;
};

// A collision <mesh> of a URDF, as the URDF writes it.
struct MeshRequest {
  std::string urdf;      // the URDF's source name (as passed to ParseUrdf)
  std::string filename;  // <mesh filename="...">
  Vector3 scale = Vector3::Ones();
  std::string where;  // "URDF:LINE: link 'NAME'" for messages
};

// The collision hull of a mesh, in the mesh's frame with the scale applied. Throws InputError
// (naming request.where) when the mesh cannot be had.
using MeshHullReader = std::function<std::shared_ptr<const ConvexHull>(const MeshRequest&)>;

struct UrdfOptions {
  // Collision meshes: null makes every <mesh> collision geometry an error.
  MeshHullReader read_mesh;
};

// Parses URDF text. source names the file in error messages. Throws InputError on malformed
// XML, a missing link, a joint without limits, or an unsupported joint inside the tree. A
// massless root attached to the real base by a floating joint (a "world" link) is dropped: the
// free flyer comes from the robot kind, not from the URDF. Collision meshes become convex
// hulls through options.read_mesh.
UrdfBodies ParseUrdf(const std::string& xml, const std::string& source,
                     const UrdfOptions& options = {});
// Reads the file; meshes are found from its folder and ROS_PACKAGE_PATH (io/mesh_hulls.h).
UrdfBodies ParseUrdfFile(const std::string& path);

// Reads a text file of at most kMaxTextFileBytes (core/input_file.h), or throws InputError
// naming it.
std::string ReadTextFile(const std::string& path);

// ParseUrdfFile and build the model.
RobotModel LoadUrdfModel(const std::string& path, const std::string& name, RobotKind kind,
                         const Isometry3& X_WB = Isometry3::Identity());

}  // namespace mcsp
