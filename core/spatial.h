// Small rotation helpers shared by kinematics and contact equations. Frames follow monogram
// notation: X_AB is the pose of frame B in frame A, p_AQ the position of Q from A's origin
// expressed in A, R_AB a rotation.
#pragma once

#include <Eigen/Geometry>

namespace mcsp {

using Isometry3 = Eigen::Isometry3d;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

// [v]x such that Skew(v) * w = v.cross(w).
inline Matrix3 Skew(const Vector3& v) {
  Matrix3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// URDF convention: R = Rz(yaw) * Ry(pitch) * Rx(roll).
inline Matrix3 RotationFromRpy(const Vector3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vector3::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Vector3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vector3::UnitX()))
      .toRotationMatrix();
}

inline Isometry3 MakeIsometry(const Matrix3& R, const Vector3& p) {
  Isometry3 X = Isometry3::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// Rotation by the vector w (axis * angle), exact exponential map.
inline Matrix3 ExpSO3(const Vector3& w) {
  const double angle = w.norm();
  if (angle < 1e-300) return Matrix3::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

}  // namespace mcsp
