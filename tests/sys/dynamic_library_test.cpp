// sys::DynamicLibrary: what the image plugin and the OSMesa loaders rely on.
#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "sys/dynamic_library.hpp"

namespace {

using Cos = double (*)(double);

TEST(DynamicLibrary, FindsAFunctionOfALoadedLibrary) {
  const sys::DynamicLibrary libm = sys::DynamicLibrary::open("libm.so.6");
  const Cos cos = libm.find<Cos>("cos");
  ASSERT_NE(cos, nullptr);
  EXPECT_DOUBLE_EQ(cos(0.0), 1.0);
  EXPECT_EQ(libm.path(), "libm.so.6");
}

TEST(DynamicLibrary, AMissingSymbolIsNullOrANamedError) {
  const sys::DynamicLibrary libm = sys::DynamicLibrary::open("libm.so.6");
  Cos f = nullptr;
  EXPECT_FALSE(libm.bind("orientlab_no_such_symbol", f));
  EXPECT_EQ(f, nullptr);
  try {
    libm.require("orientlab_no_such_symbol", f);
    FAIL() << "no error";
  } catch (const sys::LoadError& e) {
    EXPECT_EQ(std::string(e.what()), "libm.so.6 has no symbol orientlab_no_such_symbol");
  }
}

TEST(DynamicLibrary, AMissingLibraryIsAnErrorWithTheLoadersReason) {
  try {
    sys::DynamicLibrary::open("/no/such/dir/libnothing.so");
    FAIL() << "no error";
  } catch (const sys::LoadError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/no/such/dir/libnothing.so"), std::string::npos) << what;
    EXPECT_NE(what.find("No such file"), std::string::npos) << what;
  }
}

TEST(DynamicLibrary, MovedFromOwnsNothingAndTheMovedToStillWorks) {
  sys::DynamicLibrary a = sys::DynamicLibrary::open("libm.so.6");
  sys::DynamicLibrary b = std::move(a);
  EXPECT_EQ(a.find<Cos>("cos"), nullptr);  // NOLINT(bugprone-use-after-move): empty by contract
  ASSERT_NE(b.find<Cos>("cos"), nullptr);
  a = std::move(b);
  EXPECT_DOUBLE_EQ(a.find<Cos>("cos")(0.0), 1.0);
}

}  // namespace
