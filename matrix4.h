#pragma once
// matrix4.h -- 4x4 double matrix acting on column vectors (M * v); stored ROW-major in d_[16], d_[4*row+col].
// Angles in DEGREES. Eye space is right-handed, looking down -z; makeProjection maps z=near -> NDC -1, far -> +1.

#include <cassert>
#include <cmath>
#include <utility>

#include "cvec.h"

constexpr double kPi = 3.14159265358979323846;

namespace math_detail {
inline double degToRad(double deg) { return deg * (kPi / 180.0); }
}  // namespace math_detail

class Matrix4 {
  double d_[16];

public:
  Matrix4() {  // identity
    for (int i = 0; i < 16; ++i) d_[i] = (i % 5 == 0) ? 1.0 : 0.0;
  }

  double& operator()(int row, int col) {
    assert(row >= 0 && row < 4 && col >= 0 && col < 4 && "Matrix4 index out of range");
    return d_[4 * row + col];
  }
  const double& operator()(int row, int col) const {
    assert(row >= 0 && row < 4 && col >= 0 && col < 4 && "Matrix4 index out of range");
    return d_[4 * row + col];
  }

  // Column-major arrays are what glUniformMatrix4fv(loc, 1, GL_FALSE, m) expects: m[4*col+row].
  template <typename S>
  Matrix4& readFromColumnMajorMatrix(const S m[16]) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) d_[4 * r + c] = static_cast<double>(m[4 * c + r]);
    return *this;
  }
  void writeToColumnMajorMatrix(float m[16]) const {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[4 * c + r] = static_cast<float>(d_[4 * r + c]);
  }
  void writeToColumnMajorMatrix(double m[16]) const {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m[4 * c + r] = d_[4 * r + c];
  }

  Matrix4& operator+=(const Matrix4& m) {
    for (int i = 0; i < 16; ++i) d_[i] += m.d_[i];
    return *this;
  }
  Matrix4& operator-=(const Matrix4& m) {
    for (int i = 0; i < 16; ++i) d_[i] -= m.d_[i];
    return *this;
  }
  Matrix4& operator*=(double s) {
    for (int i = 0; i < 16; ++i) d_[i] *= s;
    return *this;
  }
  Matrix4& operator*=(const Matrix4& m) { return *this = *this * m; }  // this = this * m

  friend Matrix4 operator+(Matrix4 a, const Matrix4& b) { return a += b; }
  friend Matrix4 operator-(Matrix4 a, const Matrix4& b) { return a -= b; }
  friend Matrix4 operator*(Matrix4 a, double s) { return a *= s; }
  friend Matrix4 operator*(double s, Matrix4 a) { return a *= s; }

  friend Matrix4 operator*(const Matrix4& a, const Matrix4& b) {
    Matrix4 r;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        double s = 0;
        for (int k = 0; k < 4; ++k) s += a(i, k) * b(k, j);
        r(i, j) = s;
      }
    return r;
  }
  friend Cvec4 operator*(const Matrix4& a, const Cvec4& v) {
    Cvec4 r;
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 4; ++k) r[i] += a(i, k) * v[k];
    return r;
  }

  // Right-handed rotations by ang degrees (counter-clockwise looking down the axis towards the origin).
  static Matrix4 makeXRotation(double ang) { return makeRot(ang, 1, 2); }  // y -> z at 90
  static Matrix4 makeYRotation(double ang) { return makeRot(ang, 2, 0); }  // z -> x at 90
  static Matrix4 makeZRotation(double ang) { return makeRot(ang, 0, 1); }  // x -> y at 90

  static Matrix4 makeScale(const Cvec3& s) {
    Matrix4 r;
    for (int i = 0; i < 3; ++i) r(i, i) = s[i];
    return r;
  }
  static Matrix4 makeTranslation(const Cvec3& t) {
    Matrix4 r;
    for (int i = 0; i < 3; ++i) r(i, 3) = t[i];
    return r;
  }

  // Symmetric perspective: fovy (degrees) is the full vertical field of view, aspectRatio = width/height,
  // zNear, zFar NEGATIVE eye-space z (e.g. -0.1, -50). f = 1/tan(fovy/2) so y = |z| tan(fovy/2) maps to NDC 1.
  static Matrix4 makeProjection(double fovy, double aspectRatio, double zNear, double zFar) {
    assert(fovy > 0 && fovy < 180 && aspectRatio > 0 && "makeProjection: bad fovy or aspect");
    assert(zFar < zNear && zNear < 0 && "makeProjection: need zFar < zNear < 0");
    const double f = 1.0 / std::tan(math_detail::degToRad(fovy) * 0.5);
    Matrix4 r = makeZero();
    r(0, 0) = f / aspectRatio;
    r(1, 1) = f;
    setDepthRows(r, zNear, zFar);
    return r;
  }

private:
  static Matrix4 makeZero() {
    Matrix4 r;
    for (int i = 0; i < 16; ++i) r.d_[i] = 0.0;
    return r;
  }
  static void setDepthRows(Matrix4& r, double n, double f) {
    r(2, 2) = -(f + n) / (f - n);
    r(2, 3) = 2.0 * f * n / (f - n);
    r(3, 2) = -1.0;
    r(3, 3) = 0.0;
  }
  // Rotation in the (a,b) coordinate plane taking axis a towards axis b.
  static Matrix4 makeRot(double ang, int a, int b) {
    Matrix4 r;
    const double c = std::cos(math_detail::degToRad(ang)), s = std::sin(math_detail::degToRad(ang));
    r(a, a) = c;
    r(a, b) = -s;
    r(b, a) = s;
    r(b, b) = c;
    return r;
  }
};

inline Matrix4 transpose(const Matrix4& m) {
  Matrix4 r;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) r(i, j) = m(j, i);
  return r;
}

// General inverse by Gauss-Jordan elimination with partial pivoting. Asserts if m is (numerically) singular:
// a pivot below 1e-12 times the largest entry. With NDEBUG a singular input yields inf/nan entries.
inline Matrix4 inv(const Matrix4& m) {
  Matrix4 a = m, r;  // reduce a to I while applying the same row operations to r (starts as I)
  double scale = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) scale = std::fmax(scale, std::fabs(m(i, j)));
  for (int c = 0; c < 4; ++c) {
    int p = c;
    for (int i = c + 1; i < 4; ++i)
      if (std::fabs(a(i, c)) > std::fabs(a(p, c))) p = i;
    assert(std::fabs(a(p, c)) > 1e-12 * scale && "inv(Matrix4): matrix is singular");
    for (int j = 0; j < 4; ++j) {
      std::swap(a(c, j), a(p, j));
      std::swap(r(c, j), r(p, j));
    }
    const double piv = a(c, c);
    for (int j = 0; j < 4; ++j) {
      a(c, j) /= piv;
      r(c, j) /= piv;
    }
    for (int i = 0; i < 4; ++i) {
      if (i == c) continue;
      const double k = a(i, c);
      for (int j = 0; j < 4; ++j) {
        a(i, j) -= k * a(c, j);
        r(i, j) -= k * r(c, j);
      }
    }
  }
  return r;
}

// Bottom row is (0,0,0,1) (to 1e-12).
inline bool isAffine(const Matrix4& m) {
  return std::fabs(m(3, 0)) + std::fabs(m(3, 1)) + std::fabs(m(3, 2)) + std::fabs(m(3, 3) - 1.0) < 1e-12;
}

// For affine m = T * L: transFact(m) = T (translation column only), linFact(m) = L (upper-left 3x3 only).
inline Matrix4 transFact(const Matrix4& m) {
  Matrix4 r;
  for (int i = 0; i < 3; ++i) r(i, 3) = m(i, 3);
  return r;
}
inline Matrix4 linFact(const Matrix4& m) {
  Matrix4 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
  return r;
}

// Transforms normals: if tangent t maps to L t, normal n must map to L^-T n to keep dot(n, t) = 0
// (since (L^-T n) . (L t) = n . t). Result is (L^-1)^T embedded with last row/col (0,0,0,1). m should be affine.
inline Matrix4 normalMatrix(const Matrix4& m) { return transpose(inv(linFact(m))); }
