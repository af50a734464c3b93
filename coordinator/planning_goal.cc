#include "coordinator/planning_goal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "core/contact_equations.h"
#include "core/contact_patch.h"
#include "core/error.h"
#include "core/kinematics.h"
#include "core/reach.h"

namespace mcsp {
namespace {

double Angle(const Matrix3& a, const Matrix3& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

Matrix3 RootRotation(const Eigen::VectorXd& q) {
  return Eigen::Quaterniond(q[6], q[3], q[4], q[5]).normalized().toRotationMatrix();
}

}  // namespace

Stance StanceAt(const RobotSystem& system, const SystemConfiguration& q, double tolerance) {
  std::vector<Contact> contacts;
  for (const SurfacePair& p : system.CandidatePairs()) {
    const RecoveredPlacement r = RecoverPlacement(system.ComputeSurfaceFrameAt(p.s1, q),
                                                  system.ComputeSurfaceFrameAt(p.s2, q));
    if (r.closure_error > tolerance) continue;
    const Contact c{p, r.placement};
    const ContactPatch patch = MakeContactPatch(system, c);
    const auto on_other = ComputeBearerVerticesOnOther(system, p, r.placement);
    bool inside = true;
    for (double m : PolygonInclusionMargins(system.surface(patch.other).polygon, on_other.points)) {
      if (m < -tolerance) inside = false;
    }
    if (inside) contacts.push_back(c);
  }
  return Stance(std::move(contacts));
}

PlanningGoal::PlanningGoal(const Scenario& sc) : scenario_(sc) {
  Build(sc.start_configuration);
  CheckReachable();
}

void PlanningGoal::StartFrom(const SystemConfiguration& start) { Build(start); }

PlanningGoal::TargetSet PlanningGoal::Resolve(const std::vector<FrameTarget>& targets,
                                              const SystemConfiguration& start) const {
  const RobotSystem& sys = scenario_.system;
  TargetSet set;
  set.targets = targets;
  set.q = start;
  for (FrameTarget& t : set.targets) {
    if (!t.from_start) continue;
    // A target given from the start: a displacement of the point and a rotation of the body,
    // both in the world frame, from where the start posture holds them.
    const RobotModel& m = sys.robot(t.robot);
    RobotData d = m.MakeData();
    ForwardKinematics(m, start[static_cast<size_t>(t.robot)], &d);
    const Isometry3& X = d.X_WB[static_cast<size_t>(t.body)];
    t.p_WQ_target += X * t.p_BQ;
    if (t.R_WB_target) t.R_WB_target = *t.R_WB_target * X.linear();
    t.from_start = false;
  }
  // Move (and turn, when the target has an orientation) each free-flying root so that the
  // target body, its joints as at the start, meets its target: the queries' objective then
  // pulls an object towards the orientation the goal asks for, not back to its start.
  std::vector<bool> targeted(static_cast<size_t>(sys.num_robots()), false);
  Vector3 shift = Vector3::Zero();
  for (const FrameTarget& t : set.targets) {
    if (!HasFreeFlyer(sys.robot(t.robot).kind())) continue;
    const RobotModel& m = sys.robot(t.robot);
    RobotData d = m.MakeData();
    Eigen::VectorXd& qr = set.q[static_cast<size_t>(t.robot)];
    ForwardKinematics(m, qr, &d);
    const Isometry3 X_WR = d.X_WB[0];
    const Isometry3 X_RB = X_WR.inverse() * d.X_WB[static_cast<size_t>(t.body)];
    Matrix3 R_WR = X_WR.linear();
    if (t.R_WB_target) R_WR = *t.R_WB_target * X_RB.linear().transpose();
    qr.head<3>() = t.p_WQ_target - R_WR * (X_RB * t.p_BQ);
    const Eigen::Quaterniond quat(R_WR);
    qr[3] = quat.x();
    qr[4] = quat.y();
    qr[5] = quat.z();
    qr[6] = quat.w();
    targeted[static_cast<size_t>(t.robot)] = true;
  }
  // A fixed-base robot has no root to move: its joints reach for the target instead, so the
  // queries pull an arm's hand towards it rather than back to where it started.
  for (const FrameTarget& t : set.targets) {
    const RobotModel& m = sys.robot(t.robot);
    if (m.kind() != RobotKind::kFixedBase || m.num_joint_dofs() == 0) continue;
    ReachTarget reach;
    reach.body = t.body;
    reach.p_BQ = t.p_BQ;
    reach.p_WQ = t.p_WQ_target;
    reach.R_WB = t.R_WB_target;
    reach.rotation_scale = scenario_.options.rotation_scale;
    Eigen::VectorXd& qr = set.q[static_cast<size_t>(t.robot)];
    qr = SolveReach(m, qr, reach, ReachOptions{});
  }
  for (int r = 0; r < sys.num_robots(); ++r) {
    if (!targeted[static_cast<size_t>(r)]) continue;
    shift += set.q[static_cast<size_t>(r)].head<3>() - start[static_cast<size_t>(r)].head<3>();
    set.leaders.push_back(r);
  }
  set.start = start;
  set.followers.assign(static_cast<size_t>(sys.num_robots()), false);
  if (set.leaders.empty()) return set;
  // A robot the goal does not name goes along with the targets: otherwise the queries'
  // surface terms would pull each new foot back towards where it started.
  for (int r = 0; r < sys.num_robots(); ++r) {
    if (HasFreeFlyer(sys.robot(r).kind()) && !targeted[static_cast<size_t>(r)]) {
      set.q[static_cast<size_t>(r)].head<3>() += shift / static_cast<double>(set.leaders.size());
      set.followers[static_cast<size_t>(r)] = true;
    }
  }
  return set;
}

void PlanningGoal::Build(const SystemConfiguration& start) {
  const Scenario& sc = scenario_;
  const RobotSystem& sys = sc.system;
  q_goal_ = start;
  stages_.clear();
  for (const std::vector<FrameTarget>& stage : sc.goal.guide)
    stages_.push_back(Resolve(stage, start));
  switch (sc.goal.kind) {
    case Goal::Kind::kConfiguration:
      q_goal_ = sc.goal.configuration;
      stance_ = StanceAt(sys, q_goal_, sc.goal.contact_tolerance);
      break;
    case Goal::Kind::kStance: {
      stance_ = sc.goal.stance;
      // Move each free-flying robot by the mean displacement of its goal contacts.
      for (int r = 0; r < sys.num_robots(); ++r) {
        if (!HasFreeFlyer(sys.robot(r).kind())) continue;
        Vector3 shift = Vector3::Zero();
        int n = 0;
        for (const Contact& c : sc.goal.stance.contacts()) {
          for (int s : {c.pair.s1, c.pair.s2}) {
            if (sys.surface(s).robot != r) continue;
            // Where the goal contact puts this surface's origin: on its partner, at the
            // placement (seen from whichever side this surface is on).
            const bool first = s == c.pair.s1;
            const int other = first ? c.pair.s2 : c.pair.s1;
            const Placement p = first ? c.placement : SwappedPlacement(c.placement);
            const SurfaceFrame f = sys.ComputeSurfaceFrameAt(other, start);
            shift += f.o + p.x * f.x + p.y * f.y - sys.ComputeSurfaceFrameAt(s, start).o;
            ++n;
          }
        }
        if (n > 0) q_goal_[static_cast<size_t>(r)].head<3>() += shift / n;
      }
      break;
    }
    case Goal::Kind::kFrames:
      final_ = Resolve(sc.goal.frames, start);
      q_goal_ = final_.q;
      break;
  }
}

// The candidate pairs nearest to touching at q_goal, with their gaps: what a goal that misses
// its contacts by a little needs to be told.
std::string PlanningGoal::NearestPairs() const {
  if (scenario_.goal.kind != Goal::Kind::kConfiguration) return "";
  const RobotSystem& sys = scenario_.system;
  std::vector<std::pair<double, std::string>> gaps;
  for (const SurfacePair& p : sys.CandidatePairs()) {
    const RecoveredPlacement r = RecoverPlacement(sys.ComputeSurfaceFrameAt(p.s1, q_goal_),
                                                  sys.ComputeSurfaceFrameAt(p.s2, q_goal_));
    char line[160];
    std::snprintf(line, sizeof(line), "%s: gap %+.4f m, closure error %.4f m",
                  sys.PairName(p).c_str(), r.gap, r.closure_error);
    gaps.emplace_back(r.closure_error, line);
  }
  std::sort(gaps.begin(), gaps.end());
  std::string out;
  for (size_t k = 0; k < gaps.size() && k < 3; ++k) out += (k ? "; " : "") + gaps[k].second;
  char tol[64];
  std::snprintf(tol, sizeof(tol), "%.4f m", scenario_.goal.contact_tolerance);
  return out.empty() ? "" : " (nearest at q_goal, tolerance " + std::string(tol) + ": " + out + ")";
}

void PlanningGoal::CheckReachable() const {
  if (!stance_) return;
  const RobotSystem& sys = scenario_.system;
  const std::string where =
      (scenario_.source_file.empty() ? scenario_.name : scenario_.source_file) + ": goal: ";
  const std::string what = scenario_.goal.kind == Goal::Kind::kConfiguration
                               ? "the goal configuration's stance p_Sigma(q_goal)"
                               : "the goal stance";
  // DISTANCE is infinite between stances with different surface pairs, so a goal stance the
  // search can never hold is never reached: say so before any solve.
  for (const SurfacePair& p : scenario_.persistent) {
    if (!stance_->Contains(p))
      throw InputError(where + what + " lacks the persistent contact " + sys.PairName(p) +
                       ", which every stance keeps, so it can never be reached; give a frames "
                       "goal, or a configuration in which that pair touches");
  }
  if (stance_->size() == 0) {
    for (int r = 0; r < sys.num_robots(); ++r) {
      if (HasFreeFlyer(sys.robot(r).kind()))
        throw InputError(where + what + " has no contact, but " + sys.robot(r).name() +
                         " cannot be held without one, so it can never be reached" +
                         NearestPairs() +
                         "; move the goal so that its contacts touch, raise goal.contact_"
                         "tolerance, or give a frames goal (a target pose, with tolerances)");
    }
  }
}

double PlanningGoal::TargetsCost(const TargetSet& set, const SystemConfiguration& q) const {
  const RobotSystem& sys = scenario_.system;
  double f = 0.0;
  for (const FrameTarget& t : set.targets) {
    const RobotModel& m = sys.robot(t.robot);
    RobotData d = m.MakeData();
    ForwardKinematics(m, q[static_cast<size_t>(t.robot)], &d);
    const Isometry3& X = d.X_WB[static_cast<size_t>(t.body)];
    f += (X * t.p_BQ - t.p_WQ_target).norm();
    if (t.R_WB_target) f += scenario_.options.rotation_scale * Angle(X.linear(), *t.R_WB_target);
  }
  // The robots that follow the targets count by how far they lag behind (or run ahead of) the
  // targeted roots' displacement so far. Without the term a carried object runs ahead of its
  // carriers, and stretching is as good as a step; measured against where the followers end
  // instead, a carrier walking off alone looks like progress while its object stays behind.
  if (set.leaders.empty()) return f;
  Vector3 moved = Vector3::Zero();
  for (int r : set.leaders) {
    moved += q[static_cast<size_t>(r)].head<3>() - set.start[static_cast<size_t>(r)].head<3>();
  }
  moved /= static_cast<double>(set.leaders.size());
  for (size_t r = 0; r < set.followers.size(); ++r) {
    if (set.followers[r]) f += (q[r].head<3>() - set.start[r].head<3>() - moved).norm();
  }
  return f;
}

bool PlanningGoal::TargetsReached(const TargetSet& set, const SystemConfiguration& q) const {
  const RobotSystem& sys = scenario_.system;
  for (const FrameTarget& t : set.targets) {
    const RobotModel& m = sys.robot(t.robot);
    RobotData d = m.MakeData();
    ForwardKinematics(m, q[static_cast<size_t>(t.robot)], &d);
    const Isometry3& X = d.X_WB[static_cast<size_t>(t.body)];
    if ((X * t.p_BQ - t.p_WQ_target).norm() > t.position_tolerance) return false;
    if (t.R_WB_target && Angle(X.linear(), *t.R_WB_target) > t.orientation_tolerance) return false;
  }
  return true;
}

double PlanningGoal::Cost(const SystemConfiguration& q) const {
  if (scenario_.goal.kind == Goal::Kind::kFrames) return TargetsCost(final_, q);
  const RobotSystem& sys = scenario_.system;
  double f = 0.0;
  for (int r = 0; r < sys.num_robots(); ++r) {
    if (!HasFreeFlyer(sys.robot(r).kind())) continue;
    const Eigen::VectorXd& a = q[static_cast<size_t>(r)];
    const Eigen::VectorXd& b = q_goal_[static_cast<size_t>(r)];
    f += (a.head<3>() - b.head<3>()).norm() +
         scenario_.options.rotation_scale * Angle(RootRotation(a), RootRotation(b));
  }
  return f;
}

double PlanningGoal::Cost(const SystemConfiguration& q, int stage) const {
  if (stage >= num_stages()) return Cost(q);
  return kStagePenalty * (num_stages() - stage) +
         TargetsCost(stages_[static_cast<size_t>(stage)], q);
}

int PlanningGoal::Advance(const SystemConfiguration& q, int stage) const {
  while (stage < num_stages() && TargetsReached(stages_[static_cast<size_t>(stage)], q)) ++stage;
  return stage;
}

const SystemConfiguration& PlanningGoal::configuration(int stage) const {
  return stage < num_stages() ? stages_[static_cast<size_t>(stage)].q : q_goal_;
}

bool PlanningGoal::FramesReached(const SystemConfiguration& q) const {
  return TargetsReached(final_, q);
}

}  // namespace mcsp
