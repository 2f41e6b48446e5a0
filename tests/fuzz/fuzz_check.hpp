#pragma once
// What a harness does when it finds a wrong answer (not a crash the sanitizers see): say what, then
// abort, so libFuzzer records the input as a crash like any other finding.
#include <cstdio>
#include <cstdlib>
#include <string>

namespace fuzz {

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

inline void check(bool ok, const std::string& what) {
  if (!ok) fail(what);
}

}  // namespace fuzz
