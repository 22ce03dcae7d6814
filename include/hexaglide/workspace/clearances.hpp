#pragma once
/// How close the bars come to each other and to the rails at a pose (docs/model.md "Joints and
/// collisions"): the distances between their axis segments, which the robot file's diameters
/// turn into collisions.
#include "hexaglide/kinematics/inverse_kinematics.hpp"

namespace hexaglide {

/// The smallest distance (mm) between the segments [p0, p1] and [q0, q1]: parallel, crossing
/// and degenerate (a point) segments included. No allocation.
double segment_distance(const Vector3& p0, const Vector3& p1, const Vector3& q0, const Vector3& q1);

/// The closest of a set of pairs: its distance (mm) and legs (1..6).
struct ClosestPair {
  double distance = 0.0;
  int first = 1;   ///< a bar
  int second = 1;  ///< a bar (bar_bar) or a rail (bar_rail)
};

/// The closest pair of bars (each from its slider S_i to its platform joint B_i) and the
/// closest bar and rail other than its own (the rail as built: from P_i along a_i for h_g), over all
/// pairs: the pairs of one platform corner (1-2, 3-4, 5-6) as well.
struct Clearances {
  ClosestPair bar_bar;
  ClosestPair bar_rail;
};

/// The clearances at the pose of `ik`. Precondition: ik.intersects(). No allocation.
Clearances clearances(const Robot& robot, const IkResult& ik);

}  // namespace hexaglide
