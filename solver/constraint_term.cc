#include "solver/constraint_term.h"

#include <algorithm>

#include "core/error.h"

namespace mcsp {

void AppendRobotColumns(const NlpLayout& layout, const RobotSystem& system, int robot,
                        std::vector<int>* cols) {
  if (robot < 0 || !layout.IsFree(robot)) return;
  const int o = layout.q_offset[static_cast<size_t>(robot)];
  for (int i = 0; i < system.robot(robot).nq(); ++i) cols->push_back(o + i);
}

int ColumnOf(const std::vector<int>& cols, int var) {
  const auto it = std::lower_bound(cols.begin(), cols.end(), var);
  MCSP_THROW_UNLESS(it != cols.end() && *it == var, "internal: variable not in term columns");
  return static_cast<int>(it - cols.begin());
}

Eigen::MatrixXd BodyAngularJacobian(const NlpPoint& at, const NlpLayout& layout, int surface,
                                    int robot, const std::vector<int>& cols, int* qcol) {
  if (!layout.IsFree(robot)) return Eigen::MatrixXd();
  Matrix6X Jp;
  at.PointJacobianOn(surface, Vector3::Zero(), &Jp);
  *qcol = ColumnOf(cols, layout.q_offset[static_cast<size_t>(robot)]);
  return Jp.bottomRows<3>() * at.tangent_map(robot);
}

}  // namespace mcsp
