// Counted operation costs (slide "Quaternion Composition": "16 multiplications and 12 additions").
// The figures come from running the library's templated code on orient::Counted.
#include <cstdio>
#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "orient/costs.hpp"
#include "orient/op_count.hpp"

using namespace orient;

namespace {
void record(const char* what, const OpCounts& c) {
  std::printf("  %-32s %3lld mul %3lld add %2lld div %2lld func\n", what, c.mul, c.add, c.div, c.func);
  ::testing::Test::RecordProperty(std::string(what) + "_mul", static_cast<int>(c.mul));
  ::testing::Test::RecordProperty(std::string(what) + "_add", static_cast<int>(c.add));
}
}  // namespace

TEST(OpCount, CountedScalarCountsAndResets) {
  const OpCounts c = count_ops([] {
    Counted a = 2.0, b = 3.0;
    Counted r = a * b + a - b / a;
    r = sqrt(r);
    (void)r;
  });
  EXPECT_EQ(c, (OpCounts{1, 2, 1, 1}));
  EXPECT_EQ(count_ops([] {}), OpCounts{});
}

// The lecture's claim, checked on the real Hamilton product.
TEST(OpCount, QuaternionCompositionIsSixteenMulTwelveAdd) {
  const Quat<Counted> a{0.5, 0.5, 0.5, 0.5}, b{0.1, 0.7, 0.1, 0.7};
  const OpCounts c = count_ops([&] { (void)hamilton(a, b); });
  record("quaternion compose", c);
  EXPECT_EQ(c.mul, 16);
  EXPECT_EQ(c.add, 12);
  EXPECT_EQ(c.div + c.func, 0);
}

TEST(OpCount, MatrixComposeAndRotate) {
  const Mat3<Counted> m(Counted(0.5));
  const Vec3<Counted> v(Counted(1), Counted(2), Counted(3));
  const OpCounts compose_c = count_ops([&] { (void)compose(m, m); });
  const OpCounts rotate_c = count_ops([&] { (void)rotate(m, v); });
  record("matrix compose", compose_c);
  record("matrix rotate", rotate_c);
  EXPECT_EQ(compose_c, (OpCounts{27, 18, 0, 0}));
  EXPECT_EQ(rotate_c, (OpCounts{9, 6, 0, 0}));
}

// compose() of double matrices runs a SIMD arrangement (rotation_matrix.hpp, product_simd), not
// the generic code counted above: it must be the same arithmetic — every entry bit-identical to
// the counted product's, on general matrices (not only rotations), also when the result is
// assigned over an operand.
TEST(OpCount, DoubleMatrixComposeIsTheCountedArithmetic) {
  std::mt19937_64 rng(41);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int t = 0; t < 20000; ++t) {
    Mat3<double> a, b;
    Mat3<Counted> ca, cb;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) {
        a[c][r] = n(rng) * (t % 7 == 0 ? 1e150 : 1.0), b[c][r] = n(rng);
        ca[c][r] = a[c][r], cb[c][r] = b[c][r];
      }
    Mat3<Counted> counted;
    const OpCounts ops = count_ops([&] { counted = compose(ca, cb); });
    ASSERT_EQ(ops, (OpCounts{27, 18, 0, 0}));
    const Mat3<double> fast = compose(a, b);
    Mat3<double> over_left = a, over_right = b;
    over_left = compose(over_left, b);
    over_right = compose(a, over_right);
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) {
        const double want = counted[c][r].value();
        ASSERT_EQ(std::memcmp(&fast[c][r], &want, sizeof want), 0) << t << " [" << c << "][" << r << "]";
        ASSERT_EQ(over_left[c][r], want);
        ASSERT_EQ(over_right[c][r], want);
      }
  }
}

// compose() of double quaternions runs a SIMD arrangement (quaternion.hpp, hamilton_simd), not the
// generic hamilton counted above: it must be the same arithmetic — every component bit-identical
// to the counted product's, on general (non-unit, widely scaled) quaternions and on unit ones, also
// when the result is assigned over an operand.
TEST(OpCount, DoubleQuaternionComposeIsTheCountedArithmetic) {
  std::mt19937_64 rng(43);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int t = 0; t < 40000; ++t) {
    double c[8];
    for (double& v : c) v = n(rng);
    if (t % 5 == 0) c[t % 8] *= 1e150;
    if (t % 7 == 0) c[(t / 7) % 8] *= 1e-150;
    if (t % 11 == 0) c[(t / 11) % 8] = 0.0;
    Quat<double> a{c[0], c[1], c[2], c[3]}, b{c[4], c[5], c[6], c[7]};
    if (t % 2 == 1) a = normalized(a), b = normalized(b);
    const Quat<Counted> ca{a.w, a.x, a.y, a.z}, cb{b.w, b.x, b.y, b.z};
    Quat<Counted> counted;
    const OpCounts ops = count_ops([&] { counted = compose(ca, cb); });
    ASSERT_EQ(ops, (OpCounts{16, 12, 0, 0}));
    const Quat<double> fast = compose(a, b);
    Quat<double> over_left = a, over_right = b;
    over_left = compose(over_left, b);
    over_right = compose(a, over_right);
    const double want[4] = {counted.w.value(), counted.x.value(), counted.y.value(), counted.z.value()};
    ASSERT_EQ(std::memcmp(&fast, want, sizeof want), 0) << t;
    ASSERT_EQ(std::memcmp(&over_left, want, sizeof want), 0) << t;
    ASSERT_EQ(std::memcmp(&over_right, want, sizeof want), 0) << t;
    const Quat<double> scalar = hamilton(a, b);  // the double scalar path: the same bits too
    ASSERT_EQ(std::memcmp(&scalar, want, sizeof want), 0) << t;
  }
}

// q v q⁻¹ as two Hamilton products costs 32 mul + 24 add; the cross-product form far less.
TEST(OpCount, QuaternionRotateNaiveVersusOptimized) {
  const Quat<Counted> q{0.5, 0.5, 0.5, 0.5};
  const Vec3<Counted> v(Counted(1), Counted(2), Counted(3));
  const OpCounts naive = count_ops([&] { (void)rotate_naive(q, v); });
  const OpCounts fast = count_ops([&] { (void)rotate(q, v); });
  record("quaternion rotate (q v q^-1)", naive);
  record("quaternion rotate (optimized)", fast);
  EXPECT_EQ(naive, (OpCounts{32, 24, 0, 0}));
  EXPECT_EQ(fast, (OpCounts{15, 15, 0, 0}));
}

// The table `orientlab compare` prints: ordered as the lecture argues.
TEST(OpCount, RepresentationTable) {
  const auto costs = counted_costs();
  for (const RepresentationCosts& r : costs) {
    std::printf("%s (%d numbers)\n", r.name, r.numbers_stored);
    record("  compose", r.compose);
    record("  rotate", r.rotate);
    record("  rotate (alt)", r.rotate_alt);
    record("  to matrix", r.to_matrix);
  }
  const auto& matrix = costs[0];
  const auto& euler = costs[1];
  const auto& quat = costs[3];
  EXPECT_EQ(quat.compose.mul, 16);
  EXPECT_EQ(matrix.compose.mul, 27);
  // Slide "Euler Angles": composing goes through conversions, costing far more (and trig).
  EXPECT_GT(euler.compose.mul, matrix.compose.mul);
  EXPECT_GT(euler.compose.func, 0);
  EXPECT_LT(quat.rotate.mul, quat.rotate_alt.mul);
  EXPECT_EQ(matrix_from_quat(Quat<Counted>{1, 0, 0, 0})[0][0].value(), 1.0);
}
