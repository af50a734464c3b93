#include "core/kinematics.h"

#include <algorithm>

#include "core/configuration.h"
#include "core/error.h"

namespace mcsp {
namespace {

void CheckData(const RobotModel& model, const RobotData& data) {
  MCSP_THROW_UNLESS(data.num_bodies == model.num_bodies() && data.nv == model.nv(),
                    "RobotData does not belong to robot '" + model.name() + "'");
}

// Calls f(v_index, axis_W, origin_W, type) for every moving joint between body b and the root.
template <typename F>
void ForEachMovingAncestor(const RobotModel& model, const RobotData& data, int b, F&& f) {
  for (int i = b; i > 0; i = model.body(i).parent) {
    const Joint& j = model.body(i).joint;
    if (j.type == JointType::kFixed) continue;
    const size_t s = static_cast<size_t>(i);
    f(j.v_index, data.joint_axis_W[s], data.joint_origin_W[s], j.type);
  }
}

}  // namespace

void ForwardKinematics(const RobotModel& model, const Eigen::VectorXd& q, RobotData* data) {
  CheckConfiguration(model, q);
  CheckData(model, *data);
  Isometry3& root = data->X_WB[0];
  if (HasFreeFlyer(model.kind())) {
    const Eigen::Quaterniond quat(q[6], q[3], q[4], q[5]);
    root = MakeIsometry(quat.normalized().toRotationMatrix(), q.head<3>());
  } else {
    root = model.base_placement();
  }
  for (int i = 1; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    const size_t s = static_cast<size_t>(i);
    const Isometry3 X_WJ = data->X_WB[static_cast<size_t>(b.parent)] * b.joint.X_PJ;
    switch (b.joint.type) {
      case JointType::kFixed:
        data->X_WB[s] = X_WJ;
        break;
      case JointType::kRevolute:
        data->X_WB[s] = X_WJ * Eigen::AngleAxisd(q[b.joint.q_index], b.joint.axis);
        break;
      case JointType::kPrismatic:
        data->X_WB[s] = X_WJ * Eigen::Translation3d(q[b.joint.q_index] * b.joint.axis);
        break;
    }
    data->joint_axis_W[s] = X_WJ.linear() * b.joint.axis;
    data->joint_origin_W[s] = X_WJ.translation();
  }
}

void PointJacobian(const RobotModel& model, const RobotData& data, int body, const Vector3& p_BQ,
                   Matrix6X* J) {
  CheckData(model, data);
  MCSP_THROW_UNLESS(body >= 0 && body < model.num_bodies(), "body index out of range");
  J->setZero(6, model.nv());
  const Vector3 p_WQ = data.X_WB[static_cast<size_t>(body)] * p_BQ;
  if (HasFreeFlyer(model.kind())) {
    J->block<3, 3>(0, 0).setIdentity();
    J->block<3, 3>(0, 3) = -Skew(p_WQ - data.X_WB[0].translation());
    J->block<3, 3>(3, 3).setIdentity();
  }
  ForEachMovingAncestor(model, data, body,
                        [&](int v, const Vector3& a, const Vector3& o, JointType type) {
                          if (type == JointType::kRevolute) {
                            J->block<3, 1>(0, v) = a.cross(p_WQ - o);
                            J->block<3, 1>(3, v) = a;
                          } else {
                            J->block<3, 1>(0, v) = a;
                          }
                        });
}

Vector3 CenterOfMass(const RobotModel& model, const RobotData& data) {
  CheckData(model, data);
  Vector3 sum = Vector3::Zero();
  double mass = 0.0;
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    sum += b.mass * (data.X_WB[static_cast<size_t>(i)] * b.com);
    mass += b.mass;
  }
  MCSP_THROW_UNLESS(mass > 0.0, "robot '" + model.name() + "' has no mass: no centre of mass");
  return sum / mass;
}

void CenterOfMassJacobian(const RobotModel& model, const RobotData& data, Matrix3X* J) {
  CheckData(model, data);
  MCSP_THROW_UNLESS(model.total_mass() > 0.0,
                    "robot '" + model.name() + "' has no mass: no centre of mass");
  J->setZero(3, model.nv());
  Matrix6X Jb;
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    if (b.mass == 0.0) continue;
    PointJacobian(model, data, i, b.com, &Jb);
    *J += (b.mass / model.total_mass()) * Jb.topRows<3>();
  }
}

Eigen::VectorXd GravityGeneralizedForces(const RobotModel& model, const RobotData& data,
                                         const Vector3& gravity) {
  CheckData(model, data);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(model.nv());
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    if (b.mass == 0.0) continue;
    Wrench w;
    w << -b.mass * gravity, Vector3::Zero();
    AddWrenchGeneralizedForces(model, data, i, b.com, w, &g);
  }
  return g;
}

void AddWrenchGeneralizedForces(const RobotModel& model, const RobotData& data, int body,
                                const Vector3& p_BQ, const Wrench& w, Eigen::VectorXd* tau) {
  CheckData(model, data);
  MCSP_THROW_UNLESS(tau->size() == model.nv(), "generalized force vector has the wrong size");
  const Vector3 p_WQ = data.X_WB[static_cast<size_t>(body)] * p_BQ;
  const Vector3 f = w.head<3>();
  const Vector3 m = w.tail<3>();
  if (HasFreeFlyer(model.kind())) {
    tau->segment<3>(0) += f;
    tau->segment<3>(3) += m + (p_WQ - data.X_WB[0].translation()).cross(f);
  }
  ForEachMovingAncestor(model, data, body,
                        [&](int v, const Vector3& a, const Vector3& o, JointType type) {
                          if (type == JointType::kRevolute) {
                            (*tau)[v] += a.dot(m + (p_WQ - o).cross(f));
                          } else {
                            (*tau)[v] += a.dot(f);
                          }
                        });
}

void AddWrenchGeneralizedForcesDerivative(const RobotModel& model, const RobotData& data, int body,
                                          const Vector3& p_BQ, const Wrench& w,
                                          Eigen::MatrixXd* D) {
  CheckData(model, data);
  MCSP_THROW_UNLESS(D->rows() == model.nv() && D->cols() == model.nv(),
                    "generalized force derivative has the wrong size");
  const Vector3 p = data.X_WB[static_cast<size_t>(body)] * p_BQ;
  const Vector3 f = w.head<3>();
  const Vector3 m = w.tail<3>();
  // The moving joints between the root and the body, root first: a chain, so an earlier entry
  // is an ancestor of a later one.
  struct PathJoint {
    int v;
    Vector3 a, o;
    JointType type;
  };
  PathJoint path[64];
  int n = 0;
  ForEachMovingAncestor(model, data, body,
                        [&](int v, const Vector3& a, const Vector3& o, JointType type) {
                          MCSP_THROW_UNLESS(n < 64, "kinematic chain deeper than 64 joints");
                          path[n++] = PathJoint{v, a, o, type};
                        });
  std::reverse(path, path + n);
  // Motion of the point Q caused by a unit step of path joint i.
  auto point_motion = [&](const PathJoint& i) {
    return i.type == JointType::kRevolute ? Vector3(i.a.cross(p - i.o)) : i.a;
  };
  // Joint rows.
  for (int jj = 0; jj < n; ++jj) {
    const PathJoint& j = path[jj];
    const Vector3 lever = p - j.o;
    const Vector3 load = m + lever.cross(f);  // moment about o_j
    // A rotation e about any point turns a_j and the lever together (free-flyer angular and
    // revolute ancestors, j itself included).
    auto turned = [&](const Vector3& e) {
      if (j.type == JointType::kRevolute)
        return e.cross(j.a).dot(load) + j.a.dot(e.cross(lever).cross(f));
      return e.cross(j.a).dot(f);
    };
    if (HasFreeFlyer(model.kind())) {
      for (int k = 0; k < 3; ++k) (*D)(j.v, 3 + k) += turned(Vector3::Unit(k));
    }
    for (int ii = 0; ii < n; ++ii) {
      const PathJoint& i = path[ii];
      if (ii <= jj) {
        if (i.type == JointType::kRevolute) (*D)(j.v, i.v) += turned(i.a);
      } else if (j.type == JointType::kRevolute) {
        // A descendant joint moves only the point.
        (*D)(j.v, i.v) += j.a.dot(point_motion(i).cross(f));
      }
    }
  }
  // Free-flyer rows: force f (constant) and moment m + (p - p0) x f about the root origin.
  if (HasFreeFlyer(model.kind())) {
    const Vector3 r = p - data.X_WB[0].translation();
    for (int k = 0; k < 3; ++k) D->block<3, 1>(3, 3 + k) += Vector3::Unit(k).cross(r).cross(f);
    for (int ii = 0; ii < n; ++ii) D->block<3, 1>(3, path[ii].v) += point_motion(path[ii]).cross(f);
  }
}

Eigen::MatrixXd GravityGeneralizedForcesDerivative(const RobotModel& model, const RobotData& data,
                                                   const Vector3& gravity) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(model.nv(), model.nv());
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    if (b.mass == 0.0) continue;
    Wrench w;
    w << -b.mass * gravity, Vector3::Zero();
    AddWrenchGeneralizedForcesDerivative(model, data, i, b.com, w, &D);
  }
  return D;
}

}  // namespace mcsp
