// Robots built in code for unit tests: small trees that exercise every joint type and kind.
#pragma once

#include "core/robot_model.h"
#include "core/surface.h"

namespace mcsp::testing {

// A free-base tree: root box, a two-branch chain with revolute joints about different axes, a
// prismatic joint, and fixed frame links. 6 + 5 DoF.
RobotModel MakeBranchyFreeBase();
// A fixed-base 3-link planar arm along x with revolute joints about z, links of length
// 1, 0.5, 0.25 and point masses of 1 kg at each link end; base placed at X_WB.
RobotModel MakePlanarArm(const Isometry3& X_WB = Isometry3::Identity());
// A 2 kg cube of side 0.2 (rigid object).
RobotModel MakeCube();
// The ground's top: a 2 m square on body 0 of `robot`, z pointing down into the ground.
Surface MakeGroundTop(int robot);
// The bottom face of MakeCube() on body 0 of `robot`, z up into the cube, friction 0.5.
Surface MakeCubeBottom(int robot);

}  // namespace mcsp::testing
