#include "tests/core/test_robots.h"

#include <cmath>

namespace mcsp::testing {
namespace {

Body MakeBody(const std::string& name, int parent, JointType type, const Vector3& offset,
              const Vector3& axis, double mass, const Vector3& com) {
  Body b;
  b.name = name;
  b.parent = parent;
  b.joint.name = name + "_joint";
  b.joint.type = type;
  b.joint.X_PJ = MakeIsometry(RotationFromRpy(Vector3(0.1, -0.2, 0.3)), offset);
  b.joint.axis = axis;
  b.joint.limits.lower = -2.0;
  b.joint.limits.upper = 2.0;
  b.joint.limits.effort = 50.0;
  b.mass = mass;
  b.com = com;
  b.inertia = Matrix3::Identity() * 0.01 * mass;
  return b;
}

}  // namespace

RobotModel MakeBranchyFreeBase() {
  std::vector<Body> b;
  Body root;
  root.name = "root";
  root.mass = 5.0;
  root.com = Vector3(0.01, 0.02, -0.03);
  b.push_back(root);
  b.push_back(MakeBody("a1", 0, JointType::kRevolute, Vector3(0.1, 0.2, 0.0), Vector3(0, 0, 1), 1.0,
                       Vector3(0.1, 0, 0)));
  b.push_back(MakeBody("a2", 1, JointType::kRevolute, Vector3(0.3, 0.0, 0.0),
                       Vector3(1, 1, 0).normalized(), 0.7, Vector3(0.15, 0.01, 0)));
  b.push_back(MakeBody("a_tip", 2, JointType::kFixed, Vector3(0.3, 0.0, 0.05), Vector3(0, 0, 1),
                       0.0, Vector3::Zero()));
  b.push_back(MakeBody("b1", 0, JointType::kPrismatic, Vector3(-0.1, -0.2, 0.0), Vector3(0, 1, 0),
                       0.5, Vector3(0, 0.1, 0)));
  b.push_back(MakeBody("b2", 4, JointType::kRevolute, Vector3(0.0, 0.2, 0.1), Vector3(1, 0, 0), 0.4,
                       Vector3(0, 0, 0.1)));
  b.push_back(MakeBody("b3", 5, JointType::kRevolute, Vector3(0.0, 0.0, 0.25), Vector3(0, 1, 0),
                       0.3, Vector3(0.02, 0, 0.12)));
  return RobotModel("branchy", RobotKind::kFreeBase, std::move(b));
}

RobotModel MakePlanarArm(const Isometry3& X_WB) {
  std::vector<Body> b;
  Body root;
  root.name = "base";
  b.push_back(root);
  const double len[3] = {1.0, 0.5, 0.25};
  for (int i = 0; i < 3; ++i) {
    Body l;
    l.name = "link" + std::to_string(i + 1);
    l.parent = i;
    l.joint.name = "j" + std::to_string(i + 1);
    l.joint.type = JointType::kRevolute;
    l.joint.X_PJ = MakeIsometry(Matrix3::Identity(), Vector3(i == 0 ? 0.0 : len[i - 1], 0.0, 0.0));
    l.joint.axis = Vector3::UnitZ();
    l.joint.limits.lower = -3.0;
    l.joint.limits.upper = 3.0;
    l.joint.limits.effort = 100.0;
    l.mass = 1.0;
    l.com = Vector3(len[i], 0.0, 0.0);
    b.push_back(l);
  }
  return RobotModel("arm", RobotKind::kFixedBase, std::move(b), X_WB);
}

RobotModel MakeCube() {
  Body c;
  c.name = "cube";
  c.mass = 2.0;
  c.inertia = Matrix3::Identity() * 2.0 * 0.04 / 6.0;
  CollisionGeometry g;
  g.size = Vector3(0.2, 0.2, 0.2);
  c.geometries.push_back(g);
  return RobotModel("cube", RobotKind::kRigidObject, {c});
}

Surface MakeGroundTop(int robot) {
  Surface top;
  top.name = "top";
  top.robot = robot;
  top.body = 0;
  top.X_BS = MakeIsometry(RotationFromRpy(Vector3(M_PI, 0, 0)), Vector3::Zero());
  top.polygon = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  return top;
}

Surface MakeCubeBottom(int robot) {
  Surface bottom;
  bottom.name = "bottom";
  bottom.robot = robot;
  bottom.body = 0;
  bottom.X_BS = MakeIsometry(Matrix3::Identity(), Vector3(0, 0, -0.1));
  bottom.polygon = {{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}};
  bottom.friction = 0.5;
  return bottom;
}

}  // namespace mcsp::testing
