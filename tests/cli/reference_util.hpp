#pragma once
// The independent reference the calculator's tests check against: what a REP's numbers stand for,
// computed by Eigen alone (no orient code).
#include <Eigen/Geometry>
#include <cctype>
#include <cmath>
#include <string>
#include <vector>

namespace clitest {

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

inline const char* const kSeqs[] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz",
                             "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};

inline std::vector<std::string> all_reps() {
  std::vector<std::string> reps = {"quat", "quat-xyzw", "matrix", "axis-angle", "rotvec"};
  for (const char* s : kSeqs) reps.push_back(std::string("euler-") + s);
  return reps;
}

inline Vector3d axis_vector(char c) { return Vector3d::Unit(std::tolower(c) - 'x'); }
inline bool is_proper(const std::string& seq) { return std::tolower(seq[0]) == std::tolower(seq[2]); }

// The matrix a REP's numbers stand for, computed by Eigen alone.
inline Matrix3d reference_matrix(const std::string& rep, const std::vector<double>& v, bool degrees) {
  const double k = degrees ? M_PI / 180 : 1.0;
  // .at(): the vector's size is the REP's count (GCC cannot see that through the string compares).
  if (rep == "quat") return Quaterniond(v.at(0), v.at(1), v.at(2), v.at(3)).normalized().toRotationMatrix();
  if (rep == "quat-xyzw") return Quaterniond(v.at(3), v.at(0), v.at(1), v.at(2)).normalized().toRotationMatrix();
  if (rep == "matrix") {
    Matrix3d m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = v.at(static_cast<std::size_t>(3 * r + c));
    return m;
  }
  if (rep == "axis-angle") {
    const Vector3d a(v[0], v[1], v[2]);
    return a.norm() == 0 ? Matrix3d::Identity() : AngleAxisd(v.at(3) * k, a.normalized()).toRotationMatrix();
  }
  if (rep == "rotvec") {
    const Vector3d r = Vector3d(v[0], v[1], v[2]) * k;
    return r.norm() == 0 ? Matrix3d::Identity() : AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  }
  const std::string seq = rep.substr(6);
  const Matrix3d r1 = AngleAxisd(v[0] * k, axis_vector(seq[0])).toRotationMatrix();
  const Matrix3d r2 = AngleAxisd(v[1] * k, axis_vector(seq[1])).toRotationMatrix();
  const Matrix3d r3 = AngleAxisd(v[2] * k, axis_vector(seq[2])).toRotationMatrix();
  return std::isupper(static_cast<unsigned char>(seq[0])) ? Matrix3d(r1 * r2 * r3) : Matrix3d(r3 * r2 * r1);
}

}  // namespace clitest
