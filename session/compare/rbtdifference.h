// How far apart two rigid body transforms are: the distance between their translations and the
// angle of the rotation that takes one's rotation to the other's. Header-only, on rigtform.h alone,
// so that the grader (which links no task file) judges with the same measure as asst4-compare.
#pragma once

#include <cmath>

#include "rigtform.h"

// How far apart two rigid body transforms are: |t_a - t_b|, and the angle of the rotation that
// takes r_a to r_b (q and -q are the same rotation, 0..180 degrees).
struct RbtDifference {
  double distance = 0;
  double angleDegrees = 0;
};
inline RbtDifference rbtDifference(const RigTForm& a, const RigTForm& b) {
  RbtDifference d;
  d.distance = norm(a.getTranslation() - b.getTranslation());
  // The rotation r = inv(r_a) r_b is (cos(angle/2), sin(angle/2) axis). atan2 of its vector and
  // scalar parts keeps full precision for tiny angles, where acos(w) would lose half the digits;
  // |w| picks the shorter way round, since q and -q are one rotation.
  const Quat r = inv(a.getRotation()) * b.getRotation();
  const double vector = std::sqrt(r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
  d.angleDegrees = 2 * std::atan2(vector, std::abs(r[0])) * 180.0 / kPi;
  return d;
}
