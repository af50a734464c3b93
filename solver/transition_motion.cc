#include "solver/transition_motion.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace mcsp {
namespace {

std::string Describe(const InverseStanceResult& r) {
  std::string s = ToString(r.status);
  if (!r.message.empty()) s += ": " + r.message;
  return s;
}

}  // namespace

TransitionMotionBuilder::TransitionMotionBuilder(const RobotSystem& system,
                                                 TransitionProblem problem,
                                                 const MotionOptions& options)
    : system_(system), problem_(std::move(problem)), options_(options) {
  motion_.from_step = problem_.from_step;
  motion_.to_step = problem_.to_step;
  // Each lift-off sample rises by at most a body step (the surface's body moves that much).
  lift_steps_ =
      std::max(1, static_cast<int>(std::ceil(options_.clearance / options_.max_body_step - 1e-9)));
  if (problem_.component.empty()) {
    // Nothing moves: the two postures are the motion.
    path_ = {Node{problem_.from, 0}, Node{problem_.to, 0}};
    Finish();
    return;
  }
  Plan();
}

InverseStanceQuery TransitionMotionBuilder::Projection(
    const SystemConfiguration& warm, const SystemConfiguration& goal,
    const std::optional<ContactClearance>& clearance) const {
  InverseStanceQuery q;
  q.type = QueryType::kType1;
  q.stance = problem_.stance;
  q.component = problem_.component;
  q.warm_start = warm;
  q.goal = goal;
  q.weights = options_.weights;
  q.clearance = clearance;
  return q;
}

MotionSample TransitionMotionBuilder::SampleOf(
    const InverseStanceResult& r, MotionPhase phase,
    const std::optional<ContactClearance>& clearance) const {
  MotionSample s;
  s.phase = phase;
  s.q = r.q;
  s.geometry = r.geometry;
  s.force_stance = r.force_stance;
  s.forces = r.forces;
  s.clearance = clearance;
  // Contacts of robots that do not move keep the forces they had at the step the motion
  // leaves (the solve only found forces for the component's contacts).
  const std::vector<int>& comp = problem_.component;
  auto moves = [&](int robot) { return std::find(comp.begin(), comp.end(), robot) != comp.end(); };
  const Stance& before = problem_.from.force_stance;
  for (size_t k = 0; k < s.force_stance.size(); ++k) {
    const Contact& c = s.force_stance.contacts()[k];
    if (moves(c.pair.r1) || moves(c.pair.r2)) continue;
    for (size_t j = 0; j < before.size(); ++j) {
      if (before.contacts()[j].pair == c.pair) s.forces[k] = problem_.from.forces[j];
    }
  }
  return s;
}

double TransitionMotionBuilder::Gap(const MotionSample& s, MotionPhase phase) const {
  if (s.phase == phase && s.clearance) return s.clearance->gap;
  return 0.0;  // the step's own posture, the contact closed
}

void TransitionMotionBuilder::Fail(InverseStanceStatus status, const std::string& message) {
  motion_.status = status;
  motion_.message = message;
  motion_.samples.clear();
  pending_.clear();
  asks_.clear();
  stage_ = Stage::kDone;
}

void TransitionMotionBuilder::Finish() {
  motion_.samples.clear();
  for (const Node& n : path_) motion_.samples.push_back(n.sample);
  std::vector<TransitionMotion> alone{motion_};
  AssignTimes(system_, options_, &alone);
  motion_ = alone.front();
  motion_.status = InverseStanceStatus::kSolved;
  pending_.clear();
  asks_.clear();
  stage_ = Stage::kDone;
}

void TransitionMotionBuilder::Plan() {
  pending_.clear();
  asks_.clear();
  // Each stage either asks something or hands on to the next.
  if (stage_ == Stage::kEnds) PlanEnds();
  if (stage_ == Stage::kTransfer && pending_.empty()) PlanTransfer();
  if (stage_ == Stage::kRefine && pending_.empty()) PlanRefinement();
}

void TransitionMotionBuilder::PlanEnds() {
  auto ask = [&](const std::optional<Contact>& moving, const std::vector<MotionSample>& done,
                 const MotionSample& step, MotionPhase phase) {
    if (!moving || static_cast<int>(done.size()) >= lift_steps_) return;
    ContactClearance h;
    h.pair = moving->pair;
    h.placement = moving->placement;
    h.gap = options_.clearance * static_cast<double>(done.size() + 1) / lift_steps_;
    const SystemConfiguration& warm = done.empty() ? step.q : done.back().q;
    pending_.push_back(Projection(warm, step.q, h));
    asks_.push_back(Ask{phase, h, 0});
  };
  ask(problem_.lift_off, lift_, problem_.from, MotionPhase::kLiftOff);
  ask(problem_.approach, land_, problem_.to, MotionPhase::kApproach);
  if (pending_.empty()) stage_ = Stage::kTransfer;
}

void TransitionMotionBuilder::PlanTransfer() {
  path_.clear();
  path_.push_back(Node{problem_.from, 0});
  for (const MotionSample& s : lift_) path_.push_back(Node{s, 0});
  const size_t a = path_.size() - 1;
  for (auto it = land_.rbegin(); it != land_.rend(); ++it) path_.push_back(Node{*it, 0});
  path_.push_back(Node{problem_.to, 0});
  const SystemConfiguration& qa = path_[a].sample.q;
  const SystemConfiguration& qb = path_[a + 1].sample.q;
  const MotionStep d = MeasureStep(system_, qa, qb);
  const double intervals =
      std::max(d.joint / options_.max_joint_step, d.body / options_.max_body_step);
  const int n = std::max(1, static_cast<int>(std::ceil(intervals - 1e-9)));
  if (n + static_cast<int>(path_.size()) - 1 > options_.max_samples) {
    Fail(InverseStanceStatus::kIterationLimit, "the transfer needs " + std::to_string(n) +
                                                   " samples, more than max_samples (" +
                                                   std::to_string(options_.max_samples) + ")");
    return;
  }
  transfer_round_ = n > 1;
  for (int k = 1; k < n; ++k) {
    const SystemConfiguration q =
        InterpolateConfiguration(system_, qa, qb, static_cast<double>(k) / n);
    pending_.push_back(Projection(q, q, std::nullopt));
    asks_.push_back(Ask{MotionPhase::kTransfer, std::nullopt, a});
  }
  stage_ = Stage::kRefine;
}

void TransitionMotionBuilder::PlanRefinement() {
  const size_t last = path_.size() - 1;
  auto side = [&](size_t k) {
    const MotionPhase p = path_[k].sample.phase;
    if (p == MotionPhase::kLiftOff || (k == 0 && problem_.lift_off)) return MotionPhase::kLiftOff;
    if (p == MotionPhase::kApproach || (k == last && problem_.approach))
      return MotionPhase::kApproach;
    return MotionPhase::kTransfer;
  };
  for (size_t k = 0; k + 1 < path_.size(); ++k) {
    const MotionSample& a = path_[k].sample;
    const MotionSample& b = path_[k + 1].sample;
    const MotionStep d = MeasureStep(system_, a.q, b.q);
    if (WithinStepBounds(d, options_)) continue;
    if (path_[k].bisections >= options_.max_bisections) {
      std::ostringstream m;
      m << "samples " << k << " and " << k + 1 << " stay " << d.joint << " rad and " << d.body
        << " m apart after " << options_.max_bisections << " bisections (the projection "
        << "jumps: no continuous motion found there)";
      Fail(InverseStanceStatus::kIterationLimit, m.str());
      return;
    }
    if (path_.size() + pending_.size() + 1 > static_cast<size_t>(options_.max_samples)) {
      Fail(InverseStanceStatus::kIterationLimit,
           "more than max_samples (" + std::to_string(options_.max_samples) + ") samples needed");
      return;
    }
    const MotionPhase phase = side(k) == side(k + 1) ? side(k) : MotionPhase::kTransfer;
    std::optional<ContactClearance> h;
    if (phase != MotionPhase::kTransfer) {
      const Contact& c = phase == MotionPhase::kLiftOff ? *problem_.lift_off : *problem_.approach;
      h = ContactClearance{c.pair, c.placement, 0.5 * (Gap(a, phase) + Gap(b, phase))};
    }
    const SystemConfiguration q = InterpolateConfiguration(system_, a.q, b.q, 0.5);
    pending_.push_back(Projection(q, q, h));
    asks_.push_back(Ask{phase, h, k});
  }
  if (pending_.empty()) Finish();
}

void TransitionMotionBuilder::Take(const std::vector<InverseStanceResult>& results) {
  MCSP_THROW_UNLESS(results.size() == pending_.size(),
                    "TransitionMotionBuilder: one result per pending query needed");
  for (const InverseStanceResult& r : results) {
    ++motion_.solves;
    motion_.solve_time_s += r.solve_time_s;
  }
  switch (stage_) {
    case Stage::kEnds:
      for (size_t i = 0; i < results.size(); ++i) {
        const Ask& a = asks_[i];
        const bool lift = a.phase == MotionPhase::kLiftOff;
        if (!results[i].solved()) {
          std::ostringstream m;
          m << (lift ? "lift-off" : "approach") << " at " << a.clearance->gap
            << " m: " << Describe(results[i]);
          Fail(results[i].status, m.str());
          return;
        }
        (lift ? lift_ : land_).push_back(SampleOf(results[i], a.phase, a.clearance));
      }
      break;
    case Stage::kRefine:
      if (transfer_round_) {
        // The transfer's samples, in order after one index; one that found no posture is
        // left out, and the refinement halves the longer interval it leaves.
        transfer_round_ = false;
        size_t at = asks_.empty() ? 0 : asks_.front().after + 1;
        for (size_t i = 0; i < results.size(); ++i) {
          if (!results[i].solved()) continue;
          path_.insert(path_.begin() + static_cast<std::ptrdiff_t>(at++),
                       Node{SampleOf(results[i], asks_[i].phase, asks_[i].clearance), 0});
        }
        break;
      }
      for (size_t i = 0; i < results.size(); ++i) {
        if (!results[i].solved()) {
          std::ostringstream m;
          m << "between samples " << asks_[i].after << " and " << asks_[i].after + 1 << " ("
            << ToString(asks_[i].phase) << "): " << Describe(results[i]);
          Fail(results[i].status, m.str());
          return;
        }
      }
      // One midpoint per interval, in index order: insert from the back so that the earlier
      // indices stay valid.
      for (size_t i = results.size(); i-- > 0;) {
        const Ask& a = asks_[i];
        Node& left = path_[a.after];
        const Node mid{SampleOf(results[i], a.phase, a.clearance), ++left.bisections};
        path_.insert(path_.begin() + static_cast<std::ptrdiff_t>(a.after + 1), mid);
      }
      break;
    case Stage::kTransfer:
    case Stage::kDone:
      break;
  }
  Plan();
}

}  // namespace mcsp
