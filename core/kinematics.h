// Kinematics of one robot: forward kinematics of every body, point Jacobians, centre of mass and
// its Jacobian, gravity generalized forces g(q), and J(q)^T w for a wrench w. Functions take the
// model and inputs first and write into RobotData or output arguments last.
//
// Jacobians are taken with respect to the tangent vector v (robot_model.h): J * v is the
// velocity produced by v. Multiply by TangentMap(model, q) for the coordinates of q.
// Six-row Jacobians and wrenches are (linear; angular), in world axes.
#pragma once

#include <Eigen/Core>

#include "core/robot_model.h"

namespace mcsp {

using Wrench = Eigen::Matrix<double, 6, 1>;  // (force; torque) in world axes, about the point
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

inline const Vector3 kStandardGravity(0.0, 0.0, -9.81);

// Fills data->X_WB and the joint axes and origins for configuration q.
void ForwardKinematics(const RobotModel& model, const Eigen::VectorXd& q, RobotData* data);

// Jacobian of the point Q fixed on body b at p_BQ (body frame): rows 0-2 map v to the velocity
// of Q, rows 3-5 to the angular velocity of the body. J is resized to 6 x nv.
void PointJacobian(const RobotModel& model, const RobotData& data, int body, const Vector3& p_BQ,
                   Matrix6X* J);

Vector3 CenterOfMass(const RobotModel& model, const RobotData& data);
// 3 x nv Jacobian of CenterOfMass.
void CenterOfMassJacobian(const RobotModel& model, const RobotData& data, Matrix3X* J);

// g(q) = -sum_i J_com_i^T m_i gravity: the generalized forces that actuators and contact
// wrenches must supply to hold q still, so that static equilibrium reads
//   tau + sum_k J_k^T w_k = g(q),   with tau = 0 on the free-flyer rows.
Eigen::VectorXd GravityGeneralizedForces(const RobotModel& model, const RobotData& data,
                                         const Vector3& gravity = kStandardGravity);

// tau += J(q)^T w, for a wrench w applied at point Q (p_BQ on body b), computed without forming
// J. tau must have size nv.
void AddWrenchGeneralizedForces(const RobotModel& model, const RobotData& data, int body,
                                const Vector3& p_BQ, const Wrench& w, Eigen::VectorXd* tau);

// D += d(J(q)^T w)/dv for a wrench w fixed in world axes, applied at the point Q (p_BQ on body
// b): the second-order term the torque and equilibrium constraints need. D must be nv x nv;
// row i is generalized force i, column k the tangent direction k.
void AddWrenchGeneralizedForcesDerivative(const RobotModel& model, const RobotData& data, int body,
                                          const Vector3& p_BQ, const Wrench& w, Eigen::MatrixXd* D);

// dg(q)/dv, nv x nv.
Eigen::MatrixXd GravityGeneralizedForcesDerivative(const RobotModel& model, const RobotData& data,
                                                   const Vector3& gravity = kStandardGravity);

}  // namespace mcsp
