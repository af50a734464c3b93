// The fingerprint that lets a look-ahead answer stand in for a solve must tell apart any two
// queries that differ anywhere, down to one bit of one double, and agree on equal ones.
#include "coordinator/query_fingerprint.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mcsp {
namespace {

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
}

}  // namespace
}  // namespace mcsp
