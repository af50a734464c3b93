// Which body pairs the collision checks leave out or keep beyond the automatic rules (adjacent
// links, parts that overlap at the neutral posture): the scenario's `collision` block of each
// robot and the SRDF it names (MoveIt's <disable_collisions>), as plain data.
#pragma once

#include <vector>

namespace mcsp {

// A body of the system: index into RobotSystem::robots(), body index in that RobotModel.
struct BodyRef {
  int robot = -1;
  int body = -1;
};

inline bool operator==(const BodyRef& x, const BodyRef& y) {
  return x.robot == y.robot && x.body == y.body;
}
inline bool operator!=(const BodyRef& x, const BodyRef& y) { return !(x == y); }
inline bool operator<(const BodyRef& x, const BodyRef& y) {
  return x.robot != y.robot ? x.robot < y.robot : x.body < y.body;
}

struct BodyPair {
  BodyRef a, b;
};

// Same two bodies, in either order.
inline bool SameBodies(const BodyPair& x, const BodyPair& y) {
  return (x.a == y.a && x.b == y.b) || (x.a == y.b && x.b == y.a);
}

struct CollisionRules {
  // Never checked, whatever else says (a pair the user knows cannot collide, or must touch).
  std::vector<BodyPair> ignore;
  // Checked even though adjacent or overlapping at the neutral posture (ignore wins over this).
  std::vector<BodyPair> check;
};

}  // namespace mcsp
