// sys::module_candidates: the build tree's folder first, then the installed layout's lib/orientlab/.
#include "sys/module_path.hpp"

#include <gtest/gtest.h>

namespace {

TEST(ModulePath, ExecutableDirHoldsThisTest) {
  const std::filesystem::path dir = sys::executable_dir();
  ASSERT_FALSE(dir.empty());
  EXPECT_TRUE(std::filesystem::exists(dir / "sys_tests")) << dir;
}

TEST(ModulePath, BesideTheExecutableThenLibOrientlab) {
  const std::filesystem::path dir = sys::executable_dir();
  const auto c = sys::module_candidates("orientlab-x.so");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0], dir / "orientlab-x.so");
  EXPECT_EQ(c[1], dir.parent_path() / "lib" / "orientlab" / "orientlab-x.so");
}

TEST(ModulePath, NamesNoModuleItself) {
  const auto c = sys::module_candidates("orientlab-gl.so");
  ASSERT_FALSE(c.empty());
  for (const auto& p : c) EXPECT_EQ(p.filename(), "orientlab-gl.so");
}

}  // namespace
