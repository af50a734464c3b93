#include "core/motion_validator.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/contact_patch.h"
#include "core/error.h"
#include "core/kinematics.h"

namespace mcsp {
namespace {

class Failures {
 public:
  explicit Failures(MotionValidationReport* report) : report_(report) {}
  void Add(size_t sample, const MotionSample& s, const std::string& what) {
    std::ostringstream line;
    line << "sample " << sample << " (" << ToString(s.phase) << "): " << what;
    report_->failures.push_back(line.str());
    report_->ok = false;
  }

 private:
  MotionValidationReport* report_;
};

// The residual of the moving pair's contact equations once s1's body is moved the gap back
// onto s2 along s2's inward normal: zero when s1 is parallel to s2 and `gap` in front of it at
// the placement.
double ClearanceResidual(const RobotSystem& system, const ContactClearance& h,
                         const SystemConfiguration& q) {
  const Surface& a = system.surface(h.pair.s1);
  const Surface& b = system.surface(h.pair.s2);
  RobotData da = system.robot(a.robot).MakeData();
  RobotData db = system.robot(b.robot).MakeData();
  ForwardKinematics(system.robot(a.robot), q[static_cast<size_t>(a.robot)], &da);
  ForwardKinematics(system.robot(b.robot), q[static_cast<size_t>(b.robot)], &db);
  const Isometry3& X_W2 = db.X_WB[static_cast<size_t>(b.body)];
  Isometry3 X_W1 = da.X_WB[static_cast<size_t>(a.body)];
  const ContactSides sides = ResolveContactSides(system, h.pair, h.placement);
  X_W1.translation() += h.gap * (X_W2.linear() * sides.s2.frame_B.z);
  return ContactResidualOf(system, Contact{h.pair, h.placement}, X_W1, X_W2).cwiseAbs().maxCoeff();
}

int PhaseRank(MotionPhase p) {
  switch (p) {
    case MotionPhase::kStep:
      return 0;
    case MotionPhase::kLiftOff:
      return 1;
    case MotionPhase::kTransfer:
      return 2;
    case MotionPhase::kApproach:
      return 3;
  }
  return 4;
}

}  // namespace

MotionValidationReport ValidateMotion(const RobotSystem& system, const MotionValidationInput& in,
                                      const ValidationTolerances& tol) {
  MCSP_THROW_UNLESS(in.transition && in.motion && in.options, "ValidateMotion: input missing");
  const TransitionProblem& t = *in.transition;
  const std::vector<MotionSample>& samples = in.motion->samples;
  MotionValidationReport report;
  report.samples = static_cast<int>(samples.size());
  report.worst.min_distance = std::numeric_limits<double>::infinity();
  Failures fail(&report);
  if (samples.size() < 2) {
    report.ok = false;
    report.failures.push_back("fewer than two samples: the motion does not join its steps");
    return report;
  }
  if (samples.front().q != t.from.q)
    fail.Add(0, samples.front(), "not step " + std::to_string(t.from_step) + "'s posture");
  if (samples.back().q != t.to.q) {
    fail.Add(samples.size() - 1, samples.back(),
             "not step " + std::to_string(t.to_step) + "'s posture");
  }
  const double step_slack = 1.0 + 1e-9;
  for (size_t k = 0; k < samples.size(); ++k) {
    const MotionSample& s = samples[k];
    if (s.q.size() != static_cast<size_t>(system.num_robots())) {
      fail.Add(k, s, "one configuration per robot needed");
      continue;
    }
    for (const Contact& c : t.stance.contacts()) {
      if (!s.geometry.Contains(c.pair)) fail.Add(k, s, system.PairName(c.pair) + " not closed");
    }
    for (int r = 0; r < system.num_robots(); ++r) {
      const bool moves = std::find(t.component.begin(), t.component.end(), r) != t.component.end();
      if (!moves && s.q[static_cast<size_t>(r)] != t.from.q[static_cast<size_t>(r)])
        fail.Add(k, s, "robot " + system.robot(r).name() + " moves outside the transition");
    }
    // A lift-off or approach sample's moving pair is exempt from collisions as in contact:
    // the clearance holds its surfaces parallel and apart (checked below).
    Stance exempt = s.geometry;
    if (s.clearance && !exempt.Contains(s.clearance->pair) &&
        (s.phase == MotionPhase::kLiftOff || s.phase == MotionPhase::kApproach))
      exempt = exempt.With(Contact{s.clearance->pair, s.clearance->placement});
    ValidationInput v;
    v.geometry = &s.geometry;
    v.collision_exempt = &exempt;
    v.forces = &s.force_stance;
    v.contact_forces = &s.forces;
    v.q = &s.q;
    v.collisions = in.collisions;
    v.collision_margin = in.collision_margin;
    const ValidationReport r = Validate(system, v, tol);
    MergeWorst(r, &report.worst);
    for (const std::string& f : r.failures) fail.Add(k, s, f);

    const bool moving_phase = s.phase == MotionPhase::kLiftOff || s.phase == MotionPhase::kApproach;
    if (moving_phase) {
      const std::optional<Contact>& c = s.phase == MotionPhase::kLiftOff ? t.lift_off : t.approach;
      if (!c || !s.clearance || !(s.clearance->pair == c->pair)) {
        fail.Add(k, s, "no clearance of the moving contact");
      } else {
        const ContactClearance& h = *s.clearance;
        const double dp = std::max({std::abs(h.placement.x - c->placement.x),
                                    std::abs(h.placement.y - c->placement.y),
                                    std::abs(h.placement.theta - c->placement.theta)});
        if (dp > tol.contact) fail.Add(k, s, "clearance not over the contact's placement");
        if (!(h.gap >= 0.0 && h.gap <= in.options->clearance + tol.contact))
          fail.Add(k, s, "gap " + std::to_string(h.gap) + " m outside [0, clearance]");
        const double residual = ClearanceResidual(system, h, s.q);
        report.max_clearance_residual = std::max(report.max_clearance_residual, residual);
        if (!(residual <= tol.contact)) {
          std::ostringstream m;
          m << "moving surface off its clearance by " << residual << " (tolerance " << tol.contact
            << ")";
          fail.Add(k, s, m.str());
        }
      }
    } else if (s.clearance) {
      fail.Add(k, s, "a clearance outside lift-off and approach");
    }
    if (k == 0) continue;
    const MotionSample& p = samples[k - 1];
    if (PhaseRank(s.phase) < PhaseRank(p.phase) && k + 1 != samples.size())
      fail.Add(k, s, std::string("after a ") + ToString(p.phase) + " sample");
    if ((s.phase == MotionPhase::kStep) != (k + 1 == samples.size()))
      fail.Add(k, s, "a step sample inside the motion");
    if (!(s.time_s >= p.time_s)) fail.Add(k, s, "time runs backwards");
    if (p.q.size() != s.q.size()) continue;
    const MotionStep d = MeasureStep(system, p.q, s.q);
    report.largest_step.joint = std::max(report.largest_step.joint, d.joint);
    report.largest_step.body = std::max(report.largest_step.body, d.body);
    if (d.joint > in.options->max_joint_step * step_slack ||
        d.body > in.options->max_body_step * step_slack) {
      std::ostringstream m;
      m << "step from the previous sample too long: joint " << d.joint << " rad (bound "
        << in.options->max_joint_step << "), body " << d.body << " m (bound "
        << in.options->max_body_step << ")";
      fail.Add(k, s, m.str());
    }
  }
  if (samples.front().phase != MotionPhase::kStep)
    fail.Add(0, samples.front(), "the first sample is not a step");
  return report;
}

}  // namespace mcsp
