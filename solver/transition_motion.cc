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
  q.to_convergence = true;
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

void TransitionMotionBuilder::Stop() {
  pending_.clear();
  asks_.clear();
  retry_queries_.clear();
  retry_asks_.clear();
  stage_ = Stage::kDone;
}

void TransitionMotionBuilder::Fail(InverseStanceStatus status, const std::string& message) {
  motion_.status = status;
  motion_.message = message;
  motion_.samples.clear();
  Stop();
}

void TransitionMotionBuilder::Finish() {
  motion_.status = InverseStanceStatus::kSolved;
  motion_.samples.clear();
  for (const Node& n : path_) motion_.samples.push_back(n.sample);
  Stop();
}

void TransitionMotionBuilder::Plan() {
  pending_.clear();
  asks_.clear();
  if (!retry_queries_.empty()) {
    pending_.swap(retry_queries_);
    asks_.swap(retry_asks_);
    retry_queries_.clear();
    retry_asks_.clear();
    return;
  }
  // Each stage either asks something or hands on to the next.
  if (stage_ == Stage::kEnds) PlanEnds();
  if (stage_ == Stage::kTransfer && pending_.empty()) PlanTransfer();
  if (stage_ == Stage::kMarch && pending_.empty()) PlanMarch();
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
    asks_.push_back(Ask{phase, h, 0, false});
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
  march_a_ = qa;
  march_b_ = qb;
  // Each moving contact surface travels from where it is at qa to where it is at qb, over an
  // arc that rises away from the surfaces it leaves and reaches: along their outward normals
  // (up off a floor, down from under a bar, out from a ball), world up where those cancel.
  swings_.clear();
  const std::pair<const std::optional<Contact>*, const SystemConfiguration*> moving[] = {
      {&problem_.lift_off, &problem_.from.q}, {&problem_.approach, &problem_.to.q}};
  for (const auto& [c, at] : moving) {
    if (!*c) continue;
    const int s = (*c)->pair.s1;  // on r1, never the environment (Definition 1)
    // The partner's outward normal where the contact is (z is inward).
    const Vector3 away = -system_.ComputeSurfaceFrameAt((*c)->pair.s2, *at).z;
    Swing* known = nullptr;
    for (Swing& w : swings_) known = w.surface == s ? &w : known;
    if (known) {
      known->up += away;
      continue;
    }
    Swing w;
    w.surface = s;
    w.from = system_.ComputeSurfaceFrameAt(s, qa).o;
    w.to = system_.ComputeSurfaceFrameAt(s, qb).o;
    w.rise = std::max(options_.clearance, options_.swing_rise * (w.to - w.from).norm());
    w.up = away;
    swings_.push_back(w);
  }
  for (Swing& w : swings_) {
    w.up = w.up.norm() > 0.5 ? w.up.normalized() : Vector3(-kStandardGravity.normalized());
  }
  march_after_ = a;
  march_k_ = 1;
  march_n_ = n;
  stage_ = Stage::kMarch;
}

void TransitionMotionBuilder::PlanMarch() {
  if (march_k_ >= march_n_) {
    stage_ = Stage::kRefine;
    return;
  }
  // Each sample from the one before (collision-free, near), pulled toward its share of the
  // interpolation: a straight line in joint space can pass through the terrain (a foot stepping
  // up a slope), and a projection started inside an obstacle fails; started outside, the
  // collision rows keep the body out while it travels.
  const SystemConfiguration goal = InterpolateConfiguration(
      system_, march_a_, march_b_, static_cast<double>(march_k_) / march_n_);
  const double s = static_cast<double>(march_k_) / march_n_;
  InverseStanceQuery q = Projection(path_[march_after_].sample.q, goal, std::nullopt);
  for (const Swing& w : swings_) {
    q.surface_targets.push_back(
        SurfaceTarget{w.surface, (1 - s) * w.from + s * w.to + 4 * s * (1 - s) * w.rise * w.up});
  }
  pending_.push_back(std::move(q));
  asks_.push_back(Ask{MotionPhase::kTransfer, std::nullopt, march_after_, false});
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
    // From the left neighbour's posture (collision-free, near), pulled to the midpoint.
    const SystemConfiguration mid = InterpolateConfiguration(system_, a.q, b.q, 0.5);
    InverseStanceQuery q = Projection(a.q, mid, h);
    if (phase == MotionPhase::kTransfer) {
      // Halfway between the neighbours' surfaces, on the way they travel.
      for (const Swing& w : swings_) {
        q.surface_targets.push_back(
            SurfaceTarget{w.surface, 0.5 * (system_.ComputeSurfaceFrameAt(w.surface, a.q).o +
                                            system_.ComputeSurfaceFrameAt(w.surface, b.q).o)});
      }
    }
    pending_.push_back(std::move(q));
    asks_.push_back(Ask{phase, h, k, false});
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
    case Stage::kMarch:
      // A sample that found no posture is left out; the refinement halves the longer
      // interval it leaves.
      if (results.front().solved()) {
        path_.insert(path_.begin() + static_cast<std::ptrdiff_t>(march_after_ + 1),
                     Node{SampleOf(results.front(), MotionPhase::kTransfer, std::nullopt), 0});
        ++march_after_;
      }
      ++march_k_;
      break;
    case Stage::kRefine:
      for (size_t i = 0; i < results.size(); ++i) {
        if (!results[i].solved() && asks_[i].retried) {
          std::ostringstream m;
          m << "between samples " << asks_[i].after << " and " << asks_[i].after + 1 << " ("
            << ToString(asks_[i].phase) << "), from either side: " << Describe(results[i]);
          Fail(results[i].status, m.str());
          return;
        }
      }
      {
        // One midpoint per interval, in index order: insert from the back so that the earlier
        // indices stay valid. A midpoint that found no posture from its left neighbour's
        // posture is asked again, the round after, from its right neighbour's.
        std::vector<size_t> failed;
        for (size_t i = results.size(); i-- > 0;) {
          const Ask& a = asks_[i];
          if (!results[i].solved()) {
            failed.push_back(i);
            continue;
          }
          Node& left = path_[a.after];
          const Node mid{SampleOf(results[i], a.phase, a.clearance), ++left.bisections};
          path_.insert(path_.begin() + static_cast<std::ptrdiff_t>(a.after + 1), mid);
        }
        retry_queries_.clear();
        retry_asks_.clear();
        for (auto it = failed.rbegin(); it != failed.rend(); ++it) {
          const size_t i = *it;
          size_t before = 0;  // midpoints inserted ahead of this interval
          for (size_t j = 0; j < i; ++j) before += results[j].solved() ? 1 : 0;
          Ask a = asks_[i];
          a.after += before;
          a.retried = true;
          InverseStanceQuery q = pending_[i];
          q.warm_start = path_[a.after + 1].sample.q;
          retry_queries_.push_back(std::move(q));
          retry_asks_.push_back(a);
        }
      }
      break;
    case Stage::kTransfer:
    case Stage::kDone:
      break;
  }
  Plan();
}

}  // namespace mcsp
