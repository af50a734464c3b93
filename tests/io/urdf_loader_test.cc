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

// two_link.urdf without its mesh (these tests read no mesh files; the joints move up two lines),
// with the first `from`
// replaced by `to`; the error ParseUrdf gives for it, or "".
std::string ErrorOfEdited(const std::string& from, const std::string& to) {
  std::string xml = ReadTextFile(Data("two_link.urdf"));
  const std::string mesh = "<collision>\n      <geometry><mesh";
  const size_t m = xml.find(mesh);
  EXPECT_NE(m, std::string::npos);
  xml.erase(m, xml.find("</collision>", m) + std::string("</collision>").size() - m);
  const size_t pos = xml.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  xml.replace(pos, from.size(), to);
  try {
    ParseUrdf(xml, "two_link.urdf");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(UrdfLoader, NumbersThatAreNotARigidBodysAreRefusedWithLinkAndLine) {
  EXPECT_EQ(ErrorOfEdited("<mass value=\"1.0\"/>", "<mass value=\"1.0\"/>"), "");
  struct Case {
    const char* from;
    const char* to;
    const char* expected;
  };
  const Case cases[] = {
      {"<mass value=\"1.0\"/>", "<mass value=\"nan\"/>",
       "two_link.urdf:14: Inertial: mass [nan] is not a float"},  // urdfdom's own check
      {"<mass value=\"1.0\"/>", "<mass value=\"-1.0\"/>",
       "two_link.urdf:14: link [arm]: <inertial>: mass must be a finite number >= 0"},
      {"ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\"",
       "ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\"",
       "two_link.urdf:14: link [arm]: <inertial>: <inertia> is no rigid body's (principal moments "
       "0.001, 0.001, 0.02: two are less than the third)"},
      {"ixx=\"0.001\" ixy=\"0\"", "ixx=\"-0.001\" ixy=\"0\"", "one is negative"},
      {"ixx=\"0.001\" ixy=\"0\"", "ixx=\"0.001\" ixy=\"nan\"",
       "two_link.urdf:14: Inertial: inertia element ixy is not a valid double"},
      {"<origin xyz=\"0 0 0.1\"", "<origin xyz=\"0 nan 0.1\"",
       "two_link.urdf:36: Unable to parse component [nan]"},
      {"<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 inf\"/>",
       "two_link.urdf:36: Malformed axis element for joint [shoulder]"},
      {"radius=\"0.03\"", "radius=\"nan\"", "two_link.urdf:14: radius [nan] is not a valid float"},
      {"<box size=\"0.2 0.2 0.1\"/>", "<box size=\"0.2 -0.2 0.1\"/>",
       "link 'base': <collision> sizes must be finite numbers > 0"},
      {"<joint name=\"tool_mount\"",
       "<joint name=\"second\" type=\"fixed\"><parent link=\"base\"/><child link=\"tool\"/>"
       "</joint>\n  <joint name=\"tool_mount\"",
       "link [tool]: link has 2 parent joints"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOfEdited(c.from, c.to);
    EXPECT_NE(e.find(c.expected), std::string::npos) << c.to << "\n  gave: " << e;
  }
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

TEST(UrdfLoader, TextThatIsNotUtf8IsRefusedAtItsLineAndColumnBeforeTinyXml) {
  // The shape fuzz_wire found: an attribute value cut short by a 4-byte lead at the very end,
  // over which TinyXML read past the buffer.
  const std::string cut = "<robot name=\"r\">\n  <link name=\"a\">\n    <mass value=\"16.1\xf4";
  const auto error = [](const std::string& text) {
    try {
      ParseUrdf(text, "cut.urdf", UrdfOptions{});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error(cut), "cut.urdf:3:22: byte 0xf4 is not UTF-8 text here");
  EXPECT_NE(error("<robot name=\"a\xc0\xaf\"/>").find("cut.urdf:1:15: byte 0xc0"),
            std::string::npos)
      << "an overlong form";
  EXPECT_NE(error("<robot name=\"\xed\xa0\x80\"/>").find("byte 0xed"), std::string::npos)
      << "a surrogate";
  EXPECT_NE(error(std::string("<robot name=\"a\"/>\0", 19)).find("(NUL)"), std::string::npos);
  // Well-formed multi-byte text passes this check (and the robot is then parsed as usual).
  EXPECT_EQ(
      error("<robot name=\"r\xc3\xa9\xe2\x82\xac\xf0\x9f\xa4\x96\"><link name=\"a\"/></robot>")
          .find("UTF-8"),
      std::string::npos);
}

TEST(UrdfLoader, APercentOutsideCommentsIsRefusedBeforeUrdfdomFormatsIt) {
  // The shape fuzz_urdf found: urdfdom logs a box size it cannot parse through a printf format
  // made of the value, so "%n" in it wrote through a null pointer.
  const auto error = [](const std::string& text) {
    try {
      ParseUrdf(text, "percent.urdf", UrdfOptions{});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string box =
      "<robot name=\"r\">\n  <link name=\"a\"><collision><geometry>\n"
      "    <box size=\"%n%n%s 1 1\"/></geometry></collision></link>\n</robot>";
  EXPECT_EQ(error(box),
            "percent.urdf:3:16: '%' outside a comment; mcsp does not accept it in "
            "URDF text, because urdfdom uses some attribute values as printf formats");
  EXPECT_NE(error("<robot name=\"r\xc3\xa9%\"/>").find("percent.urdf:1:16:"), std::string::npos)
      << "columns count characters";
  // In a comment it is harmless, and the robot parses.
  EXPECT_EQ(error("<robot name=\"r\"><!-- 100% --><link name=\"a\"/></robot>").find("'%'"),
            std::string::npos);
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
