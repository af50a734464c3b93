// Collision primitives attached to bodies. Meshes are not supported yet; loaders skip them and
// say so.
#pragma once

#include "core/spatial.h"

namespace mcsp {

struct CollisionGeometry {
  enum class Shape { kBox, kCylinder, kSphere };
  Shape shape = Shape::kBox;
  // Box: full side lengths; cylinder: (radius, length along local z, unused); sphere: (radius).
  Vector3 size = Vector3::Zero();
  Isometry3 X_BG = Isometry3::Identity();  // geometry frame G in body frame B
};

}  // namespace mcsp
