#include "transport/wire_conversion.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace mcsp::transport {
namespace {

// --- writing -------------------------------------------------------------------------------

char* Dup(const std::string& s) { return dds_string_dup(s.c_str()); }

// Sizes a wire sequence; its buffer is zeroed, so nested sequences start empty.
template <class Seq>
auto* Resize(Seq* seq, size_t n) {
  using Element = std::remove_pointer_t<decltype(seq->_buffer)>;
  seq->_length = seq->_maximum = static_cast<uint32_t>(n);
  seq->_release = true;
  seq->_buffer = nullptr;
  if (n > 0) {
    seq->_buffer = static_cast<Element*>(dds_alloc(n * sizeof(Element)));
    std::memset(seq->_buffer, 0, n * sizeof(Element));
  }
  return seq->_buffer;
}

mcsp_wire_SurfacePair PairToWire(const SurfacePair& p) { return {p.r1, p.s1, p.r2, p.s2}; }

void StanceToWire(const Stance& s, dds_sequence_mcsp_wire_Contact* w) {
  mcsp_wire_Contact* out = Resize(w, s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    const Contact& c = s.contacts()[i];
    out[i] = {PairToWire(c.pair), c.placement.x, c.placement.y, c.placement.theta};
  }
}

void ConfigurationToWire(const SystemConfiguration& q,
                         dds_sequence_mcsp_wire_RobotConfiguration* w) {
  mcsp_wire_RobotConfiguration* out = Resize(w, q.size());
  for (size_t r = 0; r < q.size(); ++r) {
    double* d = Resize(&out[r].q, static_cast<size_t>(q[r].size()));
    for (Eigen::Index i = 0; i < q[r].size(); ++i) d[i] = q[r][i];
  }
}

void ForcesToWire(const std::vector<ContactForce>& forces, dds_sequence_mcsp_wire_ContactForce* w) {
  mcsp_wire_ContactForce* out = Resize(w, forces.size());
  for (size_t k = 0; k < forces.size(); ++k) {
    const ContactForce& f = forces[k];
    double* d = Resize(&out[k].vertex_forces, 3 * f.vertex_forces.size());
    for (size_t i = 0; i < f.vertex_forces.size(); ++i)
      for (int j = 0; j < 3; ++j) d[3 * i + j] = f.vertex_forces[i][j];
    for (int j = 0; j < 6; ++j) out[k].wrench[j] = f.wrench[j];
  }
}

// --- reading -------------------------------------------------------------------------------

std::string Str(const char* s) { return s ? std::string(s) : std::string(); }

double Finite(double v, const char* field) {
  if (!std::isfinite(v)) throw WireError(std::string(field) + ": not a finite number");
  return v;
}

SurfacePair PairFromWire(const mcsp_wire_SurfacePair& p) { return {p.r1, p.s1, p.r2, p.s2}; }

Stance StanceFromWire(const dds_sequence_mcsp_wire_Contact& w, const char* field) {
  std::vector<Contact> contacts;
  contacts.reserve(w._length);
  for (uint32_t i = 0; i < w._length; ++i) {
    const mcsp_wire_Contact& c = w._buffer[i];
    contacts.push_back(
        {PairFromWire(c.pair), {Finite(c.x, field), Finite(c.y, field), Finite(c.theta, field)}});
  }
  try {
    return Stance(std::move(contacts));
  } catch (const InputError& e) {
    throw WireError(std::string(field) + ": " + e.what());
  }
}

SystemConfiguration ConfigurationFromWire(const dds_sequence_mcsp_wire_RobotConfiguration& w,
                                          const char* field) {
  SystemConfiguration q(w._length);
  for (uint32_t r = 0; r < w._length; ++r) {
    const dds_sequence_double& d = w._buffer[r].q;
    q[r].resize(d._length);
    for (uint32_t i = 0; i < d._length; ++i) q[r][i] = Finite(d._buffer[i], field);
  }
  return q;
}

std::vector<ContactForce> ForcesFromWire(const dds_sequence_mcsp_wire_ContactForce& w,
                                         const char* field) {
  std::vector<ContactForce> forces(w._length);
  for (uint32_t k = 0; k < w._length; ++k) {
    const mcsp_wire_ContactForce& f = w._buffer[k];
    if (f.vertex_forces._length % 3 != 0)
      throw WireError(std::string(field) + ": vertex forces are not 3-vectors");
    forces[k].vertex_forces.resize(f.vertex_forces._length / 3);
    for (uint32_t i = 0; i < f.vertex_forces._length; ++i)
      forces[k].vertex_forces[i / 3][i % 3] = Finite(f.vertex_forces._buffer[i], field);
    for (int j = 0; j < 6; ++j) forces[k].wrench[j] = Finite(f.wrench[j], field);
  }
  return forces;
}

PlanStatus PlanStatusFromString(const std::string& s) {
  for (PlanStatus p : {PlanStatus::kSolved, PlanStatus::kTimeLimit, PlanStatus::kExpansionLimit,
                       PlanStatus::kExhausted, PlanStatus::kStartInfeasible, PlanStatus::kInvalid})
    if (s == ToString(p)) return p;
  throw WireError("plan status: unknown value '" + s + "'");
}

}  // namespace

const char* ToString(WorkerRole role) { return role == WorkerRole::kAgent ? "agent" : "solver"; }

std::string PeerName(const PeerKey& peer) {
  // The GUID prefix is 12 bytes; the last 4 are the participant's entity id, always the same.
  std::string s;
  char b[3];
  for (size_t i = 0; i < 12; ++i) {
    std::snprintf(b, sizeof(b), "%02x", peer.bytes[i]);
    s += b;
  }
  return s;
}

void ToWire(const ScenarioMessage& m, mcsp_wire_Scenario* w) {
  w->plan_id = Dup(m.plan_id);
  w->source = Dup(m.source);
  w->text = Dup(m.text);
  mcsp_wire_UrdfFile* u = Resize(&w->urdfs, m.urdfs.size());
  for (size_t i = 0; i < m.urdfs.size(); ++i) {
    u[i].path = Dup(m.urdfs[i].path);
    u[i].text = Dup(m.urdfs[i].text);
  }
  mcsp_wire_MeshHull* h = Resize(&w->mesh_hulls, m.mesh_hulls.size());
  for (size_t i = 0; i < m.mesh_hulls.size(); ++i) {
    const MeshHullText& t = m.mesh_hulls[i];
    h[i].urdf = Dup(t.urdf);
    h[i].filename = Dup(t.filename);
    for (int k = 0; k < 3; ++k) h[i].scale[k] = t.scale[k];
    double* v = Resize(&h[i].vertices, 3 * t.hull.vertices.size());
    for (size_t j = 0; j < t.hull.vertices.size(); ++j) {
      for (int k = 0; k < 3; ++k) v[3 * j + static_cast<size_t>(k)] = t.hull.vertices[j][k];
    }
    int32_t* tri = Resize(&h[i].triangles, 3 * t.hull.triangles.size());
    for (size_t j = 0; j < t.hull.triangles.size(); ++j) {
      for (size_t k = 0; k < 3; ++k) tri[3 * j + k] = t.hull.triangles[j][k];
    }
  }
}

ScenarioMessage FromWire(const mcsp_wire_Scenario& w) {
  ScenarioMessage m;
  m.plan_id = Str(w.plan_id);
  m.source = Str(w.source);
  m.text = Str(w.text);
  if (w.urdfs._length > kMaxScenarioTexts)
    throw WireError("scenario: " + std::to_string(w.urdfs._length) + " URDF texts, more than " +
                    std::to_string(kMaxScenarioTexts));
  uint64_t bytes = m.text.size();
  for (uint32_t i = 0; i < w.urdfs._length; ++i) {
    m.urdfs.push_back({Str(w.urdfs._buffer[i].path), Str(w.urdfs._buffer[i].text)});
    bytes += m.urdfs.back().path.size() + m.urdfs.back().text.size();
    if (bytes > kMaxScenarioTextBytes)
      throw WireError("scenario: more than " + std::to_string(kMaxScenarioTextBytes) +
                      " bytes of scenario and URDF text");
  }
  // Sizes bounded here; the loader checks each hull's shape (CheckConvexHull) before use.
  if (w.mesh_hulls._length > kMaxMeshHulls)
    throw WireError("scenario: " + std::to_string(w.mesh_hulls._length) +
                    " mesh hulls, more than " + std::to_string(kMaxMeshHulls));
  for (uint32_t i = 0; i < w.mesh_hulls._length; ++i) {
    const mcsp_wire_MeshHull& h = w.mesh_hulls._buffer[i];
    const char* field = "scenario: mesh hull";
    if (h.vertices._length % 3 != 0 || h.triangles._length % 3 != 0)
      throw WireError("scenario: mesh hull " + std::to_string(i) + " is not made of triples");
    if (h.vertices._length / 3 > static_cast<uint32_t>(kMaxHullVertices) ||
        h.triangles._length / 3 > static_cast<uint32_t>(kMaxHullTriangles))
      throw WireError("scenario: mesh hull " + std::to_string(i) + " is larger than a hull may be");
    MeshHullText t;
    t.urdf = Str(h.urdf);
    t.filename = Str(h.filename);
    for (int k = 0; k < 3; ++k) t.scale[k] = Finite(h.scale[k], field);
    t.hull.vertices.resize(h.vertices._length / 3);
    for (uint32_t j = 0; j < h.vertices._length; ++j)
      t.hull.vertices[j / 3][static_cast<int>(j % 3)] = Finite(h.vertices._buffer[j], field);
    t.hull.triangles.resize(h.triangles._length / 3);
    for (uint32_t j = 0; j < h.triangles._length; ++j)
      t.hull.triangles[j / 3][j % 3] = h.triangles._buffer[j];
    m.mesh_hulls.push_back(std::move(t));
  }
  return m;
}

void ToWire(const SolveRequestMessage& m, mcsp_wire_SolveRequest* w) {
  const InverseStanceQuery& q = m.query;
  w->plan_id = Dup(m.plan_id);
  w->request_id = m.request_id;
  w->attempt = m.attempt;
  w->worker_id = Dup(m.worker_id);
  w->query_type = static_cast<uint8_t>(static_cast<int>(q.type) + 1);
  StanceToWire(q.stance, &w->stance);
  w->removed = PairToWire(q.removed);
  w->added = PairToWire(q.added);
  mcsp_wire_SurfacePair* p = Resize(&w->persistent, q.persistent.size());
  for (size_t i = 0; i < q.persistent.size(); ++i) p[i] = PairToWire(q.persistent[i]);
  int32_t* c = Resize(&w->component, q.component.size());
  for (size_t i = 0; i < q.component.size(); ++i) c[i] = q.component[i];
  ConfigurationToWire(q.warm_start, &w->warm_start);
  ConfigurationToWire(q.goal, &w->goal);
  w->weights = {q.weights.joint,
                q.weights.base_position,
                q.weights.base_orientation,
                q.weights.surface_position,
                q.weights.surface_pull_limit,
                q.weights.surface_pull_reach};
  mcsp_wire_Clearance* h = Resize(&w->clearance, q.clearance ? 1 : 0);
  if (q.clearance) {
    const ContactClearance& c = *q.clearance;
    h[0] = {PairToWire(c.pair), c.placement.x, c.placement.y, c.placement.theta, c.gap};
  }
  w->to_convergence = q.to_convergence;
  mcsp_wire_SurfaceTarget* t = Resize(&w->surface_targets, q.surface_targets.size());
  for (size_t i = 0; i < q.surface_targets.size(); ++i) {
    t[i].surface = q.surface_targets[i].surface;
    for (int k = 0; k < 3; ++k) t[i].point[k] = q.surface_targets[i].point_W[k];
  }
}

SolveRequestMessage FromWire(const mcsp_wire_SolveRequest& w) {
  SolveRequestMessage m;
  m.plan_id = Str(w.plan_id);
  m.request_id = w.request_id;
  m.attempt = w.attempt;
  m.worker_id = Str(w.worker_id);
  InverseStanceQuery& q = m.query;
  if (w.query_type < 1 || w.query_type > 3)
    throw WireError("query_type: " + std::to_string(w.query_type) + " is not 1, 2 or 3");
  q.type = static_cast<QueryType>(w.query_type - 1);
  q.stance = StanceFromWire(w.stance, "stance");
  q.removed = PairFromWire(w.removed);
  q.added = PairFromWire(w.added);
  for (uint32_t i = 0; i < w.persistent._length; ++i)
    q.persistent.push_back(PairFromWire(w.persistent._buffer[i]));
  q.component.assign(w.component._buffer, w.component._buffer + w.component._length);
  q.warm_start = ConfigurationFromWire(w.warm_start, "warm_start");
  q.goal = ConfigurationFromWire(w.goal, "goal");
  q.weights.joint = Finite(w.weights.joint, "weights");
  q.weights.base_position = Finite(w.weights.base_position, "weights");
  q.weights.base_orientation = Finite(w.weights.base_orientation, "weights");
  q.weights.surface_position = Finite(w.weights.surface_position, "weights");
  q.weights.surface_pull_limit = Finite(w.weights.surface_pull_limit, "weights");
  q.weights.surface_pull_reach = Finite(w.weights.surface_pull_reach, "weights");
  if (w.clearance._length > 1)
    throw WireError("clearance: " + std::to_string(w.clearance._length) + " given, at most one");
  if (w.clearance._length == 1) {
    const mcsp_wire_Clearance& h = w.clearance._buffer[0];
    q.clearance = ContactClearance{
        PairFromWire(h.pair),
        {Finite(h.x, "clearance"), Finite(h.y, "clearance"), Finite(h.theta, "clearance")},
        Finite(h.gap, "clearance")};
  }
  q.to_convergence = w.to_convergence;
  if (w.surface_targets._length > kMaxSurfaceTargets)
    throw WireError("surface_targets: " + std::to_string(w.surface_targets._length) +
                    " given, at most " + std::to_string(kMaxSurfaceTargets));
  for (uint32_t i = 0; i < w.surface_targets._length; ++i) {
    const mcsp_wire_SurfaceTarget& t = w.surface_targets._buffer[i];
    SurfaceTarget target;
    target.surface = t.surface;
    for (int k = 0; k < 3; ++k) target.point_W[k] = Finite(t.point[k], "surface_targets");
    q.surface_targets.push_back(target);
  }
  return m;
}

void ToWire(const SolveResultMessage& m, mcsp_wire_SolveResult* w) {
  const InverseStanceResult& r = m.result;
  w->plan_id = Dup(m.plan_id);
  w->request_id = m.request_id;
  w->attempt = m.attempt;
  w->worker_id = Dup(m.worker_id);
  w->incarnation = m.incarnation;
  w->status = static_cast<uint8_t>(r.status);
  ConfigurationToWire(r.q, &w->q);
  StanceToWire(r.geometry, &w->geometry);
  StanceToWire(r.force_stance, &w->force_stance);
  ForcesToWire(r.forces, &w->forces);
  w->added_x = r.added_placement.x;
  w->added_y = r.added_placement.y;
  w->added_theta = r.added_placement.theta;
  w->cost = r.cost;
  w->iterations = r.iterations;
  w->ipopt_status = r.ipopt_status;
  w->solve_time_s = r.solve_time_s;
  w->message = Dup(r.message);
}

SolveResultMessage FromWire(const mcsp_wire_SolveResult& w) {
  SolveResultMessage m;
  m.plan_id = Str(w.plan_id);
  m.request_id = w.request_id;
  m.attempt = w.attempt;
  m.worker_id = Str(w.worker_id);
  m.incarnation = w.incarnation;
  InverseStanceResult& r = m.result;
  if (w.status > static_cast<uint8_t>(InverseStanceStatus::kRejected))
    throw WireError("status: unknown value " + std::to_string(w.status));
  r.status = static_cast<InverseStanceStatus>(w.status);
  r.q = ConfigurationFromWire(w.q, "q");
  r.geometry = StanceFromWire(w.geometry, "geometry");
  r.force_stance = StanceFromWire(w.force_stance, "force_stance");
  r.forces = ForcesFromWire(w.forces, "forces");
  r.added_placement = {Finite(w.added_x, "added_x"), Finite(w.added_y, "added_y"),
                       Finite(w.added_theta, "added_theta")};
  // A failed solve may report an infinite cost; only a solved one must be finite.
  r.cost = r.status == InverseStanceStatus::kSolved ? Finite(w.cost, "cost") : w.cost;
  r.iterations = w.iterations;
  r.ipopt_status = w.ipopt_status;
  r.solve_time_s = w.solve_time_s;
  r.message = Str(w.message);
  return m;
}

void ToWire(const WorkerStatusMessage& m, mcsp_wire_WorkerStatus* w) {
  w->worker_id = Dup(m.worker_id);
  w->role = Dup(ToString(m.role));
  w->robot = Dup(m.robot);
  w->capacity = m.capacity;
  w->in_flight = m.in_flight;
  w->incarnation = m.incarnation;
  w->host = Dup(m.host);
  w->pid = m.pid;
  w->solved = m.solved;
}

WorkerStatusMessage FromWire(const mcsp_wire_WorkerStatus& w) {
  WorkerStatusMessage m;
  m.worker_id = Str(w.worker_id);
  const std::string role = Str(w.role);
  if (role == "agent") {
    m.role = WorkerRole::kAgent;
  } else if (role == "solver" || role.empty()) {
    // A key-only sample (dispose, lost writer) carries no role.
    m.role = WorkerRole::kSolver;
  } else {
    throw WireError("role: unknown value '" + role + "'");
  }
  m.robot = Str(w.robot);
  m.capacity = w.capacity;
  m.in_flight = w.in_flight;
  m.incarnation = w.incarnation;
  m.host = Str(w.host);
  m.pid = w.pid;
  m.solved = w.solved;
  return m;
}

void ToWire(const PlanProgressMessage& m, mcsp_wire_PlanProgress* w) {
  w->plan_id = Dup(m.plan_id);
  w->expansions = m.expansions;
  w->tree_size = m.tree_size;
  w->queue_size = m.queue_size;
  w->best_cost = m.best_cost;
  w->solves = m.solves;
  w->elapsed_s = m.elapsed_s;
}

PlanProgressMessage FromWire(const mcsp_wire_PlanProgress& w) {
  PlanProgressMessage m;
  m.plan_id = Str(w.plan_id);
  m.expansions = w.expansions;
  m.tree_size = w.tree_size;
  m.queue_size = w.queue_size;
  m.best_cost = w.best_cost;
  m.solves = w.solves;
  m.elapsed_s = w.elapsed_s;
  return m;
}

void ToWire(const PlanMessage& m, mcsp_wire_Plan* w) {
  const Plan& p = m.plan;
  w->plan_id = Dup(m.plan_id);
  w->status = Dup(ToString(p.status));
  w->planner = Dup(p.planner);
  w->message = Dup(p.message);
  mcsp_wire_PlanStep* steps = Resize(&w->steps, p.steps.size());
  for (size_t i = 0; i < p.steps.size(); ++i) {
    const PlanStep& s = p.steps[i];
    steps[i].change = Dup(s.change);
    StanceToWire(s.stance, &steps[i].stance);
    StanceToWire(s.geometry, &steps[i].geometry);
    StanceToWire(s.force_stance, &steps[i].force_stance);
    ForcesToWire(s.forces, &steps[i].forces);
    ConfigurationToWire(s.q, &steps[i].q);
  }
  w->tree_size = p.stats.tree_size;
  w->expansions = p.stats.expansions;
  w->solves = p.stats.solves();
  w->wall_time_s = p.stats.wall_time_s;
}

PlanMessage FromWire(const mcsp_wire_Plan& w) {
  PlanMessage m;
  m.plan_id = Str(w.plan_id);
  Plan& p = m.plan;
  p.status = PlanStatusFromString(Str(w.status));
  p.planner = Str(w.planner);
  p.message = Str(w.message);
  for (uint32_t i = 0; i < w.steps._length; ++i) {
    const mcsp_wire_PlanStep& s = w.steps._buffer[i];
    PlanStep step;
    step.change = Str(s.change);
    step.stance = StanceFromWire(s.stance, "steps.stance");
    step.geometry = StanceFromWire(s.geometry, "steps.geometry");
    step.force_stance = StanceFromWire(s.force_stance, "steps.force_stance");
    step.forces = ForcesFromWire(s.forces, "steps.forces");
    step.q = ConfigurationFromWire(s.q, "steps.q");
    p.steps.push_back(std::move(step));
  }
  p.stats.steps = static_cast<int>(p.steps.size());
  p.stats.tree_size = w.tree_size;
  p.stats.expansions = w.expansions;
  p.stats.wall_time_s = w.wall_time_s;
  return m;
}

}  // namespace mcsp::transport
