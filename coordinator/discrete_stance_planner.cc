#include "coordinator/discrete_stance_planner.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <sstream>

#include "coordinator/stance_distance.h"
#include "coordinator/stance_planner.h"
#include "coordinator/stance_tree.h"
#include "core/adjacency.h"
#include "core/contact_component.h"
#include "core/contact_patch.h"
#include "solver/candidate_screen.h"

namespace mcsp {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

std::string Key(const Stance& s) {
  std::ostringstream k;
  for (const Contact& c : s.contacts()) {
    k << c.pair.s1 << ':' << c.pair.s2 << '@' << std::llround(c.placement.x * 1e6) << ','
      << std::llround(c.placement.y * 1e6) << ',' << std::llround(c.placement.theta * 1e6) << ';';
  }
  return k.str();
}

}  // namespace

struct DiscreteStancePlanner::Impl {
  const Scenario& sc;
  Evaluator* evaluator;
  SolverOptions solver_options;
  PlanningGoal goal;
  Adjacency adjacency;
  std::map<SurfacePair, std::vector<Placement>> finite;  // E_finite by surface pair
  StanceTree tree;

  Impl(const Scenario& s, Evaluator* e, const SolverOptions& o)
      : sc(s),
        evaluator(e),
        solver_options(o),
        goal(s),
        adjacency(s.system.CandidatePairs(), s.persistent) {
    BuildFiniteContacts();
  }

  void BuildFiniteContacts() {
    const RobotSystem& sys = sc.system;
    const double h = sc.options.discrete_grid_step;
    for (const SurfacePair& p : adjacency.candidates()) {
      std::set<long long> thetas{0};
      auto note = [&](const Stance& st) {
        if (const Contact* c = st.Find(p)) thetas.insert(std::llround(c->placement.theta * 1e9));
      };
      note(sc.start_stance);
      if (goal.stance()) note(*goal.stance());
      const ContactPatch patch = MakeContactPatch(sys, Contact{p, {}});
      const bool s1_bears = patch.bearer == p.s1;
      const auto& poly = sys.surface(patch.other).polygon;
      Eigen::Vector2d lo = poly[0], hi = poly[0];
      for (const auto& v : poly) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      std::vector<Placement>& out = finite[p];
      for (long long t : thetas) {
        const double theta = static_cast<double>(t) * 1e-9;
        for (double u = lo.x() + 0.5 * h; u <= hi.x(); u += h) {
          for (double v = lo.y() + 0.5 * h; v <= hi.y(); v += h) {
            const Placement on_other{u, v, theta};
            const Placement pl = s1_bears ? on_other : SwappedPlacement(on_other);
            const auto pts = ComputeBearerVerticesOnOther(sys, p, pl);
            bool inside = true;
            for (double m : PolygonInclusionMargins(poly, pts.points)) inside = inside && m >= 0.0;
            if (inside) out.push_back(pl);
          }
        }
      }
    }
  }

  // World point where a contact puts the bearer's origin (the other surface posed at q).
  Vector3 ContactPoint(const Contact& c, const SystemConfiguration& q) const {
    const ContactPatch patch = MakeContactPatch(sc.system, c);
    const Surface& other = sc.system.surface(patch.other);
    const SurfaceFrame f = sc.system.ComputeSurfaceFrameAt(patch.other, q);
    const Vector3 local = other.X_BS.inverse() * patch.origin_other;
    return f.o + local.x() * f.x + local.y() * f.y;
  }

  // A placement farther from the bearer's current position than its chain from the robot's
  // root can stretch (a free base, a fixed base; objects are not bounded).
  bool Reachable(const Contact& c, const SystemConfiguration& q) const {
    const RobotSystem& sys = sc.system;
    const ContactPatch patch = MakeContactPatch(sys, c);
    const RobotModel& m = sys.robot(sys.surface(patch.bearer).robot);
    if (m.kind() == RobotKind::kRigidObject || m.kind() == RobotKind::kEnvironment) return true;
    const double chain = ChainLength(sys, patch.bearer);
    const Vector3 now = sys.ComputeSurfaceFrameAt(patch.bearer, q).o;
    return (ContactPoint(c, q) - now).norm() <= chain;
  }

  // Distance of each robot's mean contact point to the goal stance's.
  double Cost(const Stance& s) const {
    if (!goal.stance()) return 0.0;
    const Stance& g = *goal.stance();
    std::map<int, std::pair<Vector3, int>> a, b;
    // Eigen vectors are not zero-initialised: insert explicit zeros.
    for (const Contact& c : s.contacts()) {
      auto& e = a.try_emplace(c.pair.r1, Vector3::Zero(), 0).first->second;
      e.first += ContactPoint(c, sc.start_configuration);
      ++e.second;
    }
    for (const Contact& c : g.contacts()) {
      auto& e = b.try_emplace(c.pair.r1, Vector3::Zero(), 0).first->second;
      e.first += ContactPoint(c, goal.configuration());
      ++e.second;
    }
    // A missing or extra contact costs 0.1 m: enough to prefer the goal's contacts, small
    // enough not to hold back the single support a step needs.
    double f = 0.1 * std::abs(static_cast<double>(s.size()) - static_cast<double>(g.size()));
    for (const auto& [r, e] : a) {
      const auto it = b.find(r);
      if (it == b.end()) continue;
      f += (e.first / e.second - it->second.first / it->second.second).norm();
    }
    return f;
  }
};

DiscreteStancePlanner::DiscreteStancePlanner(const Scenario& scenario, Evaluator* evaluator,
                                             const SolverOptions& solver_options)
    : impl_(std::make_unique<Impl>(scenario, evaluator, solver_options)) {}

DiscreteStancePlanner::~DiscreteStancePlanner() = default;

int DiscreteStancePlanner::FiniteContactCount() const {
  int n = 0;
  for (const auto& [p, v] : impl_->finite) n += static_cast<int>(v.size());
  return n;
}

Plan DiscreteStancePlanner::Run(const PlannerRunOptions& options) {
  Impl& im = *impl_;
  const Scenario& sc = im.sc;
  PlannerRun run(sc, im.solver_options, &im.tree, options, ToString(PlannerKind::kDiscrete));
  const auto start = run.started;
  const RunLimits& limits = run.limits;
  PlanStatistics& stats = run.stats;
  auto finish = [&run](Plan plan) { return run.Finish(std::move(plan)); };
  StanceTreeNode root;
  if (!run.Start(im.evaluator, &root)) return finish(run.failure());
  im.goal.StartFrom(root.step.q);
  im.tree.Add(root);

  struct Transition {
    double cost;
    long seq;
    int from;
    Stance to;
    SurfacePair pair;
    bool removal;
  };
  auto later = [](const Transition& a, const Transition& b) {
    return a.cost != b.cost ? a.cost > b.cost : a.seq > b.seq;
  };
  std::priority_queue<Transition, std::vector<Transition>, decltype(later)> queue(later);
  std::set<std::string> known{Key(sc.start_stance)};
  long seq = 0;
  const double delta = std::max(sc.options.delta, sc.options.discrete_grid_step);
  auto enqueue_from = [&](int id) {
    const StanceTreeNode& n = im.tree.node(id);
    for (const SurfacePair& c : im.adjacency.RemovableContacts(n.step.stance)) {
      const Stance to = n.step.stance.Without(c);
      if (known.insert(Key(to)).second) queue.push({im.Cost(to), seq++, id, to, c, true});
    }
    for (const SurfacePair& p : im.adjacency.AdditionClasses(n.step.stance)) {
      for (const Placement& pl : im.finite[p]) {
        const Stance to = n.step.stance.With(Contact{p, pl});
        if (!im.Reachable(Contact{p, pl}, n.step.q)) {
          ++stats.screened;
          continue;
        }
        if (known.insert(Key(to)).second) queue.push({im.Cost(to), seq++, id, to, p, false});
      }
    }
  };
  enqueue_from(0);
  auto reached = [&](const Stance& s) {
    return im.goal.stance() &&
           StanceDistance(*im.goal.stance(), s, sc.options.rotation_scale) < delta;
  };
  int goal_id = reached(sc.start_stance) ? 0 : -1;
  while (goal_id < 0) {
    if (queue.empty()) return finish(im.tree.Extract(0, PlanStatus::kExhausted));
    if (Seconds(start) > limits.time_limit_s)
      return finish(im.tree.Extract(0, PlanStatus::kTimeLimit));
    if (stats.expansions >= limits.max_expansions)
      return finish(im.tree.Extract(0, PlanStatus::kExpansionLimit));
    Transition t = queue.top();
    queue.pop();
    ++stats.expansions;
    const StanceTreeNode from = im.tree.node(t.from);
    InverseStanceQuery q;
    q.type = QueryType::kType2;
    q.warm_start = from.step.q;
    q.goal = im.goal.configuration();
    q.weights = sc.options.weights;
    q.persistent = sc.persistent;
    // Proposition 1: the union's geometry, the intersection's forces.
    q.stance = t.removal ? from.step.stance : t.to;
    q.removed = t.pair;
    q.component = ComponentOf(sc.system, q.stance, t.pair.r1);
    EvaluationHints hints;
    hints.deadline = limits.Deadline(start);
    const InverseStanceResult r = im.evaluator->Evaluate({q}, hints).front();
    ++stats.solves_type2;
    stats.solve_time_s += r.solve_time_s;
    if (!r.solved()) {
      // Line 16: the transition goes back with a higher cost, until out of range.
      t.cost += sc.options.discrete_cost_increment;
      if (t.cost < 100.0) queue.push(t);
      continue;
    }
    ++stats.solved;
    StanceTreeNode child;
    child.parent = t.from;
    child.step.stance = t.to;
    child.step.geometry = r.geometry;
    child.step.force_stance = r.force_stance;
    child.step.forces = r.forces;
    child.step.q = r.q;
    child.step.change = std::string(t.removal ? "remove " : "add ") + sc.system.PairName(t.pair);
    const int id = im.tree.Add(child);
    if (reached(t.to)) goal_id = id;
    enqueue_from(id);
    if (options.on_expansion) {
      PlanProgress p;
      p.expansions = stats.expansions;
      p.tree_size = im.tree.size();
      p.queue_size = static_cast<int>(queue.size());
      p.solves = stats.solves();
      p.elapsed_s = Seconds(start);
      options.on_expansion(p);
    }
  }
  return finish(im.tree.Extract(goal_id, PlanStatus::kSolved));
}

}  // namespace mcsp
