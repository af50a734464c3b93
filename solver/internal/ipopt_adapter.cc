#include "solver/internal/ipopt_adapter.h"

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <IpTimingStatistics.hpp>
#include <IpUtils.hpp>
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <limits>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/input_file.h"
#include "solver/internal/ma27_interface.h"

namespace mcsp::internal {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// Up to this many KKT rows internal/kkt_ldlt.h, past it MUMPS. Measured (AMD EPYC, 2 cores): the
// humanoid's 231 rows and the ball's 333 solved 2.5x and 3.5x faster per solve in their plans;
// the table's 661 rows took 0.96 s per solve against MUMPS's 0.52 s in table_carry's plan (the
// sparse phase's scatter updates grow with the square of the rows it condenses).
constexpr int kOwnKktRowLimit = 500;

// Adds the time from construction to destruction to *total.
class EvaluationTimer {
 public:
  explicit EvaluationTimer(double* total)
      : total_(total), start_(std::chrono::steady_clock::now()) {}
  ~EvaluationTimer() {
    *total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  EvaluationTimer(const EvaluationTimer&) = delete;
  EvaluationTimer& operator=(const EvaluationTimer&) = delete;

 private:
  double* total_;
  std::chrono::steady_clock::time_point start_;
};

// A sparse structure into Ipopt's arrays (the first call of eval_jac_g and eval_h).
bool CopyStructure(const std::vector<int>& rows, const std::vector<int>& cols, Index nele,
                   Index* iRow, Index* jCol) {
  if (static_cast<size_t>(nele) != rows.size()) return false;
  std::copy(rows.begin(), rows.end(), iRow);
  std::copy(cols.begin(), cols.end(), jCol);
  return true;
}

// CPU time of the calling thread. The time bound of a solve is in CPU time, not wall time, so
// that a loaded machine (ctest -j, two workers on one core) gives the same answers as an idle
// one. Read once per Ipopt iteration: a system call of about a microsecond, where Ipopt's
// thousands of timer reads per solve use the monotonic clock (Ipopt::CpuTime below).
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

class StanceTnlp : public Ipopt::TNLP {
 public:
  StanceTnlp(InverseStanceProblem* p, const SolverOptions& options)
      : p_(p),
        tolerance_(options.acceptable_constraint_tolerance),
        stall_iterations_(options.stall_iterations),
        stall_improvement_(options.stall_improvement),
        exact_hessian_(options.hessian == HessianSource::kDifferences),
        max_cpu_s_(options.max_solve_time_s),
        cpu_start_s_(ThreadCpuSeconds()) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = p_->num_variables();
    m = p_->num_constraints();
    p_->JacobianStructure(&rows_, &cols_);
    nnz_jac_g = static_cast<Index>(rows_.size());
    if (exact_hessian_) {
      p_->HessianStructure(&h_rows_, &h_cols_);
      nnz_h_lag = static_cast<Index>(h_rows_.size());
    } else {
      nnz_h_lag = 0;  // limited-memory Hessian
    }
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    Eigen::VectorXd lo, hi;
    p_->VariableBounds(&lo, &hi);
    Eigen::Map<Eigen::VectorXd>(x_l, n) = lo;
    Eigen::Map<Eigen::VectorXd>(x_u, n) = hi;
    p_->ConstraintBounds(&lo, &hi);
    Eigen::Map<Eigen::VectorXd>(g_l, m) = lo;
    Eigen::Map<Eigen::VectorXd>(g_u, m) = hi;
    x_lo_ = Eigen::Map<Eigen::VectorXd>(x_l, n);
    x_hi_ = Eigen::Map<Eigen::VectorXd>(x_u, n);
    g_lo_ = lo;
    g_hi_ = hi;
    return true;
  }

  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    Eigen::Map<Eigen::VectorXd>(x, n) = p_->InitialPoint();
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    const EvaluationTimer timer(&evaluation_s_);
    obj = p_->Cost(Eigen::Map<const Eigen::VectorXd>(x, n));
    return std::isfinite(obj);
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    const EvaluationTimer timer(&evaluation_s_);
    Eigen::Map<Eigen::VectorXd> g(grad, n);
    p_->CostGradient(Eigen::Map<const Eigen::VectorXd>(x, n), g);
    return g.allFinite();
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    const EvaluationTimer timer(&evaluation_s_);
    Eigen::Map<Eigen::VectorXd> gm(g, m);
    const Eigen::Map<const Eigen::VectorXd> xm(x, n);
    p_->Constraints(xm, gm);
    if (!gm.allFinite()) return false;
    KeepIfFeasible(xm, gm);
    return true;
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) return CopyStructure(rows_, cols_, nele, iRow, jCol);
    const EvaluationTimer timer(&evaluation_s_);
    p_->JacobianValues(Eigen::Map<const Eigen::VectorXd>(x, n), values);
    return Eigen::Map<Eigen::VectorXd>(values, nele).allFinite();
  }

  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda,
              bool, Index nele, Index* iRow, Index* jCol, Number* values) override {
    if (!exact_hessian_) return false;
    if (values == nullptr) return CopyStructure(h_rows_, h_cols_, nele, iRow, jCol);
    const EvaluationTimer timer(&evaluation_s_);
    p_->HessianValues(Eigen::Map<const Eigen::VectorXd>(x, n), obj_factor,
                      Eigen::Map<const Eigen::VectorXd>(lambda, m), values);
    return Eigen::Map<Eigen::VectorXd>(values, nele).allFinite();
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj,
                         const Ipopt::IpoptData* data, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    cost_ = obj;
    iterations_ = data ? data->iter_count() : 0;
    if (data != nullptr) {
      // IpoptData offers its timers only through a non-const accessor; they are only read.
      Ipopt::TimingStatistics& t = const_cast<Ipopt::IpoptData*>(data)->TimingStats();
      algorithm_s_ = t.OverallAlgorithm().TotalWallclockTime();
      linear_algebra_s_ = t.LinearSystemSymbolicFactorization().TotalWallclockTime() +
                          t.LinearSystemFactorization().TotalWallclockTime() +
                          t.LinearSystemBackSolve().TotalWallclockTime();
    }
  }

  // Ends the run (User_Requested_Stop) once the lowest feasible cost has stalled, or once the
  // run has used its CPU time.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iteration_ = iter;
    if (ThreadCpuSeconds() - cpu_start_s_ > max_cpu_s_) {
      timed_out_ = true;
      return false;
    }
    if (stall_iterations_ <= 0 || feasible_x_.size() == 0) return true;
    stalled_ = iter - improved_at_ >= stall_iterations_;
    return !stalled_;
  }

  bool stalled_ = false;
  bool timed_out_ = false;
  double algorithm_s_ = 0.0;
  double linear_algebra_s_ = 0.0;
  double evaluation_s_ = 0.0;

  Eigen::VectorXd x_;
  double cost_ = 0.0;
  int iterations_ = 0;
  // The lowest-cost point Ipopt evaluated that meets every constraint and bound to the
  // tolerance: a posture the planner can use even when Ipopt stops without converging (an
  // L-BFGS run can sit feasible for hundreds of iterations with its dual error not settling).
  Eigen::VectorXd feasible_x_;
  double feasible_cost_ = std::numeric_limits<double>::infinity();

 private:
  void KeepIfFeasible(const Eigen::Map<const Eigen::VectorXd>& x,
                      const Eigen::Map<Eigen::VectorXd>& g) {
    const double violation =
        std::max({(g_lo_ - g).cwiseMax(0.0).maxCoeff(), (g - g_hi_).cwiseMax(0.0).maxCoeff(),
                  (x_lo_ - x).cwiseMax(0.0).maxCoeff(), (x - x_hi_).cwiseMax(0.0).maxCoeff()});
    if (violation > tolerance_) return;
    const double cost = p_->Cost(x);
    if (!(cost < feasible_cost_)) return;
    // The stall clock restarts on the first feasible point and on every drop that counts.
    if (feasible_x_.size() == 0 ||
        cost < reference_cost_ - stall_improvement_ * std::abs(reference_cost_)) {
      reference_cost_ = cost;
      improved_at_ = iteration_;
    }
    feasible_cost_ = cost;
    feasible_x_ = x;
  }

  InverseStanceProblem* p_;
  double tolerance_;
  int stall_iterations_;
  double stall_improvement_;
  Index iteration_ = 0;
  Index improved_at_ = 0;
  double reference_cost_ = std::numeric_limits<double>::infinity();
  bool exact_hessian_;
  double max_cpu_s_;
  double cpu_start_s_;
  std::vector<int> rows_, cols_, h_rows_, h_cols_;
  Eigen::VectorXd x_lo_, x_hi_, g_lo_, g_hi_;
};

InverseStanceStatus Map(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      return InverseStanceStatus::kSolved;
    case Ipopt::Infeasible_Problem_Detected:
      return InverseStanceStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded:
      return InverseStanceStatus::kIterationLimit;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return InverseStanceStatus::kTimeLimit;
    default:
      return InverseStanceStatus::kNumericalTrouble;
  }
}

// MCSP_IPOPT_PRINT_LEVEL (0-12) shows Ipopt's iteration log, for diagnosing a query; it does
// not change results. Anything else in it is refused by name rather than read as 0.
int PrintLevelFromEnvironment() {
  const char* level = std::getenv("MCSP_IPOPT_PRINT_LEVEL");
  if (level == nullptr || *level == '\0') return 0;
  char* end = nullptr;
  const long value = std::strtol(level, &end, 10);
  MCSP_THROW_UNLESS(*end == '\0' && value >= 0 && value <= 12,
                    std::string("MCSP_IPOPT_PRINT_LEVEL: '") + level + "' is not an integer 0..12");
  return static_cast<int>(value);
}

}  // namespace

struct IpoptRunner::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  SolverOptions options;
  bool linear_solver_from_file = false;  // MCSP_IPOPT_OPTIONS_FILE named one: it wins
};

IpoptRunner::IpoptRunner(const SolverOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->app = IpoptApplicationFactory();
  Ipopt::IpoptApplication& app = *impl_->app;
  app.Options()->SetIntegerValue("print_level", PrintLevelFromEnvironment());
  app.Options()->SetStringValue("sb", "yes");
  // First derivatives are analytic; second derivatives are differences of them, or L-BFGS.
  app.Options()->SetStringValue(
      "hessian_approximation",
      impl_->options.hessian == HessianSource::kDifferences ? "exact" : "limited-memory");
  app.Options()->SetIntegerValue("limited_memory_max_history", 10);
  app.Options()->SetStringValue(
      "limited_memory_aug_solver",
      options.lbfgs_system == LbfgsSystem::kExtended ? "extended" : "sherman-morrison");
  // The linear solver is chosen per problem (Run); these apply when it is ours (ma27). Its
  // analysis asks for exactly the workspace it needs, and there is no HSL scaling (MC19) to load.
  app.Options()->SetNumericValue("ma27_la_init_factor", 1.0);
  app.Options()->SetNumericValue("ma27_liw_init_factor", 1.0);
  app.Options()->SetStringValue("linear_system_scaling", "none");
  app.Options()->SetStringValue("mu_strategy", "adaptive");
  app.Options()->SetNumericValue("tol", options.tolerance);
  app.Options()->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  // The planner needs a feasible posture near the optimum, not the optimum to 1e-6: stop once
  // the constraints hold to the strict tolerance and the cost has settled.
  app.Options()->SetNumericValue("acceptable_tol", options.acceptable_tolerance);
  app.Options()->SetNumericValue("acceptable_dual_inf_tol", 1e10);
  app.Options()->SetNumericValue("acceptable_compl_inf_tol", 1e-2);
  app.Options()->SetNumericValue("acceptable_constr_viol_tol",
                                 options.acceptable_constraint_tolerance);
  app.Options()->SetNumericValue("acceptable_obj_change_tol", 1e-4);
  app.Options()->SetIntegerValue("acceptable_iter", 2);
  app.Options()->SetIntegerValue("max_iter", options.max_iterations);
  // The time bound is StanceTnlp's (thread CPU time, checked each iteration); Ipopt's own
  // max_cpu_time would read the replaced, monotonic clock below.
  app.Options()->SetNumericValue("max_cpu_time", 1e20);
  // The warm start is usually close to the answer: do not push it far from the bounds.
  app.Options()->SetNumericValue("bound_push", 1e-6);
  app.Options()->SetNumericValue("bound_frac", 1e-6);
  // Options come from here only, never from a stray ipopt.opt in the working directory: the
  // same query must give the same result wherever it runs. For tuning experiments an Ipopt
  // options file can be named explicitly in MCSP_IPOPT_OPTIONS_FILE.
  const char* tuning = std::getenv("MCSP_IPOPT_OPTIONS_FILE");
  if (tuning != nullptr) CheckInputFile(tuning, kMaxTextFileBytes, "MCSP_IPOPT_OPTIONS_FILE");
  std::istringstream no_options_file;
  const Ipopt::ApplicationReturnStatus init =
      tuning ? app.Initialize(std::string(tuning)) : app.Initialize(no_options_file);
  MCSP_THROW_UNLESS(init == Ipopt::Solve_Succeeded, "Ipopt failed to initialise");
  std::string named;
  impl_->linear_solver_from_file =
      tuning != nullptr && app.Options()->GetStringValue("linear_solver", named, "");
}

IpoptRunner::~IpoptRunner() = default;

IpoptOutcome IpoptRunner::Run(InverseStanceProblem* problem) {
  // Ipopt's KKT matrix has a row per variable, per constraint and per inequality's slack.
  const int kkt_rows = problem->num_variables() + 2 * problem->num_constraints();
  const bool own = impl_->options.kkt_solver == KktSolver::kAuto && kkt_rows <= kOwnKktRowLimit;
  if (own) RegisterOwnMa27();
  if (!impl_->linear_solver_from_file) {
    impl_->app->Options()->SetStringValue("linear_solver", own ? "ma27" : "mumps");
  }
  Ipopt::SmartPtr<StanceTnlp> tnlp = new StanceTnlp(problem, impl_->options);
  const Ipopt::ApplicationReturnStatus s = impl_->app->OptimizeTNLP(tnlp);
  IpoptOutcome out;
  out.status = static_cast<int>(s);
  out.mapped = Map(s);
  out.x = tnlp->x_.size() ? tnlp->x_ : problem->InitialPoint();
  out.cost = tnlp->cost_;
  // Out of iterations or time, or stalled, with a feasible point met on the way: that is a posture
  // in static equilibrium (the validator still checks it); the cost was only a preference.
  if (tnlp->timed_out_) out.mapped = InverseStanceStatus::kTimeLimit;
  const bool stopped = out.mapped == InverseStanceStatus::kIterationLimit ||
                       out.mapped == InverseStanceStatus::kTimeLimit || tnlp->stalled_;
  if (stopped && tnlp->feasible_x_.size()) {
    out.x = tnlp->feasible_x_;
    out.cost = tnlp->feasible_cost_;
    out.mapped = InverseStanceStatus::kSolved;
  }
  out.iterations = tnlp->iterations_;
  out.algorithm_s = tnlp->algorithm_s_;
  out.linear_algebra_s = tnlp->linear_algebra_s_;
  out.evaluation_s = tnlp->evaluation_s_;
  if (Ipopt::IsValid(impl_->app->Statistics())) {
    out.iterations = impl_->app->Statistics()->IterationCount();
  }
  return out;
}

}  // namespace mcsp::internal

// Ipopt's clock, replaced. Ipopt 3.11 times every task it runs (TimedTask: CpuTime() and
// SysTime() at each start and end): about 4,500 calls in one humanoid posture solve, each a
// getrusage system call of 1.25 us on our 2-core machines (a thread CPU-time clock costs the
// same), a quarter of the solve once the KKT solver stopped dominating. libipopt calls both
// through its PLT, so these definitions, in the file every program using IpoptRunner links,
// take the place of Ipopt's own: CpuTime reads the monotonic clock (vDSO, 0.03 us) and SysTime
// reports no system time. Ipopt reads them for its timing statistics (and for max_cpu_time,
// which is therefore left unbounded: SolverOptions::max_solve_time_s is enforced in CPU time by
// StanceTnlp). Test: IpoptClock.IsTheMonotonicClock.
namespace Ipopt {

Number CpuTime() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Number SysTime() { return 0.0; }

}  // namespace Ipopt
