// Ipopt's clock is the monotonic one (internal/ipopt_adapter.cc replaces Ipopt::CpuTime, whose
// getrusage calls were a quarter of a posture solve): a run that sleeps in its evaluations
// reports the sleep as "CPU time", which getrusage never would. The run goes through libipopt
// itself, so this shows libipopt's own calls reach the replacement.
#include <gtest/gtest.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <sstream>
#include <thread>

#include "solver/inverse_stance_solver.h"

namespace mcsp {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// min (x - 1)^2, sleeping in every cost evaluation.
class SleepyParabola : public Ipopt::TNLP {
 public:
  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = 1;
    m = 0;
    nnz_jac = nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number*, Number*) override {
    xl[0] = -10.0;
    xu[0] = 10.0;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    x[0] = 5.0;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ++evaluations;
    f = (x[0] - 1.0) * (x[0] - 1.0);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    g[0] = 2.0 * (x[0] - 1.0);
    return true;
  }
  bool eval_g(Index, const Number*, bool, Index, Number*) override { return true; }
  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index*, Index*, Number*) override {
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number*, const Number*, const Number*,
                         Index, const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {}
  int evaluations = 0;
};

TEST(IpoptClock, IsTheMonotonicClock) {
  // Link in the file that holds the replacement, as every mcsp program does.
  (void)sizeof(InverseStanceSolver);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  std::istringstream no_options;
  ASSERT_EQ(app->Initialize(no_options), Ipopt::Solve_Succeeded);
  Ipopt::SmartPtr<SleepyParabola> nlp = new SleepyParabola;
  const Ipopt::ApplicationReturnStatus s = app->OptimizeTNLP(nlp);
  EXPECT_TRUE(s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level) << s;
  ASSERT_GT(nlp->evaluations, 0);
  // Slept 10 ms per evaluation; getrusage would count none of it.
  EXPECT_GE(app->Statistics()->TotalCpuTime(), 0.9 * 0.010 * nlp->evaluations);
  EXPECT_EQ(app->Statistics()->TotalSysTime(), 0.0);
}

}  // namespace
}  // namespace mcsp
