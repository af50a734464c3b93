// The quasi-static motion of one transition (core/quasi_static_motion.h), built by projecting
// postures onto the transition's stance with type 1 queries: the released contact lifted off
// along its partner's normal up to the clearance, the added contact's approach the same way
// backwards from the next step's posture, the way between them marched along sample by sample
// (each projected from the one before, pulled toward the interpolation), then every interval
// longer than the step bounds bisected.
//
// The builder only says what to solve and takes the answers: whoever holds an Evaluator solves
// the queries (in-process or over the fleet), and the queries of many transitions can be solved
// together. Each round's queries are independent of each other, and each depends only on the
// answers before it, so the motion is the same whoever solved it, in whatever order; the
// transitions of a plan are independent, so a round holds one query or more per transition.
#pragma once

#include <vector>

#include "core/inverse_stance_query.h"
#include "core/quasi_static_motion.h"

namespace mcsp {

class TransitionMotionBuilder {
 public:
  // options must have passed CheckMotionOptions.
  TransitionMotionBuilder(const RobotSystem& system, TransitionProblem problem,
                          const MotionOptions& options);

  // The queries to solve now; empty once done().
  const std::vector<InverseStanceQuery>& pending() const { return pending_; }
  // The answers to pending(), in its order.
  void Take(const std::vector<InverseStanceResult>& results);
  bool done() const { return stage_ == Stage::kDone; }
  // The motion, untimed (AssignTimes times the plan's motions together).
  const TransitionMotion& motion() const { return motion_; }

 private:
  enum class Stage { kEnds, kTransfer, kMarch, kRefine, kDone };
  // A sample of the path and how often the interval after it has been halved.
  struct Node {
    MotionSample sample;
    int bisections = 0;
  };
  void Plan();
  void PlanEnds();
  void PlanTransfer();
  void PlanMarch();
  void PlanRefinement();
  void Finish();
  void Stop();  // nothing more to ask
  void Fail(InverseStanceStatus status, const std::string& message);
  InverseStanceQuery Projection(const SystemConfiguration& warm, const SystemConfiguration& goal,
                                const std::optional<ContactClearance>& clearance) const;
  MotionSample SampleOf(const InverseStanceResult& r, MotionPhase phase,
                        const std::optional<ContactClearance>& clearance) const;
  double Gap(const MotionSample& s, MotionPhase phase) const;

  const RobotSystem& system_;
  TransitionProblem problem_;
  MotionOptions options_;
  Stage stage_ = Stage::kEnds;
  int lift_steps_ = 0;              // lift-off (and approach) samples, the last at the clearance
  std::vector<MotionSample> lift_;  // from the step `from` up
  std::vector<MotionSample> land_;  // from the step `to` up (the approach, reversed)
  std::vector<Node> path_;          // once the ends are known: from ... to
  // The transfer, one sample after the other from march_a_ to march_b_ in march_n_ intervals;
  // the next one (march_k_) goes after path_[march_after_].
  SystemConfiguration march_a_, march_b_;
  size_t march_after_ = 0;
  int march_k_ = 0, march_n_ = 0;
  // A moving contact surface's way over the transfer.
  struct Swing {
    int surface = -1;
    Vector3 from, to;
    double rise = 0.0;
    Vector3 up = Vector3::Zero();  // the arc's rise: away from the surfaces left and reached
  };
  std::vector<Swing> swings_;
  // What each pending query is: its phase and clearance, and (refinement) the path index after
  // which it goes.
  struct Ask {
    MotionPhase phase;
    std::optional<ContactClearance> clearance;
    size_t after = 0;
    bool retried = false;  // asked again from the left neighbour's posture
  };
  std::vector<Ask> asks_;
  std::vector<InverseStanceQuery> retry_queries_;  // the next round's, if any
  std::vector<Ask> retry_asks_;
  std::vector<InverseStanceQuery> pending_;
  TransitionMotion motion_;
};

}  // namespace mcsp
