#pragma once
// quat.h -- quaternions stored (w,x,y,z) in a Cvec4 q_ (q_[0] = w, the scalar part); default identity (1,0,0,0).
// Angles in DEGREES; rotations are right-handed. Note Cvec4 points are (x,y,z,w) while Quat index 0 is w.

#include <cassert>
#include <cmath>

#include "cvec.h"
#include "matrix4.h"

class Quat {
  Cvec4 q_;  // (w, x, y, z)

public:
  Quat() : q_(1, 0, 0, 0) {}
  Quat(double w, double x, double y, double z) : q_(w, x, y, z) {}
  Quat(double w, const Cvec3& v) : q_(w, v[0], v[1], v[2]) {}

  double& operator[](int i) { return q_[i]; }  // 0 = w, 1..3 = x,y,z
  const double& operator[](int i) const { return q_[i]; }

  Quat& operator+=(const Quat& a) {
    q_ += a.q_;
    return *this;
  }
  Quat& operator-=(const Quat& a) {
    q_ -= a.q_;
    return *this;
  }
  Quat& operator*=(double s) {
    q_ *= s;
    return *this;
  }
  Quat operator-() const { return Quat(-q_[0], -q_[1], -q_[2], -q_[3]); }

  friend Quat operator+(Quat a, const Quat& b) { return a += b; }
  friend Quat operator-(Quat a, const Quat& b) { return a -= b; }
  friend Quat operator*(Quat a, double s) { return a *= s; }
  friend Quat operator*(double s, Quat a) { return a *= s; }

  // Hamilton product: (w1,v1)(w2,v2) = (w1 w2 - v1.v2, w1 v2 + w2 v1 + v1 x v2). Not commutative.
  friend Quat operator*(const Quat& a, const Quat& b) {
    const Cvec3 u(a[1], a[2], a[3]), v(b[1], b[2], b[3]);
    return Quat(a[0] * b[0] - dot(u, v), v * a[0] + u * b[0] + cross(u, v));
  }

  friend bool operator==(const Quat& a, const Quat& b) { return a.q_ == b.q_; }  // exact
  friend bool operator!=(const Quat& a, const Quat& b) { return !(a == b); }

  // Rotation of angle theta about unit axis k: (cos(theta/2), sin(theta/2) k). Asserts axis is nonzero.
  static Quat makeAxisAngle(const Cvec3& axis, double degrees) {
    const double h = math_detail::degToRad(degrees) * 0.5;
    return Quat(std::cos(h), normalize(axis) * std::sin(h));
  }
  static Quat makeXRotation(double degrees) { return makeAxisAngle(Cvec3(1, 0, 0), degrees); }
  static Quat makeYRotation(double degrees) { return makeAxisAngle(Cvec3(0, 1, 0), degrees); }
  static Quat makeZRotation(double degrees) { return makeAxisAngle(Cvec3(0, 0, 1), degrees); }
};

inline double dot(const Quat& a, const Quat& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]; }
inline double norm2(const Quat& q) { return dot(q, q); }
inline double norm(const Quat& q) { return std::sqrt(norm2(q)); }

// q^-1 = conj(q) / |q|^2 (equals the conjugate for unit q). Asserts q != 0.
inline Quat inv(const Quat& q) {
  const double n2 = norm2(q);
  assert(n2 > 0 && "inv(Quat): zero quaternion");
  return Quat(q[0], -q[1], -q[2], -q[3]) * (1.0 / n2);
}

inline Quat normalize(const Quat& q) {
  const double n = norm(q);
  assert(n > 0 && "normalize(Quat): zero quaternion");
  return q * (1.0 / n);
}

// Rotates the x,y,z part of a by q (sandwich q (0,v) q^-1) and keeps a[3] (so points and directions both work).
// Using q^-1 rather than conj(q) makes this a pure rotation even for non-unit q.
inline Cvec4 operator*(const Quat& q, const Cvec4& a) {
  const Quat r = q * Quat(0, a[0], a[1], a[2]) * inv(q);
  return Cvec4(r[1], r[2], r[3], a[3]);
}

// Rotation matrix of q. Precondition: q is unit length (not checked; a non-unit q gives a non-rotation).
// Entries are the expansion of q (0,v) conj(q) in terms of w,x,y,z.
inline Matrix4 quatToMatrix(const Quat& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  Matrix4 r;
  r(0, 0) = 1 - 2 * (y * y + z * z);
  r(0, 1) = 2 * (x * y - w * z);
  r(0, 2) = 2 * (x * z + w * y);
  r(1, 0) = 2 * (x * y + w * z);
  r(1, 1) = 1 - 2 * (x * x + z * z);
  r(1, 2) = 2 * (y * z - w * x);
  r(2, 0) = 2 * (x * z - w * y);
  r(2, 1) = 2 * (y * z + w * x);
  r(2, 2) = 1 - 2 * (x * x + y * y);
  return r;
}
