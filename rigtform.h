#pragma once
// rigtform.h -- rigid body transform RigTForm = T * R (rotate by unit Quat r_, then translate by Cvec3 t_).
// Default identity. Acts on homogeneous Cvec4 (x,y,z,w): w = 1 points get translated, w = 0 directions do not.

#include <cmath>

#include "cvec.h"
#include "matrix4.h"
#include "quat.h"

class RigTForm {
  Cvec3 t_;  // translation
  Quat r_;   // rotation, kept unit length

public:
  RigTForm() {}
  RigTForm(const Cvec3& t, const Quat& r) : t_(t), r_(r) {}
  explicit RigTForm(const Cvec3& t) : t_(t) {}
  explicit RigTForm(const Quat& r) : r_(r) {}

  const Cvec3& getTranslation() const { return t_; }
  const Quat& getRotation() const { return r_; }
  RigTForm& setTranslation(const Cvec3& t) {
    t_ = t;
    return *this;
  }
  RigTForm& setRotation(const Quat& r) {
    r_ = r;
    return *this;
  }

  // (T R) a = R a + t * a.w
  Cvec4 operator*(const Cvec4& a) const { return r_ * a + Cvec4(t_, 0) * a[3]; }

  // (T_A R_A)(T_B R_B) = T(t_A + R_A t_B) R_A R_B. The rotation is renormalised so round-off cannot let |q|
  // drift away from 1 over long chains of products (the rotation being unit is what makes it rigid).
  RigTForm operator*(const RigTForm& b) const {
    return RigTForm(t_ + Cvec3(r_ * Cvec4(b.t_, 0)), normalize(r_ * b.r_));
  }
};

// (T R)^-1 = R^-1 T^-1 = T(R^-1 (-t)) R^-1.
inline RigTForm inv(const RigTForm& tform) {
  const Quat ri = inv(tform.getRotation());
  return RigTForm(Cvec3(ri * Cvec4(-tform.getTranslation(), 0)), ri);
}

// transFact(A) * linFact(A) == A.
inline RigTForm transFact(const RigTForm& tform) { return RigTForm(tform.getTranslation()); }
inline RigTForm linFact(const RigTForm& tform) { return RigTForm(tform.getRotation()); }

inline Matrix4 rigTFormToMatrix(const RigTForm& tform) {
  return Matrix4::makeTranslation(tform.getTranslation()) * quatToMatrix(tform.getRotation());
}

// Apply M to an object with frame O "with respect to" the auxiliary frame A: O' = A M A^-1 O.
inline RigTForm doMtoOwrtA(const RigTForm& M, const RigTForm& O, const RigTForm& A) { return A * M * inv(A) * O; }

// True iff all 7 stored numbers (3 translation, 4 quaternion) are finite (no inf / nan).
inline bool isFinite(const RigTForm& tform) {
  const Cvec3& t = tform.getTranslation();
  const Quat& r = tform.getRotation();
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(t[i])) return false;
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(r[i])) return false;
  return true;
}
