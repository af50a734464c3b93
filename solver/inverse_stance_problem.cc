#include "solver/inverse_stance_problem.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/configuration.h"
#include "core/contact_equations.h"
#include "core/error.h"
#include "solver/collision_constraint.h"
#include "solver/contact_constraint.h"
#include "solver/friction_constraint.h"
#include "solver/polygon_inclusion_constraint.h"
#include "solver/static_equilibrium_constraint.h"
#include "solver/support_margin_constraint.h"
#include "solver/unit_quaternion_constraint.h"

namespace mcsp {
namespace {

constexpr double kInf = 2e19;  // Ipopt's default nlp_upper_bound_inf

bool AllFinite(const SystemConfiguration& q) {
  for (const Eigen::VectorXd& v : q) {
    if (!v.allFinite()) return false;
  }
  return true;
}

void CheckConfigurationSet(const RobotSystem& system, const SystemConfiguration& q,
                           const char* what) {
  MCSP_THROW_UNLESS(static_cast<int>(q.size()) == system.num_robots(),
                    std::string(what) + ": one configuration per robot is needed");
  MCSP_THROW_UNLESS(AllFinite(q), std::string(what) + " contains NaN or infinity");
  for (int r = 0; r < system.num_robots(); ++r)
    CheckConfiguration(system.robot(r), q[static_cast<size_t>(r)]);
}

// Start the added contact where its surfaces face each other at the warm start, pulled inside
// the other polygon so that inclusion starts close to feasible.
Placement InitialPlacement(const RobotSystem& system, const SurfacePair& pair,
                           const SystemConfiguration& q) {
  Placement p = RecoverPlacement(system.ComputeSurfaceFrameAt(pair.s1, q),
                                 system.ComputeSurfaceFrameAt(pair.s2, q))
                    .placement;
  const ContactPatch patch = MakeContactPatch(system, Contact{pair, p});
  const auto& poly = system.surface(patch.other).polygon;
  Eigen::Vector2d lo = poly[0], hi = poly[0];
  for (const auto& v : poly) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  // The placement is expressed on s2; clamp the bearer's reference point into the box.
  const bool s1_bears = patch.bearer == pair.s1;
  Placement on_other = s1_bears ? p : SwappedPlacement(p);
  on_other.x =
      std::clamp(on_other.x, lo.x() + 0.25 * (hi.x() - lo.x()), hi.x() - 0.25 * (hi.x() - lo.x()));
  on_other.y =
      std::clamp(on_other.y, lo.y() + 0.25 * (hi.y() - lo.y()), hi.y() - 0.25 * (hi.y() - lo.y()));
  return s1_bears ? on_other : SwappedPlacement(on_other);
}

}  // namespace

ActiveSet AllTorqueBounds(const RobotSystem& system, const std::vector<int>& robots) {
  ActiveSet out;
  for (int r : robots) {
    const RobotModel& m = system.robot(r);
    for (int b : m.moving_joint_bodies()) {
      if (std::isfinite(m.body(b).joint.limits.effort)) {
        out.torque_joints.emplace_back(r, m.body(b).joint.v_index);
      }
    }
  }
  return out;
}

InverseStanceProblem::InverseStanceProblem(const RobotSystem& system,
                                           const InverseStanceQuery& query,
                                           const SolverOptions& options,
                                           const CollisionModel* collisions,
                                           const ActiveSet& active)
    : system_(system), query_(query), options_(options) {
  CheckConfigurationSet(system, query.warm_start, "warm start");
  CheckConfigurationSet(system, query.goal, "goal configuration");
  MCSP_THROW_UNLESS(!query.component.empty(), "the query names no robot to solve for");
  std::set<int> component;
  for (int r : query.component) {
    MCSP_THROW_UNLESS(r >= 0 && r < system.num_robots(), "component robot index out of range");
    MCSP_THROW_UNLESS(system.robot(r).kind() != RobotKind::kEnvironment,
                      "the environment '" + system.robot(r).name() + "' cannot be in a component");
    MCSP_THROW_UNLESS(component.insert(r).second, "component lists a robot twice");
  }

  // Geometry (contacts whose equations hold) and force-bearing stance (Proposition 1).
  switch (query.type) {
    case QueryType::kType1:
      geometry_ = force_stance_ = query.stance;
      break;
    case QueryType::kType2:
      MCSP_THROW_UNLESS(query.stance.Contains(query.removed),
                        "type 2 query: the removed contact is not in the stance");
      MCSP_THROW_UNLESS(std::find(query.persistent.begin(), query.persistent.end(),
                                  query.removed) == query.persistent.end(),
                        "type 2 query: contact " + system.PairName(query.removed) +
                            " is persistent and is never removed");
      geometry_ = query.stance;
      force_stance_ = query.stance.Without(query.removed);
      break;
    case QueryType::kType3: {
      const SurfacePair& a = query.added;
      MCSP_THROW_UNLESS(
          a.s1 >= 0 && a.s1 < system.num_surfaces() && a.s2 >= 0 && a.s2 < system.num_surfaces(),
          "type 3 query: added surface index out of range");
      MCSP_THROW_UNLESS(
          system.MakePair(a.s1, a.s2) == a,
          "type 3 query: added pair is not in canonical order (RobotSystem::MakePair)");
      MCSP_THROW_UNLESS(!query.stance.Contains(a), "type 3 query: the pair is already in contact");
      initial_placement_ = InitialPlacement(system, a, query.warm_start);
      geometry_ = query.stance.With(Contact{a, initial_placement_});
      force_stance_ = query.stance;
      break;
    }
  }
  std::vector<Contact> linked = geometry_.contacts();
  if (query.clearance) {
    const ContactClearance& h = *query.clearance;
    const SurfacePair& a = h.pair;
    MCSP_THROW_UNLESS(query.type == QueryType::kType1,
                      "a held clearance belongs to a type 1 query (quasi-static motion)");
    MCSP_THROW_UNLESS(
        a.s1 >= 0 && a.s1 < system.num_surfaces() && a.s2 >= 0 && a.s2 < system.num_surfaces(),
        "clearance: surface index out of range");
    MCSP_THROW_UNLESS(system.MakePair(a.s1, a.s2) == a,
                      "clearance: pair is not in canonical order (RobotSystem::MakePair)");
    MCSP_THROW_UNLESS(!query.stance.Contains(a), "clearance: the pair is in contact");
    MCSP_THROW_UNLESS(std::isfinite(h.placement.x) && std::isfinite(h.placement.y) &&
                          std::isfinite(h.placement.theta),
                      "clearance: placement is not finite");
    // Beyond a metre a lifted surface is no longer near where it was.
    MCSP_THROW_UNLESS(std::isfinite(h.gap) && h.gap >= 0.0 && h.gap <= 1.0,
                      "clearance: gap must be within [0, 1] m");
    linked.push_back(Contact{a, h.placement});
  }
  if (!query.surface_targets.empty()) {
    MCSP_THROW_UNLESS(query.type == QueryType::kType1,
                      "surface targets belong to a type 1 query (quasi-static motion)");
    MCSP_THROW_UNLESS(query.surface_targets.size() <= kMaxSurfaceTargets,
                      "more than " + std::to_string(kMaxSurfaceTargets) + " surface targets");
    for (const SurfaceTarget& t : query.surface_targets) {
      MCSP_THROW_UNLESS(t.surface >= 0 && t.surface < system.num_surfaces(),
                        "surface target: surface index out of range");
      MCSP_THROW_UNLESS(t.point_W.allFinite(), "surface target: point is not finite");
    }
  }
  auto in_component = [&](int r) { return component.count(r) > 0; };
  auto is_env = [&](int r) { return system.robot(r).kind() == RobotKind::kEnvironment; };
  for (const Contact& c : linked) {
    const bool a = in_component(c.pair.r1), b = in_component(c.pair.r2);
    if (a != b && !(a ? is_env(c.pair.r2) : is_env(c.pair.r1))) {
      throw InputError("contact " + system.PairName(c.pair) +
                       " links a robot of the component to one outside it: the component is "
                       "not closed");
    }
  }

  // Layout.
  layout_.q_offset.assign(static_cast<size_t>(system.num_robots()), -1);
  int n = 0;
  for (int r : query.component) {
    layout_.q_offset[static_cast<size_t>(r)] = n;
    n += system.robot(r).nq();
  }
  if (query.type == QueryType::kType3) {
    layout_.placement_offset = n;
    n += 3;
  }
  for (size_t k = 0; k < force_stance_.size(); ++k) {
    const Contact& c = force_stance_.contacts()[k];
    if (!in_component(c.pair.r1) && !in_component(c.pair.r2)) continue;
    ForceBlock b;
    b.contact = static_cast<int>(k);
    b.patch = MakeContactPatch(system, c);
    b.bearer_robot = system.surface(b.patch.bearer).robot;
    b.other_robot = system.surface(b.patch.other).robot;
    b.offset = n;
    b.size =
        b.patch.type == ContactType::kBilateral ? 6 : 3 * static_cast<int>(b.patch.p_bearer.size());
    n += b.size;
    layout_.forces.push_back(b);
  }
  layout_.num_variables = n;
  double weight = 0.0;
  int points = 0;
  for (int r : query.component) weight += 9.81 * system.robot(r).total_mass();
  for (const ForceBlock& b : layout_.forces) {
    points +=
        b.patch.type == ContactType::kBilateral ? 1 : static_cast<int>(b.patch.p_bearer.size());
  }
  layout_.force_scale = std::max(1.0, weight / std::max(1, points));
  point_ = std::make_unique<NlpPoint>(system, layout_, query.warm_start);

  // Terms.
  for (int r : query.component) {
    if (HasFreeFlyer(system.robot(r).kind())) {
      terms_.push_back(std::make_unique<UnitQuaternionConstraint>(layout_, r));
    }
  }
  for (const Contact& c : geometry_.contacts()) {
    if (!in_component(c.pair.r1) && !in_component(c.pair.r2)) continue;
    const bool added = query.type == QueryType::kType3 && c.pair == query.added;
    ContactConstraintOptions contact_options;
    contact_options.placement_is_variable = added;
    terms_.push_back(std::make_unique<ContactConstraint>(system, layout_, c, contact_options));
  }
  if (query.clearance) {
    const ContactClearance& h = *query.clearance;
    ContactConstraintOptions held;
    held.gap = h.gap;
    terms_.push_back(
        std::make_unique<ContactConstraint>(system, layout_, Contact{h.pair, h.placement}, held));
  }
  if (query.type == QueryType::kType3) {
    terms_.push_back(std::make_unique<PolygonInclusionConstraint>(system, layout_, query.added));
  }
  for (int r : query.component) {
    std::vector<int> bounded;
    for (const auto& [robot, v] : active.torque_joints) {
      if (robot == r) bounded.push_back(v);
    }
    auto eq = std::make_unique<StaticEquilibriumConstraint>(system, layout_, r, bounded);
    if (eq->rows() > 0) terms_.push_back(std::move(eq));
  }
  for (const ForceBlock& b : layout_.forces) {
    if (b.patch.type == ContactType::kUnilateral) {
      terms_.push_back(std::make_unique<FrictionConstraint>(
          system, layout_, b, options.friction_cone, options.friction_margin));
      if (options.support_margin > 0.0) {
        terms_.push_back(
            std::make_unique<SupportMarginConstraint>(system, layout_, b, options.support_margin));
      }
    }
  }
  if (collisions != nullptr && !active.collision_pairs.empty()) {
    collision_term_ = static_cast<int>(terms_.size());
    terms_.push_back(std::make_unique<CollisionConstraint>(
        system, layout_, *collisions, active.collision_pairs, options.collision_margin));
  }
  for (const auto& t : terms_) {
    row_offset_.push_back(num_rows_);
    num_rows_ += t->rows();
    blocks_.emplace_back(t->rows(), static_cast<int>(t->columns().size()));
  }
  cost_ =
      std::make_unique<PostureCost>(system, layout_, query.goal, query.warm_start, query.weights,
                                    query.type == QueryType::kType3 ? query.added : SurfacePair{},
                                    query.surface_targets, options.force_regularization);
}

InverseStanceProblem::~InverseStanceProblem() = default;

void InverseStanceProblem::VariableBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  lower->setConstant(layout_.num_variables, -kInf);
  upper->setConstant(layout_.num_variables, kInf);
  for (int r : query_.component) {
    const RobotModel& m = system_.robot(r);
    const int o = layout_.q_offset[static_cast<size_t>(r)];
    if (HasFreeFlyer(m.kind())) {
      lower->segment<4>(o + 3).setConstant(-1.1);
      upper->segment<4>(o + 3).setConstant(1.1);
    }
    for (int b : m.moving_joint_bodies()) {
      const JointLimits& l = m.body(b).joint.limits;
      const int i = o + m.body(b).joint.q_index;
      if (std::isfinite(l.lower)) (*lower)[i] = l.lower;
      if (std::isfinite(l.upper)) (*upper)[i] = l.upper;
    }
  }
  for (const ForceBlock& b : layout_.forces) {
    if (b.patch.type == ContactType::kBilateral) {
      lower->segment(b.offset, b.size).setConstant(-options_.bilateral_bound / layout_.force_scale);
      upper->segment(b.offset, b.size).setConstant(options_.bilateral_bound / layout_.force_scale);
    }
  }
}

void InverseStanceProblem::ConstraintBounds(Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  lower->resize(num_rows_);
  upper->resize(num_rows_);
  for (size_t t = 0; t < terms_.size(); ++t) {
    terms_[t]->Bounds(lower->segment(row_offset_[t], terms_[t]->rows()),
                      upper->segment(row_offset_[t], terms_[t]->rows()));
  }
}

Eigen::VectorXd InverseStanceProblem::InitialPoint() const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(layout_.num_variables);
  Eigen::VectorXd lo, hi;
  VariableBounds(&lo, &hi);
  for (int r : query_.component) {
    x.segment(layout_.q_offset[static_cast<size_t>(r)], system_.robot(r).nq()) =
        query_.warm_start[static_cast<size_t>(r)];
  }
  if (layout_.placement_offset >= 0) {
    x.segment<3>(layout_.placement_offset) << initial_placement_.x, initial_placement_.y,
        initial_placement_.theta;
  }
  // Unilateral forces start pushing along the bearer normals, one share of the weight each
  // (force_scale is that share); grasps start at zero.
  for (const ForceBlock& b : layout_.forces) {
    if (b.patch.type == ContactType::kBilateral) continue;
    const Vector3 z = system_.ComputeSurfaceFrameAt(b.patch.bearer, query_.warm_start).z;
    for (int k = 0; k < b.size / 3; ++k) x.segment<3>(b.offset + 3 * k) = z;
  }
  return x.cwiseMax(lo).cwiseMin(hi);
}

void InverseStanceProblem::Refresh(const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (point_valid_ && point_->x() == x) return;
  point_->Update(x);
  point_valid_ = true;
}

void InverseStanceProblem::JacobianStructure(std::vector<int>* rows, std::vector<int>* cols) const {
  rows->clear();
  cols->clear();
  for (size_t t = 0; t < terms_.size(); ++t) {
    for (int i = 0; i < terms_[t]->rows(); ++i) {
      for (int c : terms_[t]->columns()) {
        rows->push_back(row_offset_[t] + i);
        cols->push_back(c);
      }
    }
  }
}

double InverseStanceProblem::Cost(const Eigen::Ref<const Eigen::VectorXd>& x) {
  Refresh(x);
  return cost_->Value(*point_);
}

void InverseStanceProblem::CostGradient(const Eigen::Ref<const Eigen::VectorXd>& x,
                                        Eigen::Ref<Eigen::VectorXd> grad) {
  Refresh(x);
  cost_->Gradient(*point_, grad);
}

void InverseStanceProblem::Constraints(const Eigen::Ref<const Eigen::VectorXd>& x,
                                       Eigen::Ref<Eigen::VectorXd> g) {
  Refresh(x);
  for (size_t t = 0; t < terms_.size(); ++t) {
    terms_[t]->Evaluate(*point_, g.segment(row_offset_[t], terms_[t]->rows()));
  }
}

void InverseStanceProblem::JacobianValues(const Eigen::Ref<const Eigen::VectorXd>& x,
                                          double* values) {
  Refresh(x);
  size_t k = 0;
  for (size_t t = 0; t < terms_.size(); ++t) {
    Eigen::MatrixXd& block = blocks_[t];
    block.setZero();
    terms_[t]->Jacobian(*point_, block);
    for (int i = 0; i < block.rows(); ++i) {
      for (int j = 0; j < block.cols(); ++j) values[k++] = block(i, j);
    }
  }
}

Eigen::MatrixXd InverseStanceProblem::DenseJacobian(const Eigen::Ref<const Eigen::VectorXd>& x) {
  std::vector<int> rows, cols;
  JacobianStructure(&rows, &cols);
  std::vector<double> values(rows.size());
  JacobianValues(x, values.data());
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(num_rows_, layout_.num_variables);
  for (size_t k = 0; k < rows.size(); ++k) J(rows[k], cols[k]) += values[k];
  return J;
}

void InverseStanceProblem::HessianStructure(std::vector<int>* rows, std::vector<int>* cols) const {
  rows->clear();
  cols->clear();
  const int n = layout_.num_variables;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      rows->push_back(i);
      cols->push_back(j);
    }
  }
}

Eigen::VectorXd InverseStanceProblem::LagrangianGradient(
    const Eigen::Ref<const Eigen::VectorXd>& x, double sigma,
    const Eigen::Ref<const Eigen::VectorXd>& lambda) {
  Eigen::VectorXd grad(layout_.num_variables);
  LagrangianGradientInto(x, sigma, lambda, grad);
  return grad;
}

void InverseStanceProblem::LagrangianGradientInto(const Eigen::Ref<const Eigen::VectorXd>& x,
                                                  double sigma,
                                                  const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                                  Eigen::Ref<Eigen::VectorXd> grad) {
  Refresh(x);
  grad.setZero();
  cost_->Gradient(*point_, grad);
  grad *= sigma;
  for (size_t t = 0; t < terms_.size(); ++t) {
    if (static_cast<int>(t) == collision_term_) continue;
    const ConstraintTerm& term = *terms_[t];
    const std::vector<int>& cols = term.columns();
    Eigen::MatrixXd& block = blocks_[t];
    block.setZero();
    term.Jacobian(*point_, block);
    const auto multipliers = lambda.segment(row_offset_[t], term.rows());
    for (size_t c = 0; c < cols.size(); ++c) {
      grad[cols[c]] += block.col(static_cast<int>(c)).dot(multipliers);
    }
  }
}

void InverseStanceProblem::HessianValues(const Eigen::Ref<const Eigen::VectorXd>& x, double sigma,
                                         const Eigen::Ref<const Eigen::VectorXd>& lambda,
                                         double* values) {
  const int n = layout_.num_variables;
  hessian_base_.resize(n);
  hessian_.resize(n, n);
  hessian_x_ = x;
  LagrangianGradientInto(x, sigma, lambda, hessian_base_);
  for (int j = 0; j < n; ++j) {
    // The step that balances truncation against rounding for a forward difference.
    const double h = 1e-7 * std::max(1.0, std::abs(x[j]));
    hessian_x_[j] = x[j] + h;
    LagrangianGradientInto(hessian_x_, sigma, lambda, hessian_.col(j));
    hessian_.col(j) = (hessian_.col(j) - hessian_base_) / h;
    hessian_x_[j] = x[j];
  }
  Refresh(x);
  size_t k = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) values[k++] = 0.5 * (hessian_(i, j) + hessian_(j, i));
  }
}

SystemConfiguration InverseStanceProblem::ConfigurationAt(
    const Eigen::Ref<const Eigen::VectorXd>& x) {
  Refresh(x);
  SystemConfiguration q = point_->q();
  for (int r : query_.component) {
    if (HasFreeFlyer(system_.robot(r).kind())) q[static_cast<size_t>(r)].segment<4>(3).normalize();
  }
  return q;
}

std::vector<ContactForce> InverseStanceProblem::ForcesAt(
    const Eigen::Ref<const Eigen::VectorXd>& x) const {
  std::vector<ContactForce> out(force_stance_.size());
  for (size_t k = 0; k < force_stance_.size(); ++k) {
    const ContactPatch patch = MakeContactPatch(system_, force_stance_.contacts()[k]);
    out[k].vertex_forces.assign(patch.type == ContactType::kBilateral ? 0 : patch.p_bearer.size(),
                                Vector3::Zero());
  }
  for (const ForceBlock& b : layout_.forces) {
    ContactForce& f = out[static_cast<size_t>(b.contact)];
    if (b.patch.type == ContactType::kBilateral) {
      f.wrench = layout_.force_scale * x.segment<6>(b.offset);
    } else {
      for (size_t v = 0; v < f.vertex_forces.size(); ++v) {
        f.vertex_forces[v] = layout_.force_scale * x.segment<3>(b.offset + 3 * static_cast<int>(v));
      }
    }
  }
  return out;
}

Placement InverseStanceProblem::PlacementAt(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (layout_.placement_offset < 0) return Placement{};
  const int o = layout_.placement_offset;
  return Placement{x[o], x[o + 1], x[o + 2]};
}

std::string InverseStanceProblem::RowName(int row) const {
  for (size_t t = 0; t < terms_.size(); ++t) {
    if (row < row_offset_[t] + terms_[t]->rows()) return terms_[t]->name();
  }
  return "?";
}

}  // namespace mcsp
