#include "io/urdf_loader.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace mcsp {
namespace {

std::string Data(const std::string& name) {
  return std::string(MCSP_SOURCE_DIR) + "/tests/data/" + name;
}

std::string ErrorOf(const std::string& file) {
  try {
    ParseUrdfFile(Data(file));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfLoader, LoadsJointsMassesLimitsAndGeometry) {
  const RobotModel m = LoadUrdfModel(Data("two_link.urdf"), "arm", RobotKind::kFixedBase);
  EXPECT_EQ(m.num_bodies(), 4);
  EXPECT_EQ(m.nq(), 2);
  EXPECT_NEAR(m.total_mass(), 3.5, 1e-12);
  const Body& arm = m.body(*m.FindBody("arm"));
  EXPECT_EQ(arm.joint.type, JointType::kRevolute);
  EXPECT_DOUBLE_EQ(arm.joint.limits.lower, -1.5);
  EXPECT_DOUBLE_EQ(arm.joint.limits.effort, 40.0);
  EXPECT_DOUBLE_EQ(arm.joint.limits.velocity, 2.0);
  EXPECT_NEAR((arm.com - Vector3(0.25, 0, 0)).norm(), 0, 1e-12);
  ASSERT_EQ(arm.geometries.size(), 1u);
  EXPECT_EQ(arm.geometries[0].shape, CollisionGeometry::Shape::kCylinder);
  const Body& slider = m.body(*m.FindBody("slider"));
  EXPECT_EQ(slider.joint.type, JointType::kPrismatic);
  ASSERT_EQ(slider.geometries.size(), 2u);  // the sphere and the mesh
  EXPECT_EQ(slider.geometries[1].shape, CollisionGeometry::Shape::kConvex);
  EXPECT_EQ(m.body(*m.FindBody("tool")).joint.type, JointType::kFixed);
  // Parents come first.
  for (int i = 1; i < m.num_bodies(); ++i) EXPECT_LT(m.body(i).parent, i);
}

TEST(UrdfLoader, MeshWithoutAMeshReaderIsAnErrorNamingItsLine) {
  try {
    ParseUrdf(ReadTextFile(Data("two_link.urdf")), "two_link.urdf");
    ADD_FAILURE() << "a mesh was silently skipped";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two_link.urdf:33: link 'slider': mesh"),
              std::string::npos)
        << e.what();
  }
}

TEST(UrdfLoader, JointWithoutLimitsNamesFileLineAndJoint) {
  const std::string e = ErrorOf("no_limit.urdf");
  EXPECT_NE(e.find("no_limit.urdf:"), std::string::npos) << e;
  EXPECT_NE(e.find("shoulder"), std::string::npos) << e;
  EXPECT_NE(e.find("limits"), std::string::npos) << e;
}

TEST(UrdfLoader, MissingLinkNamesFileAndLink) {
  const std::string e = ErrorOf("missing_link.urdf");
  EXPECT_NE(e.find("missing_link.urdf"), std::string::npos) << e;
  EXPECT_NE(e.find("slidr"), std::string::npos) << e;
}

TEST(UrdfLoader, MalformedXmlNamesFile) {
  const std::string e = ErrorOf("malformed.urdf");
  EXPECT_NE(e.find("malformed.urdf"), std::string::npos) << e;
}

TEST(UrdfLoader, MissingFileNamesIt) {
  const std::string e = ErrorOf("does_not_exist.urdf");
  EXPECT_NE(e.find("does_not_exist.urdf: cannot open"), std::string::npos) << e;
}

TEST(UrdfLoader, WorldLinkWithFloatingJointIsDropped) {
  const RobotModel m = LoadUrdfModel(Data("world_floating.urdf"), "f", RobotKind::kFreeBase);
  EXPECT_EQ(m.num_bodies(), 1);
  EXPECT_EQ(m.body(0).name, "torso");
  EXPECT_EQ(m.nq(), 7);
}

TEST(UrdfLoader, MovingJointInRigidObjectNamesFile) {
  try {
    LoadUrdfModel(Data("two_link.urdf"), "obj", RobotKind::kRigidObject);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two_link.urdf"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("shoulder"), std::string::npos);
  }
}

}  // namespace
}  // namespace mcsp
