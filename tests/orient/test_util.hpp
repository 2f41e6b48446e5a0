#pragma once
// Shared helpers for the orient tests: reproducible random rotations and distance measures.
#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "orient/quaternion.hpp"
#include "orient/types.hpp"

namespace orient::test {

// A uniformly distributed random rotation (normalized 4-D Gaussian), fixed seed per generator.
class RandomRotations {
 public:
  explicit RandomRotations(unsigned seed = 20260312u) : rng_(seed) {}
  Quat<double> quat() {
    Quat<double> q{n_(rng_), n_(rng_), n_(rng_), n_(rng_)};
    return normalized(q);
  }
  Vec3<double> vec() { return Vec3<double>(n_(rng_), n_(rng_), n_(rng_)); }
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> n_{0.0, 1.0};
};

// Distance between two quaternions as rotations (q and −q equal): min(‖a − b‖, ‖a + b‖).
inline double quat_distance(const Quat<double>& a, const Quat<double>& b) {
  return std::min(norm(a - b), norm(a + b));
}

inline double max_abs_diff(const Mat3<double>& a, const Mat3<double>& b) {
  double m = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m = std::max(m, std::abs(a[c][r] - b[c][r]));
  return m;
}

inline double max_abs_diff(const Vec3<double>& a, const Vec3<double>& b) {
  return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

inline Mat3<double> from_eigen(const Eigen::Matrix3d& e) {
  Mat3<double> m(0.0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = e(r, c);
  return m;
}

inline Eigen::Matrix3d to_eigen(const Mat3<double>& m) {
  Eigen::Matrix3d e;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) e(r, c) = m[c][r];
  return e;
}

inline Eigen::Quaterniond to_eigen(const Quat<double>& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z); }

}  // namespace orient::test
