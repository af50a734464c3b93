#include "solver/nlp_point.h"

#include "core/configuration.h"
#include "core/error.h"

namespace mcsp {

NlpPoint::NlpPoint(const RobotSystem& system, const NlpLayout& layout, SystemConfiguration fixed)
    : system_(system), layout_(layout), q_(std::move(fixed)) {
  MCSP_THROW_UNLESS(static_cast<int>(q_.size()) == system.num_robots(),
                    "configuration has the wrong number of robots");
  for (int r = 0; r < system.num_robots(); ++r) {
    const RobotModel& m = system.robot(r);
    CheckConfiguration(m, q_[static_cast<size_t>(r)]);
    data_.push_back(m.MakeData());
    // Fixed robots: kinematics once, here.
    ForwardKinematics(m, q_[static_cast<size_t>(r)], &data_.back());
    tangent_.push_back(TangentMap(m, q_[static_cast<size_t>(r)]));
  }
  x_ = Eigen::VectorXd::Zero(layout.num_variables);
}

void NlpPoint::Update(const Eigen::Ref<const Eigen::VectorXd>& x) {
  x_ = x;
  for (int r = 0; r < system_.num_robots(); ++r) {
    if (!layout_.IsFree(r)) continue;
    const RobotModel& m = system_.robot(r);
    Eigen::VectorXd& qr = q_[static_cast<size_t>(r)];
    qr = x.segment(layout_.q_offset[static_cast<size_t>(r)], m.nq());
    ForwardKinematics(m, qr, &data_[static_cast<size_t>(r)]);
    tangent_[static_cast<size_t>(r)] = TangentMap(m, qr);
  }
}

Placement NlpPoint::placement() const {
  if (layout_.placement_offset < 0) return Placement{};
  const int o = layout_.placement_offset;
  return Placement{x_[o], x_[o + 1], x_[o + 2]};
}

SurfaceFrame NlpPoint::frame(int surface) const {
  const Surface& s = system_.surface(surface);
  return ComputeSurfaceFrame(data(s.robot).X_WB[static_cast<size_t>(s.body)], s);
}

void NlpPoint::PointJacobianOn(int surface, const Vector3& p_B, Matrix6X* J) const {
  const Surface& s = system_.surface(surface);
  PointJacobian(system_.robot(s.robot), data(s.robot), s.body, p_B, J);
}

}  // namespace mcsp
