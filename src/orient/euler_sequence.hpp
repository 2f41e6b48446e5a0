#pragma once
// The 24 Euler conventions by name (slide "Euler Angles": "No standard order for the use of the
// three axes"). Naming follows scipy: "ZYX" = intrinsic z-y'-x'', "zyx" = extrinsic (fixed axes).
#include <optional>
#include <string>
#include <string_view>

#include "orient/types.hpp"

namespace orient {

// The 12 valid sequences, lower case (Tait–Bryan first, then proper Euler).
inline constexpr std::string_view kEulerSequenceNames[12] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx",
                                                             "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"};

// "XYZ" → intrinsic, "xyz" → extrinsic. Mixed case ("Xyz"), a wrong length, letters other than
// x/y/z, or two equal neighbours ("xxy") → nullopt.
inline std::optional<EulerSequence> parse_euler_sequence(std::string_view s) {
  if (s.size() != 3) return std::nullopt;
  const bool upper = s[0] >= 'X' && s[0] <= 'Z';
  EulerSequence seq;
  seq.intrinsic = upper;
  for (int i = 0; i < 3; ++i) {
    const char base = upper ? 'X' : 'x';
    const int a = s[i] - base;
    if (a < 0 || a > 2) return std::nullopt;  // also rejects mixed case
    seq.axes[i] = static_cast<Axis>(a);
  }
  if (seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2]) return std::nullopt;
  return seq;
}

inline char axis_name(Axis a, bool upper) { return static_cast<char>((upper ? 'X' : 'x') + static_cast<int>(a)); }

inline std::string to_string(const EulerSequence& seq) {
  std::string s(3, ' ');
  for (int i = 0; i < 3; ++i) s[i] = axis_name(seq.axes[i], seq.intrinsic);
  return s;
}

// Proper Euler (first axis == third, e.g. ZXZ): middle angle in [0, pi], singular at 0 and pi.
// Tait–Bryan (three distinct axes, e.g. ZYX): middle angle in [-pi/2, pi/2], singular at ±pi/2.
inline bool is_proper_euler(const EulerSequence& seq) { return seq.axes[0] == seq.axes[2]; }

// All 24 conventions: the 12 extrinsic then the 12 intrinsic ones (for tests, benchmarks, menus).
inline std::array<EulerSequence, 24> all_euler_sequences() {
  std::array<EulerSequence, 24> out{};
  for (int i = 0; i < 24; ++i) {
    std::string name(kEulerSequenceNames[i % 12]);
    if (i >= 12)
      for (char& c : name) c = static_cast<char>(c - 'x' + 'X');
    out[i] = *parse_euler_sequence(name);
  }
  return out;
}

}  // namespace orient
