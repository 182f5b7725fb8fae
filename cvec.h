#pragma once
// cvec.h -- small fixed-size column vectors Cvec<T,n> (value type, components d_[0..n-1], default all zero).
// Homogeneous Cvec4 is (x,y,z,w): w = 1 for points, w = 0 for directions. dot/cross/norm/normalize are free functions.

#include <cassert>
#include <cmath>
#include <type_traits>

template <typename T, int n>
class Cvec {
  static_assert(n >= 1, "Cvec needs at least one component");
  T d_[n];

public:
  Cvec() : d_() {}  // value-initialised: all components zero

  explicit Cvec(T a) {  // every component = a
    for (int i = 0; i < n; ++i) d_[i] = a;
  }

  // Component constructors; each exists only for the matching n (SFINAE, so the wrong arity fails to compile).
  template <int m = n, typename std::enable_if<m == 2, int>::type = 0>
  Cvec(T x, T y) : d_{x, y} {}
  template <int m = n, typename std::enable_if<m == 3, int>::type = 0>
  Cvec(T x, T y, T z) : d_{x, y, z} {}
  template <int m = n, typename std::enable_if<m == 4, int>::type = 0>
  Cvec(T x, T y, T z, T w) : d_{x, y, z, w} {}

  // Append one component: e.g. Cvec4(Cvec3 p, 1) makes a homogeneous point.
  template <int m = n, typename std::enable_if<(m >= 2), int>::type = 0>
  Cvec(const Cvec<T, m - 1>& v, T extra) {
    for (int i = 0; i < n - 1; ++i) d_[i] = v[i];
    d_[n - 1] = extra;
  }

  // Truncate a longer vector to its first n components, e.g. Cvec3(Cvec4 v). Explicit: it drops data.
  template <int m, typename std::enable_if<(m > n), int>::type = 0>
  explicit Cvec(const Cvec<T, m>& v) {
    for (int i = 0; i < n; ++i) d_[i] = v[i];
  }

  T& operator[](int i) {
    assert(i >= 0 && i < n && "Cvec index out of range");
    return d_[i];
  }
  const T& operator[](int i) const {
    assert(i >= 0 && i < n && "Cvec index out of range");
    return d_[i];
  }

  Cvec& operator+=(const Cvec& v) {
    for (int i = 0; i < n; ++i) d_[i] += v.d_[i];
    return *this;
  }
  Cvec& operator-=(const Cvec& v) {
    for (int i = 0; i < n; ++i) d_[i] -= v.d_[i];
    return *this;
  }
  Cvec& operator*=(T s) {
    for (int i = 0; i < n; ++i) d_[i] *= s;
    return *this;
  }
  Cvec& operator/=(T s) {
    for (int i = 0; i < n; ++i) d_[i] /= s;
    return *this;
  }

  Cvec operator-() const {
    Cvec r;
    for (int i = 0; i < n; ++i) r.d_[i] = -d_[i];
    return r;
  }

  // Hidden friends (non-templates), so a scalar argument converts to T as for the member operators.
  friend Cvec operator+(Cvec a, const Cvec& b) { return a += b; }
  friend Cvec operator-(Cvec a, const Cvec& b) { return a -= b; }
  friend Cvec operator*(Cvec a, T s) { return a *= s; }
  friend Cvec operator*(T s, Cvec a) { return a *= s; }
  friend Cvec operator/(Cvec a, T s) { return a /= s; }

  // Exact, component-wise comparison (no tolerance).
  friend bool operator==(const Cvec& a, const Cvec& b) {
    for (int i = 0; i < n; ++i)
      if (!(a.d_[i] == b.d_[i])) return false;
    return true;
  }
  friend bool operator!=(const Cvec& a, const Cvec& b) { return !(a == b); }
};

template <typename T, int n>
inline T dot(const Cvec<T, n>& a, const Cvec<T, n>& b) {
  T r = T();
  for (int i = 0; i < n; ++i) r += a[i] * b[i];
  return r;
}

// Right-handed cross product: cross(x, y) = z.
template <typename T>
inline Cvec<T, 3> cross(const Cvec<T, 3>& a, const Cvec<T, 3>& b) {
  return Cvec<T, 3>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

template <typename T, int n>
inline T norm2(const Cvec<T, n>& v) {  // squared length
  return dot(v, v);
}

template <typename T, int n>
inline auto norm(const Cvec<T, n>& v) {  // Euclidean length (float for Cvecf, double otherwise)
  return std::sqrt(norm2(v));
}

// Returns v / |v|. Precondition: |v| > 0 (asserted).
template <typename T, int n>
inline Cvec<T, n> normalize(const Cvec<T, n>& v) {
  const T len = static_cast<T>(norm(v));
  assert(len > T() && "normalize: zero-length vector");
  return v / len;
}

typedef Cvec<double, 2> Cvec2;
typedef Cvec<double, 3> Cvec3;
typedef Cvec<double, 4> Cvec4;
typedef Cvec<float, 3> Cvec3f;
typedef Cvec<int, 2> Cvec2i;
