#pragma once
// Counting operations instead of typing them in (slide "Quaternion Composition": "Compositing two
// rotations using quaternions take 16 multiplications and 12 additions").
// orient::Counted is a double that counts every multiplication, addition/subtraction, division and
// elementary function (sqrt, sin, cos, atan2, ...) applied to it. The library's templated code runs
// unchanged on it, so count_ops([]{ compose(q2, q1); }) measures the real code.
// Not counted: negation, comparisons, copies, abs and copysign (sign-bit operations, free on real hardware).
#include <cmath>
#include <limits>

namespace orient {

struct OpCounts {
  long long mul = 0;   // multiplications
  long long add = 0;   // additions and subtractions
  long long div = 0;   // divisions
  long long func = 0;  // sqrt, sin, cos, atan2, hypot, ... (each counts 1)
  friend bool operator==(const OpCounts&, const OpCounts&) = default;
};

// The one process-wide counter (thread-local: tests may run concurrently).
inline OpCounts& op_counter() {
  thread_local OpCounts counts;
  return counts;
}

class Counted {
 public:
  Counted() = default;  // trivial (glm keeps its components in a union), so uninitialized like double
  constexpr Counted(double v) : v_(v) {}  // NOLINT: implicit, so T(1), T(0.5) work in templates
  constexpr double value() const { return v_; }
  explicit constexpr operator double() const { return v_; }

  friend Counted operator+(Counted a, Counted b) { ++op_counter().add; return Counted(a.v_ + b.v_); }
  friend Counted operator-(Counted a, Counted b) { ++op_counter().add; return Counted(a.v_ - b.v_); }
  friend Counted operator*(Counted a, Counted b) { ++op_counter().mul; return Counted(a.v_ * b.v_); }
  friend Counted operator/(Counted a, Counted b) { ++op_counter().div; return Counted(a.v_ / b.v_); }
  friend constexpr Counted operator-(Counted a) { return Counted(-a.v_); }
  friend constexpr Counted operator+(Counted a) { return a; }
  Counted& operator+=(Counted b) { return *this = *this + b; }
  Counted& operator-=(Counted b) { return *this = *this - b; }
  Counted& operator*=(Counted b) { return *this = *this * b; }
  Counted& operator/=(Counted b) { return *this = *this / b; }

  friend constexpr bool operator==(Counted a, Counted b) { return a.v_ == b.v_; }
  friend constexpr auto operator<=>(Counted a, Counted b) { return a.v_ <=> b.v_; }

 private:
  double v_;
};

// Functions found by argument-dependent lookup from the templated code (`using std::sqrt; sqrt(x)`).
inline Counted sqrt(Counted a) { ++op_counter().func; return std::sqrt(a.value()); }
inline Counted sin(Counted a) { ++op_counter().func; return std::sin(a.value()); }
inline Counted cos(Counted a) { ++op_counter().func; return std::cos(a.value()); }
inline Counted atan2(Counted a, Counted b) { ++op_counter().func; return std::atan2(a.value(), b.value()); }
inline Counted hypot(Counted a, Counted b) { ++op_counter().func; return std::hypot(a.value(), b.value()); }
inline Counted round(Counted a) { return std::round(a.value()); }
inline Counted abs(Counted a) { return std::abs(a.value()); }
inline Counted copysign(Counted a, Counted b) { return std::copysign(a.value(), b.value()); }
inline bool isfinite(Counted a) { return std::isfinite(a.value()); }

// Runs f with the counter reset and returns what it counted.
template <class F>
inline OpCounts count_ops(F&& f) {
  op_counter() = OpCounts{};
  f();
  return op_counter();
}

}  // namespace orient

// GLM's vector/matrix templates accept any arithmetic-like scalar, but a few functions
// static_assert(numeric_limits<T>::is_iec559); Counted *is* an IEEE double underneath.
template <>
struct std::numeric_limits<orient::Counted> : public std::numeric_limits<double> {};
