#include "core/quasi_static_motion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>

#include "core/contact_component.h"
#include "core/error.h"
#include "core/kinematics.h"
#include "core/robot_kind.h"

namespace mcsp {
namespace {

void CheckPositive(double v, const char* field, double upper) {
  MCSP_THROW_UNLESS(std::isfinite(v) && v > 0.0 && v <= upper,
                    std::string("motion option ") + field + " must be in (0, " +
                        std::to_string(upper) + "], got " + std::to_string(v));
}

MotionSample StepSample(const PlanStep& step) {
  MotionSample s;
  s.phase = MotionPhase::kStep;
  s.q = step.q;
  s.geometry = step.geometry;
  s.force_stance = step.force_stance;
  s.forces = step.forces;
  return s;
}

// The one contact of `closed` whose pair `held` lacks, if any; more than one is no plan step.
std::optional<Contact> MovingContact(const RobotSystem& system, const Stance& closed,
                                     const Stance& held, int step) {
  std::optional<Contact> moving;
  for (const Contact& c : closed.contacts()) {
    if (held.Contains(c.pair)) continue;
    MCSP_THROW_UNLESS(!moving,
                      "plan step " + std::to_string(step) + ": more than one contact changes (" +
                          system.PairName(moving->pair) + ", " + system.PairName(c.pair) + ")");
    moving = c;
  }
  return moving;
}

Eigen::Quaterniond RootRotation(const Eigen::VectorXd& q) {
  return Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized();
}

}  // namespace

void CheckMotionOptions(const MotionOptions& o, double collision_margin) {
  CheckPositive(o.clearance, "clearance", 1.0);
  MCSP_THROW_UNLESS(o.clearance > collision_margin,
                    "motion option clearance (" + std::to_string(o.clearance) +
                        " m) must exceed the collision margin (" +
                        std::to_string(collision_margin) + " m) the samples keep");
  CheckPositive(o.max_joint_step, "max_joint_step", 1.0);
  CheckPositive(o.max_body_step, "max_body_step", 1.0);
  MCSP_THROW_UNLESS(std::isfinite(o.swing_rise) && o.swing_rise >= 0.0 && o.swing_rise <= 2.0,
                    "motion option swing_rise must be in [0, 2]");
  MCSP_THROW_UNLESS(o.max_samples >= 2 && o.max_samples <= 100000,
                    "motion option max_samples must be in [2, 100000]");
  MCSP_THROW_UNLESS(o.max_bisections >= 0 && o.max_bisections <= 20,
                    "motion option max_bisections must be in [0, 20]");
  CheckPositive(o.joint_speed, "joint_speed", 1e3);
  CheckPositive(o.base_speed, "base_speed", 1e3);
  CheckPositive(o.base_turn, "base_turn", 1e3);
  for (double w : {o.weights.joint, o.weights.base_position, o.weights.base_orientation,
                   o.weights.surface_position}) {
    MCSP_THROW_UNLESS(std::isfinite(w) && w >= 0.0 && w <= 1e6,
                      "motion option weights must be in [0, 1e6]");
  }
}

std::vector<TransitionProblem> TransitionsOf(const RobotSystem& system, const Plan& plan) {
  std::vector<TransitionProblem> out;
  for (size_t i = 1; i < plan.steps.size(); ++i) {
    const PlanStep& from = plan.steps[i - 1];
    const PlanStep& to = plan.steps[i];
    const int step = static_cast<int>(i);
    MCSP_THROW_UNLESS(
        from.q.size() == static_cast<size_t>(system.num_robots()) && to.q.size() == from.q.size(),
        "plan step " + std::to_string(step) + ": one configuration per robot needed");
    TransitionProblem t;
    t.from_step = step - 1;
    t.to_step = step;
    t.stance = from.stance;
    for (const Contact& c : t.stance.contacts()) {
      MCSP_THROW_UNLESS(to.geometry.Contains(c.pair),
                        "plan step " + std::to_string(step) + ": contact " +
                            system.PairName(c.pair) +
                            " of the previous stance is not closed at its posture");
    }
    t.lift_off = MovingContact(system, from.geometry, t.stance, step - 1);
    t.approach = MovingContact(system, to.geometry, t.stance, step);
    Stance linked = t.stance;
    if (t.lift_off) linked = linked.With(*t.lift_off);
    if (t.approach && !linked.Contains(t.approach->pair)) linked = linked.With(*t.approach);
    std::set<int> moving;
    for (int r = 0; r < system.num_robots(); ++r) {
      if (system.robot(r).kind() == RobotKind::kEnvironment) continue;
      const Eigen::VectorXd& a = from.q[static_cast<size_t>(r)];
      const Eigen::VectorXd& b = to.q[static_cast<size_t>(r)];
      if (a.size() != b.size() || a != b) {
        for (int m : ComponentOf(system, linked, r)) moving.insert(m);
      }
    }
    t.component.assign(moving.begin(), moving.end());
    t.from = StepSample(from);
    t.to = StepSample(to);
    out.push_back(std::move(t));
  }
  return out;
}

SystemConfiguration InterpolateConfiguration(const RobotSystem& system,
                                             const SystemConfiguration& a,
                                             const SystemConfiguration& b, double s) {
  SystemConfiguration out = a;
  for (int r = 0; r < system.num_robots(); ++r) {
    const size_t i = static_cast<size_t>(r);
    out[i] = (1.0 - s) * a[i] + s * b[i];
    if (HasFreeFlyer(system.robot(r).kind()) && a[i].size() >= 7) {
      const Eigen::Quaterniond qs = RootRotation(a[i]).slerp(s, RootRotation(b[i]));
      out[i].segment<4>(3) << qs.x(), qs.y(), qs.z(), qs.w();
    }
  }
  return out;
}

MotionStep MeasureStep(const RobotSystem& system, const SystemConfiguration& a,
                       const SystemConfiguration& b) {
  MotionStep step;
  for (int r = 0; r < system.num_robots(); ++r) {
    const RobotModel& m = system.robot(r);
    const size_t i = static_cast<size_t>(r);
    if (m.kind() == RobotKind::kEnvironment || a[i] == b[i]) continue;
    const int j0 = m.joint_q_offset();
    if (m.nq() > j0) {
      step.joint = std::max(
          step.joint, (a[i].tail(m.nq() - j0) - b[i].tail(m.nq() - j0)).cwiseAbs().maxCoeff());
    }
    if (HasFreeFlyer(m.kind())) {
      step.joint = std::max(step.joint, RootRotation(a[i]).angularDistance(RootRotation(b[i])));
    }
    RobotData da = m.MakeData(), db = m.MakeData();
    ForwardKinematics(m, a[i], &da);
    ForwardKinematics(m, b[i], &db);
    for (int k = 0; k < m.num_bodies(); ++k) {
      const size_t kk = static_cast<size_t>(k);
      step.body =
          std::max(step.body, (da.X_WB[kk].translation() - db.X_WB[kk].translation()).norm());
    }
  }
  return step;
}

bool WithinStepBounds(const MotionStep& step, const MotionOptions& options) {
  return step.joint <= options.max_joint_step && step.body <= options.max_body_step;
}

double IntervalDuration(const RobotSystem& system, const SystemConfiguration& a,
                        const SystemConfiguration& b, const MotionOptions& options) {
  double t = 0.0;
  for (int r = 0; r < system.num_robots(); ++r) {
    const RobotModel& m = system.robot(r);
    const size_t i = static_cast<size_t>(r);
    if (m.kind() == RobotKind::kEnvironment || a[i] == b[i]) continue;
    for (int body : m.moving_joint_bodies()) {
      const Joint& j = m.body(body).joint;
      const double limit = j.limits.velocity;
      const double speed = std::isfinite(limit) && limit > 0.0 ? limit : options.joint_speed;
      const double change = std::abs(a[i][j.q_index] - b[i][j.q_index]);
      t = std::max(t, change / speed);
    }
    if (HasFreeFlyer(m.kind())) {
      t = std::max(t, (a[i].head<3>() - b[i].head<3>()).norm() / options.base_speed);
      t = std::max(t, RootRotation(a[i]).angularDistance(RootRotation(b[i])) / options.base_turn);
    }
  }
  return t;
}

void AssignTimes(const RobotSystem& system, const MotionOptions& options,
                 std::vector<TransitionMotion>* motions) {
  double t = 0.0;
  const SystemConfiguration* previous = nullptr;
  for (TransitionMotion& m : *motions) {
    for (MotionSample& s : m.samples) {
      if (previous) t += IntervalDuration(system, *previous, s.q, options);
      s.time_s = t;
      previous = &s.q;
    }
  }
}

}  // namespace mcsp
