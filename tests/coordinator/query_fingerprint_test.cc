// The fingerprint that lets a look-ahead answer stand in for a solve must tell apart any two
// queries that differ anywhere, down to one bit of one double, and agree on equal ones.
#include "coordinator/query_fingerprint.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mcsp {
namespace {

// A field added to the query (or to what it holds) changes these sizes, and this file stops
// compiling: add the field to QueryFingerprint and a perturbation of it below, then the size
// here. Without it, two queries differing only in the new field would share one cached answer.
static_assert(sizeof(InverseStanceQuery) == 296, "a query field QueryFingerprint may not know");
static_assert(sizeof(CostWeights) == 6 * sizeof(double), "a weight QueryFingerprint may not know");
static_assert(sizeof(Contact) == sizeof(SurfacePair) + sizeof(Placement), "a contact field");
static_assert(sizeof(SurfacePair) == 4 * sizeof(int), "a surface pair field");
static_assert(sizeof(Placement) == 3 * sizeof(double), "a placement field");
static_assert(sizeof(SurfaceTarget) == sizeof(double) + 3 * sizeof(double), "a target field");
static_assert(sizeof(ContactClearance) == sizeof(SurfacePair) + sizeof(Placement) + sizeof(double),
              "a clearance field");

InverseStanceQuery SomeQuery() {
  InverseStanceQuery q;
  q.type = QueryType::kType3;
  q.stance = Stance(std::vector<Contact>{Contact{{1, 2, 0, 0}, {0.1, 0.2, 0.3}}});
  q.added = {1, 3, 0, 0};
  q.component = {1};
  Eigen::VectorXd a(3);
  a << 1.0, 2.0, 3.0;
  q.warm_start = {Eigen::VectorXd(), a};
  return q;
}

TEST(QueryFingerprint, EqualQueriesAgreeAndAnyDifferenceShows) {
  const InverseStanceQuery q = SomeQuery();
  EXPECT_EQ(QueryFingerprint(q), QueryFingerprint(SomeQuery()));
  InverseStanceQuery d = q;
  d.warm_start[1][2] = std::nextafter(3.0, 4.0);  // one ulp
  EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  d = q;
  d.type = QueryType::kType2;
  EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  d = q;
  d.added = {1, 4, 0, 0};
  EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  d = q;
  d.stance = Stance(std::vector<Contact>{Contact{{1, 2, 0, 0}, {0.1, 0.2, -0.3}}});
  EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  d = q;
  d.weights.joint = 2.0;
  EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  d = q;
  d.goal = q.warm_start;
  EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  d = q;
  d.removed = {1, 2, 0, 0};
  EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  d = q;
  d.persistent = {{1, 2, 0, 0}};
  EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  d = q;
  d.component = {0, 1};
  EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  d = q;
  d.stance = Stance(std::vector<Contact>{Contact{{1, 2, 0, 1}, {0.1, 0.2, 0.3}}});
  EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  d = q;
  d.clearance = ContactClearance{{1, 3, 0, 0}, {0.1, 0.2, 0.3}, 0.03};
  EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  InverseStanceQuery e = d;
  EXPECT_EQ(QueryFingerprint(d), QueryFingerprint(e));
  e.clearance->gap = std::nextafter(0.03, 1.0);
  EXPECT_NE(QueryFingerprint(d), QueryFingerprint(e));
  e = d;
  e.clearance->placement.theta = 0.4;
  EXPECT_NE(QueryFingerprint(d), QueryFingerprint(e));
  e = d;
  e.clearance->pair = {1, 4, 0, 0};
  EXPECT_NE(QueryFingerprint(d), QueryFingerprint(e));
  e = d;
  e.surface_targets = {SurfaceTarget{3, Vector3(0.1, 0.2, 0.3)}};
  EXPECT_NE(QueryFingerprint(d), QueryFingerprint(e));
  InverseStanceQuery f = e;
  EXPECT_EQ(QueryFingerprint(e), QueryFingerprint(f));
  f.surface_targets[0].point_W.z() = std::nextafter(0.3, 1.0);
  EXPECT_NE(QueryFingerprint(e), QueryFingerprint(f));
  f = e;
  f.surface_targets[0].surface = 4;
  EXPECT_NE(QueryFingerprint(e), QueryFingerprint(f));
  f = e;
  f.to_convergence = true;
  EXPECT_NE(QueryFingerprint(e), QueryFingerprint(f));
  // Every weight, each alone.
  double CostWeights::*const weights[] = {&CostWeights::joint,
                                          &CostWeights::base_position,
                                          &CostWeights::base_orientation,
                                          &CostWeights::surface_position,
                                          &CostWeights::surface_pull_limit,
                                          &CostWeights::surface_pull_reach};
  for (double CostWeights::*w : weights) {
    d = q;
    d.weights.*w += 0.5;
    EXPECT_NE(QueryFingerprint(q), QueryFingerprint(d));
  }
}

}  // namespace
}  // namespace mcsp
