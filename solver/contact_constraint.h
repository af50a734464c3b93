// The contact equations (1)-(4) of one contact in a form with independent rows, as Ipopt needs:
//   o1 - o2 - x x2 - y y2 = 0        (3 rows, equation (4))
//   z1 . x2 = 0, z1 . y2 = 0         (z1 parallel to z2: equation (1) up to sign)
//   x1 . (sin t x2 - cos t y2) = 0   (the in-plane angle: equations (2)-(3) up to sign)
// and two inequalities that pick the right signs: z1 . z2 <= -0.5 (surfaces face each other)
// and x1 . (cos t x2 + sin t y2) >= 0.5. The placement is a variable for the added contact of
// a type 3 query, a constant otherwise. With a gap g the first rows read
// o1 - o2 - x x2 - y y2 + g z2 = 0: s1 held g in front of s2, parallel (a contact lifted off).
#pragma once

#include "core/contact.h"
#include "solver/constraint_term.h"

namespace mcsp {

struct ContactConstraintOptions {
  bool placement_is_variable = false;  // the added contact of a type 3 query
  double gap = 0.0;                    // m along s2's outward normal (ContactClearance)
};

class ContactConstraint : public ConstraintTerm {
 public:
  ContactConstraint(const RobotSystem& system, const NlpLayout& layout, const Contact& contact,
                    const ContactConstraintOptions& options);
  std::string name() const override { return "contact"; }
  int rows() const override { return 8; }
  const std::vector<int>& columns() const override { return cols_; }
  void Bounds(Eigen::Ref<Eigen::VectorXd> lower, Eigen::Ref<Eigen::VectorXd> upper) const override;
  void Evaluate(const NlpPoint& at, Eigen::Ref<Eigen::VectorXd> g) const override;
  void Jacobian(const NlpPoint& at, Eigen::Ref<Eigen::MatrixXd> J) const override;

 private:
  Placement PlacementAt(const NlpPoint& at) const;
  const RobotSystem& system_;
  Contact contact_;
  bool variable_placement_;
  double gap_;
  std::vector<int> cols_;
};

}  // namespace mcsp
