// test_math.cpp -- GoogleTest checks for cvec.h, matrix4.h, quat.h, rigtform.h.
// Expectations come from independent math (hand-worked values, Rodrigues' formula, general Matrix4 algebra),
// not from the function under test. Build: g++ -std=c++17 -I. tests/test_math.cpp -lgtest -lgtest_main -pthread

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <type_traits>

#include "cvec.h"
#include "matrix4.h"
#include "quat.h"
#include "rigtform.h"

namespace {

constexpr double kTol = 1e-10;

void expectNear(const Cvec4& a, const Cvec4& b, double tol = kTol) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}
void expectNear(const Cvec3& a, const Cvec3& b, double tol = kTol) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tol) << "component " << i;
}
void expectNear(const Matrix4& a, const Matrix4& b, double tol = kTol) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(a(i, j), b(i, j), tol) << "entry (" << i << "," << j << ")";
}

struct Rng {
  std::mt19937 gen{12345u};
  double uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  Cvec3 vec(double r) { return Cvec3(uni(-r, r), uni(-r, r), uni(-r, r)); }
  Cvec3 unitVec() {
    for (;;) {
      const Cvec3 v = vec(1);
      if (norm2(v) > 1e-2 && norm2(v) <= 1) return normalize(v);
    }
  }
  Quat quat() { return Quat::makeAxisAngle(unitVec(), uni(-180, 180)); }
  RigTForm rbt() { return RigTForm(vec(5), quat()); }
};

// Perspective divide.
Cvec3 ndc(const Cvec4& c) { return Cvec3(c[0] / c[3], c[1] / c[3], c[2] / c[3]); }

}  // namespace

// ---- compile-time contracts ----
static_assert(std::is_constructible<Cvec3, double, double, double>::value, "Cvec3(x,y,z)");
static_assert(!std::is_constructible<Cvec3, double, double>::value, "wrong arity must not compile");
static_assert(!std::is_constructible<Cvec2, double, double, double>::value, "wrong arity must not compile");
static_assert(!std::is_constructible<Cvec4, double, double, double>::value, "wrong arity must not compile");
static_assert(std::is_constructible<Cvec3, Cvec4>::value && !std::is_convertible<Cvec4, Cvec3>::value,
              "truncation is explicit");
static_assert(!std::is_constructible<Cvec4, Cvec3>::value, "no widening without the extra component");
static_assert(!std::is_convertible<double, Cvec3>::value, "fill ctor is explicit");

TEST(Cvec, DefaultIsZeroAndConstructorsPlaceComponents) {
  EXPECT_EQ(Cvec3(), Cvec3(0, 0, 0));
  EXPECT_EQ(Cvec4(7), Cvec4(7, 7, 7, 7));
  const Cvec4 p(Cvec3(1, 2, 3), 1);
  EXPECT_EQ(p, Cvec4(1, 2, 3, 1));
  EXPECT_EQ(Cvec3(p), Cvec3(1, 2, 3));
  EXPECT_EQ(Cvec2(Cvec4(5, 6, 7, 8)), Cvec2(5, 6));
  EXPECT_NE(Cvec3(1, 2, 3), Cvec3(1, 2, 4));
  EXPECT_EQ(Cvec2i(3, -4)[1], -4);
}

TEST(Cvec, ArithmeticDotCrossNorm) {
  const Cvec3 a(1, 2, 3), b(4, -5, 6);
  EXPECT_EQ(a + b, Cvec3(5, -3, 9));
  EXPECT_EQ(a - b, Cvec3(-3, 7, -3));
  EXPECT_EQ(-a, Cvec3(-1, -2, -3));
  EXPECT_EQ(a * 2.0, Cvec3(2, 4, 6));
  EXPECT_EQ(2.0 * a, Cvec3(2, 4, 6));
  EXPECT_EQ(b / 2.0, Cvec3(2, -2.5, 3));
  EXPECT_DOUBLE_EQ(dot(a, b), 4 - 10 + 18);
  EXPECT_EQ(cross(Cvec3(1, 0, 0), Cvec3(0, 1, 0)), Cvec3(0, 0, 1));  // right-handed
  EXPECT_EQ(cross(a, b), Cvec3(2 * 6 - 3 * -5, 3 * 4 - 1 * 6, 1 * -5 - 2 * 4));
  EXPECT_DOUBLE_EQ(norm2(Cvec3(3, 4, 12)), 169);
  EXPECT_DOUBLE_EQ(norm(Cvec3(3, 4, 12)), 13);
  expectNear(normalize(Cvec3(3, 4, 12)), Cvec3(3.0 / 13, 4.0 / 13, 12.0 / 13));
  EXPECT_FLOAT_EQ(norm(Cvec3f(3, 4, 0)), 5.0f);
}

TEST(Matrix4, ColumnMajorWriteAndReadRoundTrip) {
  Matrix4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = 10 * r + c;
  float f[16];
  double d[16];
  m.writeToColumnMajorMatrix(f);
  m.writeToColumnMajorMatrix(d);
  EXPECT_EQ(f[1], 10.0f);  // column 0, row 1
  EXPECT_EQ(d[4], 1.0);    // column 1, row 0
  EXPECT_EQ(f[12], 3.0f);  // translation column starts at index 12
  Matrix4 back;
  back.readFromColumnMajorMatrix(f);
  expectNear(back, m, 0);
}

TEST(Matrix4, MatrixTimesPointTranslatesButDirectionDoesNot) {
  const Matrix4 t = Matrix4::makeTranslation(Cvec3(1, 2, 3)) * Matrix4::makeScale(Cvec3(2, 3, 4));
  expectNear(t * Cvec4(1, 1, 1, 1), Cvec4(3, 5, 7, 1));
  expectNear(t * Cvec4(1, 1, 1, 0), Cvec4(2, 3, 4, 0));
  EXPECT_TRUE(isAffine(t));
  EXPECT_FALSE(isAffine(Matrix4::makeProjection(60, 1, -1, -10)));
  expectNear(t + t - t * 2.0, Matrix4() * 0.0, 0);
}

TEST(Rotation, Rotating90DegreesFollowsRightHandRule) {
  const Cvec4 x(1, 0, 0, 0), y(0, 1, 0, 0), z(0, 0, 1, 0);
  expectNear(Matrix4::makeXRotation(90) * y, z);
  expectNear(Matrix4::makeYRotation(90) * z, x);
  expectNear(Matrix4::makeZRotation(90) * x, y);
  expectNear(Quat::makeXRotation(90) * y, z);
  expectNear(Quat::makeYRotation(90) * z, x);
  expectNear(Quat::makeZRotation(90) * x, y);
  expectNear(Matrix4::makeXRotation(90) * z, -y);  // and the second axis goes to minus the first
  expectNear(Matrix4::makeYRotation(90) * x, -z);
  expectNear(Matrix4::makeZRotation(90) * y, -x);
  expectNear(Quat::makeXRotation(90) * z, -y);
  // Hand value: 30 degrees about z takes x to (cos30, sin30, 0); w of a point is kept.
  expectNear(Quat::makeZRotation(30) * Cvec4(1, 0, 0, 1), Cvec4(std::sqrt(3.0) / 2, 0.5, 0, 1));
  expectNear(Matrix4::makeZRotation(30) * Cvec4(1, 0, 0, 1), Cvec4(std::sqrt(3.0) / 2, 0.5, 0, 1));
}

TEST(Quat, HamiltonProductAndInverse) {
  const Quat i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * i, -k);
  EXPECT_EQ(i * i, Quat(-1, 0, 0, 0));
  const Quat q(1, 2, -3, 4);  // not unit
  EXPECT_DOUBLE_EQ(norm2(q), 30);
  const Quat e = inv(q) * q;
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(e[c], Quat()[c], kTol);
  EXPECT_NEAR(norm(normalize(q)), 1, 1e-15);
}

TEST(Quat, RotationOfVectorMatchesQuatToMatrixAndRodrigues) {
  Rng rng;
  for (int trial = 0; trial < 200; ++trial) {
    const Cvec3 k = rng.unitVec(), v = rng.vec(3);
    const double deg = rng.uni(-360, 360), th = deg * kPi / 180;
    const Quat q = Quat::makeAxisAngle(k, deg);
    // Rodrigues: v cos + (k x v) sin + k (k.v)(1 - cos)
    const Cvec3 expect = v * std::cos(th) + cross(k, v) * std::sin(th) + k * (dot(k, v) * (1 - std::cos(th)));
    expectNear(Cvec3(q * Cvec4(v, 0)), expect);
    expectNear(quatToMatrix(q) * Cvec4(v, 1), Cvec4(expect, 1));
    // A non-unit multiple of q is the same rotation for operator*(Quat, Cvec4).
    expectNear(Cvec3((q * 3.0) * Cvec4(v, 0)), expect);
  }
}

TEST(RigTForm, RigTFormToMatrixAgreesWithApplyingToPointsAndVectors) {
  // Hand value: translate (1,2,3) after rotating 90 about z: x-axis point (1,0,0) -> (0,1,0) + t.
  const RigTForm h(Cvec3(1, 2, 3), Quat::makeZRotation(90));
  expectNear(h * Cvec4(1, 0, 0, 1), Cvec4(1, 3, 3, 1));
  expectNear(h * Cvec4(1, 0, 0, 0), Cvec4(0, 1, 0, 0));
  expectNear(rigTFormToMatrix(h), Matrix4::makeTranslation(Cvec3(1, 2, 3)) * Matrix4::makeZRotation(90));
  Rng rng;
  for (int trial = 0; trial < 100; ++trial) {
    const RigTForm a = rng.rbt();
    const Cvec4 p(rng.vec(4), 1), d(rng.vec(4), 0);
    expectNear(rigTFormToMatrix(a) * p, a * p);
    expectNear(rigTFormToMatrix(a) * d, a * d);
  }
}

TEST(RigTForm, RigTFormProductMatchesMatrixProduct) {
  Rng rng;
  for (int trial = 0; trial < 100; ++trial) {
    const RigTForm a = rng.rbt(), b = rng.rbt();
    expectNear(rigTFormToMatrix(a * b), rigTFormToMatrix(a) * rigTFormToMatrix(b));
    const Cvec4 p(rng.vec(4), 1);
    expectNear((a * b) * p, a * (b * p));
  }
}

TEST(RigTForm, InverseTimesSelfIsIdentity) {
  Rng rng;
  for (int trial = 0; trial < 100; ++trial) {
    const RigTForm a = rng.rbt();
    expectNear(rigTFormToMatrix(inv(a) * a), Matrix4());
    expectNear(rigTFormToMatrix(a * inv(a)), Matrix4());
    expectNear(rigTFormToMatrix(inv(a)), inv(rigTFormToMatrix(a)));
  }
}

TEST(RigTForm, DoMtoOwrtAEqualsAMAinvOAsMatrices) {
  Rng rng;
  for (int trial = 0; trial < 100; ++trial) {
    const RigTForm m = rng.rbt(), o = rng.rbt(), a = rng.rbt();
    const Matrix4 mm = rigTFormToMatrix(m), om = rigTFormToMatrix(o), am = rigTFormToMatrix(a);
    const Matrix4 expect = am * mm * inv(am) * om;  // general 4x4 algebra
    expectNear(rigTFormToMatrix(doMtoOwrtA(m, o, a)), expect, 1e-9);
  }
  // Hand value: rotating about a frame A at (5,0,0) spins an object at the origin around A's origin.
  const RigTForm aFrame(Cvec3(5, 0, 0));
  const RigTForm o2 = doMtoOwrtA(RigTForm(Quat::makeZRotation(180)), RigTForm(), aFrame);
  expectNear(o2.getTranslation(), Cvec3(10, 0, 0));
}

TEST(RigTForm, TransFactAndLinFactRecombineToOriginal) {
  Rng rng;
  const RigTForm a = rng.rbt();
  EXPECT_EQ(transFact(a).getRotation(), Quat());
  EXPECT_EQ(linFact(a).getTranslation(), Cvec3());
  expectNear(rigTFormToMatrix(transFact(a) * linFact(a)), rigTFormToMatrix(a));
  const Matrix4 m =
      Matrix4::makeTranslation(Cvec3(1, -2, 3)) * Matrix4::makeYRotation(40) * Matrix4::makeScale(Cvec3(2, 1, 0.5));
  expectNear(transFact(m) * linFact(m), m);
  expectNear(transFact(m) * Cvec4(0, 0, 0, 1), Cvec4(1, -2, 3, 1));
  expectNear(linFact(m) * Cvec4(0, 0, 0, 1), Cvec4(0, 0, 0, 1));
}

TEST(RigTForm, MillionRandomProductsKeepRotationUnit) {
  Rng rng;
  RigTForm acc;
  double worst = 0;
  for (int i = 0; i < 1000000; ++i) {
    // Slightly non-unit factors too, so renormalisation (not luck) is what keeps |q| at 1.
    const RigTForm f(rng.vec(1), rng.quat() * (1 + 1e-7 * rng.uni(-1, 1)));
    acc = (i % 2) ? acc * f : f * acc;
    worst = std::fmax(worst, std::fabs(norm(acc.getRotation()) - 1));
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_TRUE(isFinite(acc));
}

TEST(RigTForm, IsFiniteDetectsNanAndInf) {
  EXPECT_TRUE(isFinite(RigTForm()));
  EXPECT_FALSE(isFinite(RigTForm(Cvec3(0, std::nan(""), 0))));
  EXPECT_FALSE(isFinite(RigTForm(Quat(HUGE_VAL, 0, 0, 0))));
}

TEST(Projection, FovyProjectionMapsNearFarAndFovEdge) {
  const double fovy = 60, aspect = 1.5, n = -0.1, f = -50;
  const Matrix4 p = Matrix4::makeProjection(fovy, aspect, n, f);
  EXPECT_NEAR(ndc(p * Cvec4(0, 0, n, 1))[2], -1, kTol);
  EXPECT_NEAR(ndc(p * Cvec4(0, 0, f, 1))[2], 1, 1e-9);
  const double z = -7, halfH = -z * std::tan(fovy / 2 * kPi / 180);
  const Cvec3 top = ndc(p * Cvec4(0, halfH, z, 1));
  EXPECT_NEAR(top[1], 1, kTol);
  EXPECT_GT(top[2], -1);
  EXPECT_LT(top[2], 1);
  EXPECT_NEAR(ndc(p * Cvec4(aspect * halfH, 0, z, 1))[0], 1, kTol);
  EXPECT_NEAR(ndc(p * Cvec4(0, -halfH / 2, z, 1))[1], -0.5, kTol);
  // Depth increases monotonically with distance.
  EXPECT_LT(ndc(p * Cvec4(0, 0, -1, 1))[2], ndc(p * Cvec4(0, 0, -2, 1))[2]);
}

TEST(NormalMatrix, IsInverseTransposeOfLinearPartAndKeepsNormalsPerpendicular) {
  const Cvec3 s(2, 0.5, 3);
  const Matrix4 rot = Matrix4::makeXRotation(25) * Matrix4::makeZRotation(-70);
  const Matrix4 m = Matrix4::makeTranslation(Cvec3(4, 5, 6)) * rot * Matrix4::makeScale(s);
  // (R S)^-T = R^-T S^-T = R S^-1 for rotation R and diagonal S: computed without inv().
  const Matrix4 expect = rot * Matrix4::makeScale(Cvec3(1 / s[0], 1 / s[1], 1 / s[2]));
  expectNear(normalMatrix(m), expect);
  // A tangent/normal pair on the plane x + y + z = 0.
  const Cvec4 tangent(1, -1, 0, 0), normal(1, 1, 1, 0);
  ASSERT_DOUBLE_EQ(dot(tangent, normal), 0);
  const Cvec4 tT = m * tangent, nT = normalMatrix(m) * normal;
  EXPECT_NEAR(dot(tT, nT), 0, kTol);
  EXPECT_GT(std::fabs(dot(tT, m * normal)), 0.1);  // the naive transform would break perpendicularity
  EXPECT_DOUBLE_EQ(nT[3], 0);
}

TEST(Matrix4Inverse, InverseOfRandomAffineTimesOriginalIsIdentity) {
  Rng rng;
  for (int trial = 0; trial < 200; ++trial) {
    Matrix4 m = Matrix4::makeTranslation(rng.vec(10)) * quatToMatrix(rng.quat()) *
                Matrix4::makeScale(Cvec3(rng.uni(0.2, 5), rng.uni(0.2, 5), rng.uni(0.2, 5)));
    m(0, 1) += rng.uni(-1, 1);  // add shear so it is not just T R S
    const Matrix4 mi = inv(m);
    expectNear(mi * m, Matrix4(), 1e-9);
    expectNear(m * mi, Matrix4(), 1e-9);
    EXPECT_TRUE(isAffine(mi));
  }
  // Non-affine: the projection matrix is invertible too.
  const Matrix4 p = Matrix4::makeProjection(45, 1.3, -1, -100);
  expectNear(inv(p) * p, Matrix4(), 1e-9);
  // Zero (1e-17) leading pivots need row exchanges: a cyclic permutation, whose inverse is its transpose.
  Matrix4 perm;
  perm(0, 0) = perm(1, 1) = perm(2, 2) = 0;
  perm(0, 1) = perm(1, 2) = perm(2, 0) = 1;
  expectNear(inv(perm), transpose(perm));
  expectNear(inv(Matrix4::makeZRotation(90)), Matrix4::makeZRotation(-90));
  // Hand value: inverse of a scale+translate.
  const Matrix4 st = Matrix4::makeTranslation(Cvec3(2, 0, 0)) * Matrix4::makeScale(Cvec3(4, 4, 4));
  expectNear(inv(st), Matrix4::makeScale(Cvec3(0.25, 0.25, 0.25)) * Matrix4::makeTranslation(Cvec3(-2, 0, 0)));
}

TEST(Matrix4InverseDeathTest, SingularMatrixAsserts) {
#ifndef NDEBUG
  EXPECT_DEATH(inv(Matrix4::makeScale(Cvec3(1, 0, 1))), "singular");
#else
  GTEST_SKIP() << "asserts disabled";
#endif
}
