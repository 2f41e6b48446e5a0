#include "sys/module_path.hpp"

#include <system_error>

namespace sys {

std::filesystem::path executable_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

std::vector<std::filesystem::path> module_candidates(std::string_view file_name) {
  const std::filesystem::path dir = executable_dir();
  if (dir.empty()) return {};
  // The installed layout, P/bin → P/lib/orientlab, written without "..", so messages name a real folder.
  return {dir / file_name, dir.parent_path() / "lib" / "orientlab" / file_name};
}

}  // namespace sys
