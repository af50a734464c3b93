// Collision meshes: reading STL (ASCII and binary), OBJ and COLLADA, their convex hulls, where
// package:// and relative paths lead, and the errors for meshes that cannot be had.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>

#include "core/error.h"
#include "io/convex_hull_builder.h"
#include "io/mesh_file.h"
#include "io/mesh_hulls.h"
#include "io/package_path.h"
#include "io/urdf_loader.h"

namespace mcsp {
namespace {

const std::string kMeshes = std::string(MCSP_SOURCE_DIR) + "/tests/data/mcsp_test_meshes";

// A fresh folder under the test's temporary directory, removed at the end.
class TempDir {
 public:
  TempDir() {
    char pattern[] = "/tmp/mcsp_mesh_test_XXXXXX";
    path_ = mkdtemp(pattern);
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  const std::string& path() const { return path_; }
  std::string Write(const std::string& name, const std::string& bytes) const {
    const std::string p = path_ + "/" + name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }

 private:
  std::string path_;
};

// The unit cube's 12 triangles as a binary STL (80-byte header, count, 50 bytes a triangle).
std::string BinaryStlCube() {
  const MeshPoints ascii = ReadMeshPoints(kMeshes + "/unit_cube.stl");
  std::string out(80, '\0');
  const uint32_t n = 12;
  out.append(reinterpret_cast<const char*>(&n), 4);
  // ReadMeshPoints joins identical vertices, so rebuild the triangles from the ASCII file.
  std::ifstream in(kMeshes + "/unit_cube.stl");
  std::string word;
  std::vector<float> v;
  while (in >> word) {
    if (word == "vertex") {
      for (int k = 0; k < 3; ++k) {
        float x;
        in >> x;
        v.push_back(x);
      }
      if (v.size() == 9) {
        const float normal[3] = {0, 0, 0};
        out.append(reinterpret_cast<const char*>(normal), 12);
        out.append(reinterpret_cast<const char*>(v.data()), 36);
        out.append(2, '\0');
        v.clear();
      }
    }
  }
  EXPECT_EQ(out.size(), 84u + 50u * 12u);
  EXPECT_GT(ascii.points.size(), 0u);
  return out;
}

void ExpectUnitCubeHull(const ConvexHull& hull, const Vector3& half) {
  ASSERT_EQ(hull.vertices.size(), 8u);
  EXPECT_EQ(hull.triangles.size(), 12u);
  for (const Vector3& v : hull.vertices) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::abs(v[k]), half[k], 1e-6) << v.transpose();
  }
  EXPECT_NO_THROW(CheckConvexHull(hull, "cube"));
}

ConvexHull HullOfFile(const std::string& path) {
  return BuildConvexHull(ReadMeshPoints(path).points, HullOptions{}, path).hull;
}

TEST(MeshFile, UnitCubeInEveryFormatGivesTheBoxHull) {
  const Vector3 half(0.5, 0.5, 0.5);
  ExpectUnitCubeHull(HullOfFile(kMeshes + "/unit_cube.stl"), half);
  ExpectUnitCubeHull(HullOfFile(kMeshes + "/unit_cube.obj"), half);
  // 1000 mm with <unit meter="0.001">: the unit is applied, the Z_UP axis is not.
  ExpectUnitCubeHull(HullOfFile(kMeshes + "/unit_cube_mm.dae"), half);
  TempDir dir;
  ExpectUnitCubeHull(HullOfFile(dir.Write("binary.stl", BinaryStlCube())), half);
}

TEST(MeshFile, MissingEmptyAndGarbageFilesAreErrorsNamingThePath) {
  TempDir dir;
  auto error_of = [](const std::string& path) {
    try {
      ReadMeshPoints(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string missing = dir.path() + "/missing.stl";
  EXPECT_NE(error_of(missing).find(missing + ": cannot open"), std::string::npos);
  const std::string empty = dir.Write("empty.stl", "");
  EXPECT_NE(error_of(empty).find(empty), std::string::npos);
  const std::string garbage = dir.Write("garbage.obj", "this is not a mesh\n");
  EXPECT_NE(error_of(garbage).find(garbage), std::string::npos);
}

TEST(ConvexHullBuilder, KeepsAtMostTheLimitAndReportsHowFarItLiesInside) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Vector3> sphere;
  for (int i = 0; i < 3000; ++i) sphere.push_back(Vector3(n(rng), n(rng), n(rng)).normalized());
  HullOptions options;
  options.max_vertices = 64;
  const HullResult r = BuildConvexHull(sphere, options, "sphere");
  EXPECT_GT(r.full_hull_vertices, 64);
  EXPECT_LE(r.hull.vertices.size(), 64u);
  EXPECT_NO_THROW(CheckConvexHull(r.hull, "sphere"));
  // Every kept vertex is an input point, so the hull lies inside the sphere.
  for (const Vector3& v : r.hull.vertices) EXPECT_NEAR(v.norm(), 1.0, 1e-12);
  double worst = 0.0;
  for (const Vector3& p : sphere) worst = std::max(worst, DistanceOutsideHull(r.hull, p));
  EXPECT_NEAR(r.max_deviation, worst, 1e-12);
  // 64 well-spread vertices on a unit sphere: the gaps are a few centimetres deep.
  EXPECT_GT(r.max_deviation, 0.01);
  EXPECT_LT(r.max_deviation, 0.1);
  options.max_vertices = 256;
  EXPECT_LT(BuildConvexHull(sphere, options, "sphere").max_deviation, r.max_deviation);
}

TEST(ConvexHullBuilder, FlatMeshIsGivenAThicknessAndALineIsAnError) {
  const std::vector<Vector3> square = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const HullResult r = BuildConvexHull(square, HullOptions{}, "plane");
  EXPECT_TRUE(r.flat);
  EXPECT_EQ(r.hull.vertices.size(), 8u);
  double lo = 1, hi = -1;
  for (const Vector3& v : r.hull.vertices) {
    lo = std::min(lo, v.z());
    hi = std::max(hi, v.z());
  }
  EXPECT_NEAR(hi - lo, HullOptions{}.flat_thickness, 1e-12);
  const std::vector<Vector3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_THROW(BuildConvexHull(line, HullOptions{}, "line"), InputError);
}

TEST(ConvexHullCheck, RejectsOpenInsideOutAndOutOfRangeHulls) {
  const ConvexHull cube = HullOfFile(kMeshes + "/unit_cube.stl");
  ConvexHull open = cube;
  open.triangles.pop_back();
  EXPECT_THROW(CheckConvexHull(open, "open"), InputError);
  ConvexHull flipped = cube;
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  EXPECT_THROW(CheckConvexHull(flipped, "flipped"), InputError);
  ConvexHull out_of_range = cube;
  out_of_range.triangles[3][0] = 99;
  EXPECT_THROW(CheckConvexHull(out_of_range, "range"), InputError);
  ConvexHull not_finite = cube;
  not_finite.vertices[2].x() = std::nan("");
  EXPECT_THROW(CheckConvexHull(not_finite, "nan"), InputError);
  ConvexHull dent = cube;
  dent.vertices[0] *= 0.5;  // a corner pushed in: the cube is no longer convex
  EXPECT_THROW(CheckConvexHull(dent, "dent"), InputError);
}

TEST(PackagePath, PackageRelativeAndFileUris) {
  const std::string urdf = kMeshes + "/cube_robot.urdf";
  // The URDF lies inside a folder named like the package.
  EXPECT_EQ(ResolveMeshPath("package://mcsp_test_meshes/unit_cube.stl", urdf, {}, "w"),
            kMeshes + "/unit_cube.stl");
  EXPECT_EQ(ResolveMeshPath("unit_cube.obj", urdf, {}, "w"), kMeshes + "/unit_cube.obj");
  EXPECT_EQ(ResolveMeshPath("file://" + kMeshes + "/unit_cube.obj", urdf, {}, "w"),
            kMeshes + "/unit_cube.obj");
  // From elsewhere: a search root holding the package, or an explicit mapping.
  TempDir dir;
  const std::string other = dir.Write("robot.urdf", "<robot/>");
  PackageSearch roots;
  roots.roots.push_back(std::string(MCSP_SOURCE_DIR) + "/tests/data");
  EXPECT_EQ(ResolveMeshPath("package://mcsp_test_meshes/unit_cube.stl", other, roots, "w"),
            std::string(MCSP_SOURCE_DIR) + "/tests/data/mcsp_test_meshes/unit_cube.stl");
  PackageSearch mapped;
  mapped.packages.emplace_back("herb_description", kMeshes);
  EXPECT_EQ(ResolveMeshPath("package://herb_description/unit_cube.obj", other, mapped, "w"),
            kMeshes + "/unit_cube.obj");
}

TEST(PackagePath, AnOverlongRosPackagePathIsRefusedByName) {
  const char* saved = std::getenv("ROS_PACKAGE_PATH");
  const std::string before = saved ? saved : "";
  std::string many;
  for (size_t i = 0; i <= kMaxPackagePathEntries; ++i) many += "/p" + std::to_string(i) + ":";
  setenv("ROS_PACKAGE_PATH", many.c_str(), 1);
  EXPECT_THROW(
      {
        try {
          RosPackagePath();
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("ROS_PACKAGE_PATH: more than 256"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      InputError);
  setenv("ROS_PACKAGE_PATH", ("/a:/" + std::string(kMaxPackagePathEntryLength, 'x')).c_str(), 1);
  EXPECT_THROW(RosPackagePath(), InputError);
  setenv("ROS_PACKAGE_PATH", "/a::/b:", 1);
  EXPECT_EQ(RosPackagePath(), (std::vector<std::string>{"/a", "/b"}));
  if (saved) {
    setenv("ROS_PACKAGE_PATH", before.c_str(), 1);
  } else {
    unsetenv("ROS_PACKAGE_PATH");
  }
}

TEST(PackagePath, RosPackagePathIsSearched) {
  TempDir dir;
  const std::string other = dir.Write("robot.urdf", "<robot/>");
  const std::string uri = "package://mcsp_test_meshes/unit_cube.stl";
  const char* saved = std::getenv("ROS_PACKAGE_PATH");
  const std::string before = saved ? saved : "";
  setenv("ROS_PACKAGE_PATH",
         ("/nonexistent:" + std::string(MCSP_SOURCE_DIR) + "/tests/data").c_str(), 1);
  EXPECT_EQ(ResolveMeshPath(uri, other, {}, "w"), kMeshes + "/unit_cube.stl");
  unsetenv("ROS_PACKAGE_PATH");
  try {
    ResolveMeshPath(uri, other, {}, "robot.urdf:12: link 'foot'");
    ADD_FAILURE() << "an unknown package resolved";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("robot.urdf:12: link 'foot': mesh '" + uri + "' not found"), std::string::npos)
        << m;
    EXPECT_NE(m.find("package_path"), std::string::npos) << m;
  }
  if (saved) setenv("ROS_PACKAGE_PATH", before.c_str(), 1);
}

TEST(UrdfMeshes, EachFormatScaleAndOriginBecomesAConvexShape) {
  const UrdfBodies parsed = ParseUrdfFile(kMeshes + "/cube_robot.urdf");
  ASSERT_EQ(parsed.bodies.size(), 3u);
  for (const Body& b : parsed.bodies) {
    ASSERT_EQ(b.geometries.size(), 1u) << b.name;
    EXPECT_EQ(b.geometries[0].shape, CollisionGeometry::Shape::kConvex);
    ASSERT_NE(b.geometries[0].hull, nullptr);
  }
  ExpectUnitCubeHull(*parsed.bodies[0].geometries[0].hull, Vector3(0.5, 0.5, 0.5));
  EXPECT_EQ(parsed.bodies[0].geometries[0].mesh, "package://mcsp_test_meshes/unit_cube.stl");
  // scale="0.5 1 2" and the collision origin 0.5 m up.
  ExpectUnitCubeHull(*parsed.bodies[1].geometries[0].hull, Vector3(0.25, 0.5, 1.0));
  EXPECT_NEAR(parsed.bodies[1].geometries[0].X_BG.translation().z(), 0.5, 1e-12);
  ExpectUnitCubeHull(*parsed.bodies[2].geometries[0].hull, Vector3(0.5, 0.5, 0.5));
}

TEST(UrdfMeshes, MissingMeshNamesTheUrdfLineAndThePathTried) {
  TempDir dir;
  const std::string urdf = dir.Write("arm.urdf", R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base">
    <collision>
      <geometry><box size="1 1 1"/></geometry>
    </collision>
    <collision>
      <geometry>
        <mesh filename="meshes/base.stl"/>
      </geometry>
    </collision>
  </link>
</robot>
)");
  try {
    ParseUrdfFile(urdf);
    ADD_FAILURE() << "a missing mesh was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    // The second <collision> of link 'base' is on line 7.
    EXPECT_NE(m.find(urdf + ":7: link 'base': mesh 'meshes/base.stl' not found; tried " +
                     dir.path() + "/meshes/base.stl"),
              std::string::npos)
        << m;
  }
  // The same URDF where the mesh exists but holds no triangles.
  std::system(("mkdir -p '" + dir.path() + "/meshes'").c_str());
  dir.Write("meshes/base.stl", "solid empty\nendsolid empty\n");
  try {
    ParseUrdfFile(urdf);
    ADD_FAILURE() << "an empty mesh was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(urdf + ":7: link 'base'"), std::string::npos) << e.what();
  }
}

TEST(UrdfMeshes, RecordedHullsAnswerWithoutFilesAndRefuseOthers) {
  std::vector<MeshHullRecord> record;
  const std::string urdf = kMeshes + "/cube_robot.urdf";
  UrdfOptions disk;
  disk.read_mesh = DiskMeshHulls(urdf, MeshHullOptions{}, &record);
  std::ifstream in(urdf);
  const std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const UrdfBodies from_disk = ParseUrdf(xml, "cube_robot.urdf", disk);
  ASSERT_EQ(record.size(), 3u);
  EXPECT_EQ(record[1].filename, "unit_cube.obj");
  EXPECT_EQ(record[1].scale, Vector3(0.5, 1, 2));
  EXPECT_EQ(record[1].path, kMeshes + "/unit_cube.obj");
  UrdfOptions recorded;
  recorded.read_mesh = RecordedMeshHulls(record);
  const UrdfBodies again = ParseUrdf(xml, "cube_robot.urdf", recorded);
  for (size_t b = 0; b < 3; ++b) {
    EXPECT_EQ(again.bodies[b].geometries[0].hull->vertices,
              from_disk.bodies[b].geometries[0].hull->vertices);
  }
  // Named from another URDF, the records do not apply.
  EXPECT_THROW(ParseUrdf(xml, "other.urdf", recorded), InputError);
}

}  // namespace
}  // namespace mcsp
