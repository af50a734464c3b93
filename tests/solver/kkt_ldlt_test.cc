// The KKT factorization behind Ipopt's MA27 interface (solver/internal/kkt_ldlt.h): solutions
// and inertia against Eigen's dense decompositions, on matrices shaped like Ipopt's (primal
// block, slacks, equality and inequality rows) across the barrier's range of slack weights, and
// on singular, repeated-entry and short-workspace cases.
#include "solver/internal/kkt_ldlt.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

namespace mcsp::internal {
namespace {

// One triangle of a dense symmetric matrix as 1-based coordinates, as Ipopt hands them over.
struct Triplets {
  std::vector<int> irn, icn;
  std::vector<double> values;
  KktStructure structure(int n) const {
    return KktStructure{n, static_cast<int64_t>(irn.size()), irn.data(), icn.data()};
  }
};

Triplets LowerTriangle(const Eigen::MatrixXd& K) {
  Triplets t;
  for (int j = 0; j < K.cols(); ++j) {
    for (int i = j; i < K.rows(); ++i) {
      if (K(i, j) == 0.0 && i != j) continue;
      t.irn.push_back(i + 1);
      t.icn.push_back(j + 1);
      t.values.push_back(K(i, j));
    }
  }
  return t;
}

struct Factor {
  KktFactorResult result;
  std::vector<double> a;
  std::vector<int> iw, order;
  int n = 0;

  Eigen::VectorXd Solve(const Eigen::VectorXd& b) {
    Eigen::VectorXd x = b;
    std::vector<double> work(static_cast<size_t>(n));
    EXPECT_TRUE(SolveKkt(n, a.data(), static_cast<int64_t>(a.size()), iw.data(),
                         static_cast<int64_t>(iw.size()), x.data(), work.data()));
    return x;
  }
};

// Analysis, workspace as the analysis asks, factorization.
Factor FactorOf(const Triplets& t, int n) {
  Factor f;
  f.n = n;
  f.order.assign(static_cast<size_t>(3 * n), 0);
  const KktAnalysis analysis = AnalyseKkt(t.structure(n), f.order.data());
  EXPECT_TRUE(analysis.ok);
  f.a.assign(static_cast<size_t>(analysis.doubles_needed), 0.0);
  std::copy(t.values.begin(), t.values.end(), f.a.begin());
  f.iw.assign(static_cast<size_t>(analysis.ints_needed), 0);
  std::vector<int> scratch(static_cast<size_t>(2 * n));
  f.result = FactorKkt(t.structure(n), f.order.data(), KktFactorOptions{}, f.a.data(),
                       static_cast<int64_t>(f.a.size()), f.iw.data(),
                       static_cast<int64_t>(f.iw.size()), scratch.data());
  return f;
}

int NegativeEigenvalues(const Eigen::MatrixXd& K) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K);
  return static_cast<int>((eig.eigenvalues().array() < 0.0).count());
}

// [W 0 Je' Jd'; 0 S 0 -I; Je 0 -dc 0; Jd -I 0 -dd]: W positive definite, slack weights S drawn
// from `slack_low` to `slack_high` (log-uniform), sparse Jacobian rows.
Eigen::MatrixXd KktMatrix(int nx, int meq, int mineq, double slack_low, double slack_high,
                          double delta_c, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = nx + mineq + meq + mineq;
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nx, nx);
  for (int i = 0; i < nx; ++i) {
    for (int j = 0; j < nx; ++j) B(i, j) = unit(rng) < 0.3 ? normal(rng) : 0.0;
  }
  K.topLeftCorner(nx, nx) = B * B.transpose() + 0.1 * Eigen::MatrixXd::Identity(nx, nx);
  const int s0 = nx, e0 = nx + mineq, d0 = nx + mineq + meq;
  for (int i = 0; i < mineq; ++i) {
    const double t = unit(rng);
    K(s0 + i, s0 + i) =
        std::exp(std::log(slack_low) + t * (std::log(slack_high) - std::log(slack_low)));
    K(d0 + i, s0 + i) = K(s0 + i, d0 + i) = -1.0;
    K(d0 + i, d0 + i) = -delta_c;
  }
  auto jacobian_row = [&](int row) {
    int filled = 0;
    for (int j = 0; j < nx; ++j) {
      if (unit(rng) < 0.25) {
        K(row, j) = K(j, row) = normal(rng);
        ++filled;
      }
    }
    if (filled == 0) K(row, row % nx) = K(row % nx, row) = 1.0;
  };
  for (int i = 0; i < meq; ++i) {
    jacobian_row(e0 + i);
    K(e0 + i, e0 + i) = -delta_c;
  }
  for (int i = 0; i < mineq; ++i) jacobian_row(d0 + i);
  return K;
}

// The residual always; the solution against a dense LU's when the matrix is well enough
// conditioned for that to mean something (compare_with_lu).
void ExpectSolves(Factor& f, const Eigen::MatrixXd& K, unsigned seed, double tolerance,
                  bool compare_with_lu = true) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::VectorXd b(K.rows());
  for (int i = 0; i < b.size(); ++i) b[i] = normal(rng);
  const Eigen::VectorXd x = f.Solve(b);
  const Eigen::VectorXd expected = K.fullPivLu().solve(b);
  EXPECT_LE((K * x - b).norm(), tolerance * (K.norm() * x.norm() + b.norm()));
  if (compare_with_lu) {
    EXPECT_LE((x - expected).norm(), 1e-6 * std::max(1.0, expected.norm()));
  }
}

TEST(KktLdlt, SolvesIpoptShapedSystemsWithTheirInertia) {
  // The barrier's extremes: slacks of inactive constraints weigh ~1e-9, active ones ~1e9.
  const double ranges[][2] = {{0.1, 10.0}, {1e-9, 1e-6}, {1e6, 1e9}, {1e-9, 1e9}};
  unsigned seed = 1;
  for (const auto& range : ranges) {
    for (const double delta_c : {0.0, 1e-8}) {
      SCOPED_TRACE(testing::Message()
                   << "slack weights " << range[0] << ".." << range[1] << ", delta_c " << delta_c);
      const int nx = 30, meq = 8, mineq = 40;
      const Eigen::MatrixXd K = KktMatrix(nx, meq, mineq, range[0], range[1], delta_c, seed++);
      Factor f = FactorOf(LowerTriangle(K), static_cast<int>(K.rows()));
      ASSERT_EQ(f.result.status, KktFactorStatus::kOk);
      EXPECT_EQ(f.result.rank, K.rows());
      // The inertia Ipopt wants: one negative eigenvalue per constraint row (W is positive
      // definite and the constraint rows independent). A dense eigensolver confirms it where it
      // can resolve the smallest eigenvalues (slack weights within a few decades of 1).
      const bool moderate = range[0] >= 0.1 && range[1] <= 10.0;
      EXPECT_EQ(f.result.negative_eigenvalues, meq + mineq);
      if (moderate) {
        EXPECT_EQ(f.result.negative_eigenvalues, NegativeEigenvalues(K));
      }
      // The slacks (at least) went through the sparse phase.
      EXPECT_GE(f.result.sparse_pivots, mineq);
      EXPECT_EQ(f.result.sparse_pivots + f.result.dense_rows, K.rows());
      ExpectSolves(f, K, seed, 1e-10, moderate);
    }
  }
}

TEST(KktLdlt, WrongInertiaIsReportedNotCorrected) {
  // An indefinite primal block: Ipopt must see more negative eigenvalues than constraints to
  // know it has to regularize.
  Eigen::MatrixXd K = KktMatrix(12, 3, 6, 0.1, 10.0, 0.0, 7);
  K(0, 0) = -50.0;
  K(5, 5) = -80.0;
  Factor f = FactorOf(LowerTriangle(K), static_cast<int>(K.rows()));
  ASSERT_EQ(f.result.status, KktFactorStatus::kOk);
  EXPECT_EQ(f.result.negative_eigenvalues, NegativeEigenvalues(K));
  EXPECT_GT(f.result.negative_eigenvalues, 9);
  ExpectSolves(f, K, 8, 1e-10);
}

TEST(KktLdlt, DenseIndefiniteMatrices) {
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  for (const int n : {1, 2, 3, 17, 64}) {
    SCOPED_TRACE(n);
    Eigen::MatrixXd A(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j) A(i, j) = A(j, i) = normal(rng);
    }
    Factor f = FactorOf(LowerTriangle(A), n);
    ASSERT_EQ(f.result.status, KktFactorStatus::kOk);
    EXPECT_EQ(f.result.negative_eigenvalues, NegativeEigenvalues(A));
    ExpectSolves(f, A, 4, 1e-10);
  }
}

TEST(KktLdlt, SingularMatricesReportTheirRank) {
  // Two equality rows with the same Jacobian row and no regularization: rank one short.
  Eigen::MatrixXd K = KktMatrix(10, 2, 4, 0.1, 10.0, 0.0, 11);
  const int e0 = 10 + 4;
  K.row(e0 + 1) = K.row(e0);
  K.col(e0 + 1) = K.col(e0);
  K(e0 + 1, e0 + 1) = K(e0, e0) = 0.0;
  K(e0, e0 + 1) = K(e0 + 1, e0) = 0.0;
  Factor f = FactorOf(LowerTriangle(K), static_cast<int>(K.rows()));
  EXPECT_EQ(f.result.status, KktFactorStatus::kSingular);
  EXPECT_EQ(f.result.rank, K.rows() - 1);

  const Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(3, 3);
  Factor z = FactorOf(LowerTriangle(zero), 3);
  EXPECT_EQ(z.result.status, KktFactorStatus::kSingular);
  EXPECT_EQ(z.result.rank, 0);
}

TEST(KktLdlt, RepeatedEntriesAddAndOutOfRangeOnesAreIgnored) {
  const Eigen::MatrixXd K = KktMatrix(6, 1, 3, 0.5, 2.0, 0.0, 5);
  Triplets t = LowerTriangle(K);
  // Split every value in two entries, and add entries outside the matrix.
  const size_t entries = t.values.size();
  for (size_t e = 0; e < entries; ++e) {
    t.values[e] *= 0.25;
    t.irn.push_back(t.irn[e]);
    t.icn.push_back(t.icn[e]);
    t.values.push_back(3.0 * t.values[e]);
  }
  for (const auto& [i, j] : {std::pair{0, 1}, {14, 2}, {-3, 4}, {2, 99}}) {
    t.irn.push_back(i);
    t.icn.push_back(j);
    t.values.push_back(1e6);
  }
  Factor f = FactorOf(t, static_cast<int>(K.rows()));
  ASSERT_EQ(f.result.status, KktFactorStatus::kOk);
  ExpectSolves(f, K, 6, 1e-10);
}

TEST(KktLdlt, ShortWorkspaceAsksForWhatItNeeds) {
  const Eigen::MatrixXd K = KktMatrix(20, 4, 20, 0.1, 10.0, 0.0, 9);
  const int n = static_cast<int>(K.rows());
  const Triplets t = LowerTriangle(K);
  std::vector<int> order(static_cast<size_t>(3 * n));
  const KktAnalysis analysis = AnalyseKkt(t.structure(n), order.data());
  ASSERT_TRUE(analysis.ok);
  std::vector<int> scratch(static_cast<size_t>(2 * n));

  std::vector<double> a(static_cast<size_t>(t.values.size() + 10));
  std::vector<int> iw(static_cast<size_t>(analysis.ints_needed));
  std::copy(t.values.begin(), t.values.end(), a.begin());
  KktFactorResult r = FactorKkt(t.structure(n), order.data(), KktFactorOptions{}, a.data(),
                                static_cast<int64_t>(a.size()), iw.data(),
                                static_cast<int64_t>(iw.size()), scratch.data());
  EXPECT_EQ(r.status, KktFactorStatus::kNeedMoreDoubles);
  EXPECT_GE(r.needed, analysis.doubles_needed);

  a.assign(static_cast<size_t>(analysis.doubles_needed), 0.0);
  std::copy(t.values.begin(), t.values.end(), a.begin());
  iw.assign(static_cast<size_t>(6 * n), 0);  // room for the fixed part, not the lists
  r = FactorKkt(t.structure(n), order.data(), KktFactorOptions{}, a.data(),
                static_cast<int64_t>(a.size()), iw.data(), static_cast<int64_t>(iw.size()),
                scratch.data());
  ASSERT_EQ(r.status, KktFactorStatus::kNeedMoreInts);
  iw.assign(static_cast<size_t>(r.needed), 0);
  r = FactorKkt(t.structure(n), order.data(), KktFactorOptions{}, a.data(),
                static_cast<int64_t>(a.size()), iw.data(), static_cast<int64_t>(iw.size()),
                scratch.data());
  EXPECT_EQ(r.status, KktFactorStatus::kOk);
}

TEST(KktLdlt, RefusesWhatItDidNotWrite) {
  std::vector<int> irn{1}, icn{1};
  std::vector<int> order(3, 0);
  EXPECT_FALSE(AnalyseKkt(KktStructure{0, 1, irn.data(), icn.data()}, order.data()).ok);
  EXPECT_FALSE(AnalyseKkt(KktStructure{1, -1, irn.data(), icn.data()}, order.data()).ok);
  // Larger than a dense part should ever be (the caller uses MUMPS long before).
  std::vector<int> big_order(3 * 1501);
  EXPECT_FALSE(AnalyseKkt(KktStructure{1501, 0, nullptr, nullptr}, big_order.data()).ok);
  EXPECT_TRUE(AnalyseKkt(KktStructure{1500, 0, nullptr, nullptr}, big_order.data()).ok);
  std::vector<double> a(16, 1.0), rhs(1, 1.0), work(1);
  std::vector<int> iw(64, 0), scratch(2);
  EXPECT_FALSE(SolveKkt(1, a.data(), 16, iw.data(), 64, rhs.data(), work.data()));
  EXPECT_EQ(rhs[0], 1.0);
  order = {5, 0, 1};  // an index outside the matrix
  const KktFactorResult r =
      FactorKkt(KktStructure{1, 1, irn.data(), icn.data()}, order.data(), KktFactorOptions{},
                a.data(), 16, iw.data(), 64, scratch.data());
  EXPECT_EQ(r.status, KktFactorStatus::kBadInput);
}

}  // namespace
}  // namespace mcsp::internal
