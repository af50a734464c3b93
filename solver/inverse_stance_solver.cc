#include "solver/inverse_stance_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "solver/candidate_screen.h"
#include "solver/collision_model.h"
#include "solver/fcl_collision_checker.h"
#include "solver/internal/ipopt_adapter.h"
#include "solver/inverse_stance_problem.h"

namespace mcsp {

InverseStanceSolver::InverseStanceSolver(const RobotSystem& system, const SolverOptions& options)
    : system_(system),
      options_(options),
      runner_(std::make_unique<internal::IpoptRunner>(options)) {
  if (options.collisions == CollisionAvoidance::kEnforced) {
    collision_model_ = std::make_unique<CollisionModel>(system);
    checker_ = std::make_unique<FclCollisionChecker>(system, *collision_model_);
  }
}

InverseStanceSolver::~InverseStanceSolver() = default;

InverseStanceResult InverseStanceSolver::Solve(const InverseStanceQuery& query) {
  const auto start = std::chrono::steady_clock::now();
  if (options_.screening == Screening::kOn) {
    if (ScreenVerdict v = ScreenQuery(system_, query); !v.worth_solving()) {
      InverseStanceResult screened;
      screened.status = InverseStanceStatus::kScreened;
      screened.message = std::move(v.message);
      return screened;
    }
  }
  // Active set: every torque bound; collision pairs close at the warm start. After each solve
  // every pair is checked, and pairs found too close join the constrained set for another
  // round from the last answer.
  Stance geometry = query.stance;
  if (query.type == QueryType::kType3) geometry = query.stance.With(Contact{query.added, {}});
  // A pair held at a clearance is near contact: its bodies are exempt from collisions as a
  // closed contact's are (a grasping hand's shape overlaps the bar it lets go of).
  // (A malformed pair is left to the problem's checks, which throw InputError.)
  Stance exempt = geometry;
  if (const std::optional<ContactClearance>& h = query.clearance) {
    const int n = system_.num_surfaces();
    const bool named = h->pair.s1 >= 0 && h->pair.s1 < n && h->pair.s2 >= 0 && h->pair.s2 < n &&
                       system_.MakePair(h->pair.s1, h->pair.s2) == h->pair;
    if (named && !geometry.Contains(h->pair))
      exempt = geometry.With(Contact{h->pair, h->placement});
  }
  std::vector<CollisionPair> all_pairs;
  ActiveSet active = AllTorqueBounds(system_, query.component);
  std::vector<CollisionPair>& active_pairs = active.collision_pairs;
  if (checker_) {
    all_pairs = checker_->PairsFor(exempt, query.component);
    const std::vector<CollisionDistance> d =
        checker_->Distances(query.warm_start, all_pairs, options_.collision_activation);
    for (size_t i = 0; i < all_pairs.size(); ++i) {
      // A pair already penetrating at the warm start would stall the first iterations on a
      // non-smooth distance; it joins after the first round if it still collides.
      if (d[i].distance > 0.0 && d[i].distance < options_.collision_activation) {
        active_pairs.push_back(all_pairs[i]);
      }
    }
  }
  InverseStanceQuery round_query = query;
  InverseStanceResult result;
  int iterations = 0;
  profile_ = SolveProfile();
  for (int round = 0;; ++round) {
    InverseStanceProblem problem(system_, round_query, options_, collision_model_.get(), active);
    internal::IpoptRunner* runner = runner_.get();
    if (query.to_convergence) {
      if (!converging_runner_) {
        SolverOptions patient = options_;
        patient.stall_iterations = 0;
        patient.max_iterations = std::max(patient.max_iterations, SolverOptions().max_iterations);
        converging_runner_ = std::make_unique<internal::IpoptRunner>(patient);
      }
      runner = converging_runner_.get();
    }
    const internal::IpoptOutcome out = runner->Run(&problem);
    iterations += out.iterations;
    profile_.ipopt_s += out.algorithm_s;
    profile_.linear_algebra_s += out.linear_algebra_s;
    profile_.evaluation_s += out.evaluation_s;
    result = InverseStanceResult();
    result.status = out.mapped;
    result.ipopt_status = out.status;
    result.cost = out.cost;
    result.q = problem.ConfigurationAt(out.x);
    result.force_stance = problem.force_stance();
    result.forces = problem.ForcesAt(out.x);
    result.geometry = query.stance;
    if (query.type == QueryType::kType3) {
      result.added_placement = problem.PlacementAt(out.x);
      result.geometry = query.stance.With(Contact{query.added, result.added_placement});
    }
    if (!result.solved() || round >= options_.active_set_rounds) break;
    bool added = false;
    if (checker_) {
      const std::vector<CollisionDistance> d =
          checker_->Distances(result.q, all_pairs, options_.collision_margin);
      for (size_t i = 0; i < all_pairs.size(); ++i) {
        if (d[i].distance >= options_.collision_margin - tolerances_.collision) continue;
        const bool known =
            std::any_of(active_pairs.begin(), active_pairs.end(),
                        [&](const CollisionPair& p) { return SamePair(p, all_pairs[i]); });
        if (!known) {
          active_pairs.push_back(all_pairs[i]);
          added = true;
        }
      }
    }
    if (!added) break;
    round_query.warm_start = result.q;
  }
  result.iterations = iterations;
  if (result.solved()) {
    ValidationInput in;
    in.geometry = &result.geometry;
    in.forces = &result.force_stance;
    in.contact_forces = &result.forces;
    in.q = &result.q;
    in.robots = query.component;
    in.collisions = checker_.get();
    in.collision_margin = options_.collision_margin;
    if (query.clearance) in.collision_exempt = &exempt;
    const ValidationReport rep = Validate(system_, in, tolerances_);
    if (!rep.ok) {
      result.status = InverseStanceStatus::kInvalid;
      result.message = rep.failures.front();
    }
  }
  result.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace mcsp
