#include "coordinator/best_first_stance_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <queue>

#include "coordinator/stance_distance.h"
#include "coordinator/stance_planner.h"
#include "coordinator/stance_tree.h"
#include "core/adjacency.h"
#include "core/contact_component.h"
#include "core/surface_index.h"
#include "core/validator.h"
#include "solver/candidate_screen.h"
#include "solver/independent_collision_checker.h"

namespace mcsp {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// How far down the queue an evaluator may look ahead (EvaluationHints::queued).
constexpr size_t kMaxQueuedLookAhead = 64;

}  // namespace

struct BestFirstStancePlanner::Impl {
  const Scenario& sc;
  Evaluator* evaluator;
  SolverOptions solver_options;
  PlanningGoal goal;
  Adjacency adjacency;
  SurfaceIndex surfaces;
  StanceTree tree;
  std::shared_ptr<const int> alive = std::make_shared<const int>(0);  // see FollowUpOf

  Impl(const Scenario& s, Evaluator* e, const SolverOptions& o)
      : sc(s),
        evaluator(e),
        solver_options(o),
        goal(s),
        adjacency(s.system.CandidatePairs(), s.persistent),
        surfaces(s.system) {}

  std::vector<int> ComponentFor(const Stance& stance, const SurfacePair& p) const {
    std::vector<int> comp = ComponentOf(sc.system, stance, p.r1);
    return comp;
  }

  // Forces of contacts outside the query's component stay those of the parent (zero for a
  // contact the parent had just added).
  void InheritForces(const StanceTreeNode& parent, const std::vector<int>& component,
                     PlanStep* step) const {
    auto in_comp = [&](int r) {
      return std::find(component.begin(), component.end(), r) != component.end();
    };
    for (size_t k = 0; k < step->force_stance.size(); ++k) {
      const Contact& c = step->force_stance.contacts()[k];
      if (in_comp(c.pair.r1) || in_comp(c.pair.r2)) continue;
      const auto& pf = parent.step.force_stance.contacts();
      for (size_t j = 0; j < pf.size(); ++j) {
        if (pf[j].pair == c.pair) step->forces[k] = parent.step.forces[j];
      }
    }
  }

  bool GoalReached(const StanceTreeNode& n) const {
    if (n.stage < goal.num_stages()) return false;
    if (goal.stance()) {
      return StanceDistance(*goal.stance(), n.step.stance, sc.options.rotation_scale) <
             sc.options.delta;
    }
    return goal.FramesReached(n.step.q);
  }

  // The node a solved query leads to: its stance (sigma without the removed contact, or the
  // geometry with the added one), posture and guide stage. Look-ahead and merge both use it.
  StanceTreeNode Child(const StanceTreeNode& node, const InverseStanceQuery& query,
                       const InverseStanceResult& r) const {
    StanceTreeNode child;
    child.step.stance =
        query.type == QueryType::kType2 ? node.step.stance.Without(query.removed) : r.geometry;
    child.step.q = r.q;
    child.stage = goal.Advance(r.q, node.stage);
    return child;
  }

  // What the evaluator may ask of an answer to `query` from `node`: the stance it leads to, its
  // cost and expansion, and the same again for that expansion's answers (FollowUp::next). The
  // node is copied in: the guesses outlive the expansion that made them.
  FollowUp FollowUpOf(const StanceTreeNode& node, const InverseStanceQuery& query,
                      const InverseStanceResult& r) const {
    StanceTreeNode child = Child(node, query, r);
    FollowUp f{goal.Cost(r.q, child.stage), ExpansionQueries(child, nullptr, nullptr), {}};
    auto asked = std::make_shared<const std::vector<InverseStanceQuery>>(f.queries);
    // An evaluator may keep a guess past this planner's life: then it gets no more.
    std::weak_ptr<const int> live = alive;
    f.next = [this, live, child = std::move(child), asked](size_t i,
                                                           const InverseStanceResult& rr) {
      if (live.expired()) return FollowUp{};
      return FollowUpOf(child, (*asked)[i], rr);
    };
    return f;
  }

  InverseStanceQuery BaseQuery(const StanceTreeNode& n) const {
    InverseStanceQuery q;
    q.stance = n.step.stance;
    q.warm_start = n.step.q;
    q.goal = goal.configuration(n.stage);
    q.weights = sc.options.weights;
    q.persistent = sc.persistent;
    return q;
  }

  // One query per removable contact (type 2) and per candidate surface pair not in contact
  // (type 3). Hopeless ones are screened where they are solved (solver/candidate_screen.h), by
  // the agent of the robot in the fleet; but a new contact with the environment is first looked
  // up in the surface index, and pairs beyond every reach bound are not asked at all: in a
  // large environment they are nearly all of them, and the screen would refuse each. changed
  // and out_of_reach may be null (a look-ahead for the evaluator); out_of_reach counts the pairs
  // left out.
  std::vector<InverseStanceQuery> ExpansionQueries(const StanceTreeNode& node,
                                                   std::vector<SurfacePair>* changed,
                                                   int* out_of_reach) const {
    std::vector<InverseStanceQuery> queries;
    for (const SurfacePair& c : adjacency.RemovableContacts(node.step.stance)) {
      InverseStanceQuery q = BaseQuery(node);
      q.type = QueryType::kType2;
      q.removed = c;
      q.component = ComponentFor(node.step.stance, c);
      queries.push_back(q);
      if (changed) changed->push_back(c);
    }
    ReachLookup reach(sc.system, surfaces, node.step.stance, node.step.q);
    for (const SurfacePair& p : adjacency.AdditionClasses(node.step.stance)) {
      if (!reach.MayReach(p)) {
        if (out_of_reach) ++*out_of_reach;
        continue;
      }
      InverseStanceQuery q = BaseQuery(node);
      q.type = QueryType::kType3;
      q.added = p;
      q.component = ComponentFor(node.step.stance.With(Contact{p, {}}), p);
      queries.push_back(q);
      if (changed) changed->push_back(p);
    }
    return queries;
  }
};

BestFirstStancePlanner::BestFirstStancePlanner(const Scenario& scenario, Evaluator* evaluator,
                                               const SolverOptions& solver_options)
    : impl_(std::make_unique<Impl>(scenario, evaluator, solver_options)) {}

BestFirstStancePlanner::~BestFirstStancePlanner() = default;

Plan BestFirstStancePlanner::Run(const PlannerRunOptions& options) {
  Impl& im = *impl_;
  const Scenario& sc = im.sc;
  PlannerRun run(sc, im.solver_options, &im.tree, options, ToString(PlannerKind::kContinuous));
  const auto start = run.started;
  const RunLimits& limits = run.limits;
  PlanStatistics& stats = run.stats;
  auto finish = [&run](Plan plan) { return run.Finish(std::move(plan)); };
  StanceTreeNode root;
  if (!run.Start(im.evaluator, &root)) return finish(run.failure());
  im.goal.StartFrom(root.step.q);
  root.stage = im.goal.Advance(root.step.q, 0);
  root.cost = im.goal.Cost(root.step.q, root.stage);
  im.tree.Add(root);

  // Lowest cost first; ties to the older node, so that the order is total.
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  queue.push({root.cost, 0});
  int reached = im.GoalReached(root) ? 0 : -1;
  double best = root.cost;
  // A run that stops short returns the path to the stance closest to the goal, which shows
  // where the search got to (mcsp-plan --json writes it with its status).
  int best_id = 0;

  while (reached < 0) {
    if (queue.empty()) return finish(im.tree.Extract(best_id, PlanStatus::kExhausted));
    if (Seconds(start) > limits.time_limit_s)
      return finish(im.tree.Extract(best_id, PlanStatus::kTimeLimit));
    if (stats.expansions >= limits.max_expansions)
      return finish(im.tree.Extract(best_id, PlanStatus::kExpansionLimit));
    const int id = queue.top().second;
    queue.pop();
    ++stats.expansions;
    const StanceTreeNode node = im.tree.node(id);

    std::vector<SurfacePair> changed;
    int out_of_reach = 0;
    const std::vector<InverseStanceQuery> queries =
        im.ExpansionQueries(node, &changed, &out_of_reach);
    // Left out by the index, they are screened candidates all the same.
    stats.screened += out_of_reach;
    // The stances these queries may produce are expanded the same way: an evaluator with idle
    // workers can start on them before this expansion is merged.
    EvaluationHints hints;
    hints.deadline = limits.Deadline(start);
    hints.next_cost = queue.empty() ? std::numeric_limits<double>::infinity() : queue.top().first;
    hints.follow_up = [&im, &node, &queries](size_t i, const InverseStanceResult& r) {
      return im.FollowUpOf(node, queries[i], r);
    };
    // The queue's next stances in the order they would be expanded, taken from a copy when
    // first asked for (the queue itself is untouched).
    std::vector<Entry> upcoming;
    bool listed = false;
    hints.queued = [&im, &queue, &upcoming, &listed](size_t k) -> std::optional<FollowUp> {
      if (!listed) {
        auto rest = queue;
        while (!rest.empty() && upcoming.size() < kMaxQueuedLookAhead) {
          upcoming.push_back(rest.top());
          rest.pop();
        }
        listed = true;
      }
      if (k >= upcoming.size()) return std::nullopt;
      const StanceTreeNode& n = im.tree.node(upcoming[k].second);
      return FollowUp{upcoming[k].first, im.ExpansionQueries(n, nullptr, nullptr), {}};
    };
    const std::vector<InverseStanceResult> results = im.evaluator->Evaluate(queries, hints);
    for (size_t i = 0; i < results.size() && reached < 0; ++i) {
      const InverseStanceResult& r = results[i];
      if (r.status == InverseStanceStatus::kScreened) {
        ++stats.screened;
        continue;
      }
      (queries[i].type == QueryType::kType2 ? stats.solves_type2 : stats.solves_type3)++;
      stats.solve_time_s += r.solve_time_s;
      if (!r.solved()) continue;
      ++stats.solved;
      StanceTreeNode child = im.Child(node, queries[i], r);
      child.parent = id;
      // The same stance further along the guide is a new node: it has passed a waypoint.
      double nearest = std::numeric_limits<double>::infinity();
      for (const StanceTreeNode& n : im.tree.nodes()) {
        if (n.stage != child.stage) continue;
        nearest = std::min(
            nearest, StanceDistance(child.step.stance, n.step.stance, sc.options.rotation_scale));
      }
      if (nearest <= sc.options.epsilon) {
        ++stats.rejected_close;
        continue;
      }
      child.step.geometry = r.geometry;
      child.step.force_stance = r.force_stance;
      child.step.forces = r.forces;
      child.step.change = std::string(queries[i].type == QueryType::kType2 ? "remove " : "add ") +
                          sc.system.PairName(changed[i]);
      im.InheritForces(node, queries[i].component, &child.step);
      child.cost = im.goal.Cost(r.q, child.stage);
      const int cid = im.tree.Add(child);
      if (child.cost < best) {
        best = child.cost;
        best_id = cid;
      }
      queue.push({child.cost, cid});
      if (im.GoalReached(child)) reached = cid;
    }
    if (options.on_expansion) {
      PlanProgress p;
      p.expansions = stats.expansions;
      p.tree_size = im.tree.size();
      p.queue_size = static_cast<int>(queue.size());
      p.best_cost = best;
      p.solves = stats.solves();
      p.elapsed_s = Seconds(start);
      options.on_expansion(p);
    }
  }
  return finish(im.tree.Extract(reached, PlanStatus::kSolved));
}

ValidationReport ValidatePlanSteps(const RobotSystem& system, const Plan& plan,
                                   double collision_margin) {
  std::unique_ptr<PlanCollisionChecker> collisions;
  if (collision_margin >= 0.0) collisions = std::make_unique<PlanCollisionChecker>(system);
  const CollisionChecker* checker = collisions ? &collisions->checker() : nullptr;
  ValidationReport all;
  all.min_distance = std::numeric_limits<double>::infinity();
  all.collision_pairs = std::numeric_limits<int>::max();
  auto fail = [&](size_t i, const std::string& what) {
    all.ok = false;
    all.failures.push_back("step " + std::to_string(i) + ": " + what);
  };
  if (plan.steps.empty()) fail(0, "the plan has no steps");
  for (size_t i = 0; i < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    CheckStanceIndices(system, s.stance);
    ValidationInput in;
    in.geometry = &s.geometry;
    in.forces = &s.force_stance;
    in.contact_forces = &s.forces;
    in.q = &s.q;
    in.collisions = checker;
    in.collision_margin = std::max(0.0, collision_margin);
    const ValidationReport rep = Validate(system, in);
    for (const std::string& f : rep.failures) fail(i, f);
    MergeWorst(rep, &all);
    all.collision_pairs = std::min(all.collision_pairs, rep.collision_pairs);
    if (i == 0) continue;
    // Definition 4: sigma_i is sigma_{i-1} with one contact added or removed, and the
    // transition closes their union and loads their intersection.
    const Stance& a = plan.steps[i - 1].stance;
    const Stance& b = s.stance;
    const Stance& big = a.size() > b.size() ? a : b;
    const Stance& small = a.size() > b.size() ? b : a;
    bool adjacent = big.size() == small.size() + 1;
    for (const Contact& c : small.contacts()) adjacent = adjacent && big.Contains(c.pair);
    if (!adjacent) fail(i, "not adjacent to the previous stance");
    for (const Contact& c : big.contacts()) {
      if (!s.geometry.Contains(c.pair))
        fail(i, "transition does not close " + system.PairName(c.pair));
    }
    for (const Contact& c : s.force_stance.contacts()) {
      if (!small.Contains(c.pair))
        fail(i, "force on " + system.PairName(c.pair) + ", which is not in both stances");
    }
  }
  return all;
}

}  // namespace mcsp
