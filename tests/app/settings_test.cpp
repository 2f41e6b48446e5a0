// What the demo remembers (the projector's UI scale): round trip, atomic replace, and a broken
// file that must not stop the demo from starting.
#include "app/settings.hpp"

#include <fstream>

#include <gtest/gtest.h>

namespace {

std::filesystem::path temp_dir() {
  const auto d = std::filesystem::temp_directory_path() / ("orientlab-settings-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(d);
  return d;
}

TEST(Settings, MissingFileGivesDefaults) {
  std::string warning;
  const app::Settings s = app::load_settings(temp_dir() / "none.json", &warning);
  EXPECT_EQ(s.ui_scale, 0.0f);
  EXPECT_TRUE(warning.empty());
}

TEST(Settings, RoundTripCreatesTheFolder) {
  const auto path = temp_dir() / "orientlab" / "settings.json";
  app::Settings s;
  s.ui_scale = 1.75f;
  std::string error;
  ASSERT_TRUE(app::save_settings(path, s, &error)) << error;
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  std::string warning;
  EXPECT_EQ(app::load_settings(path, &warning).ui_scale, 1.75f);
  s.ui_scale = 2.0f;
  ASSERT_TRUE(app::save_settings(path, s, &error));
  EXPECT_EQ(app::load_settings(path, &warning).ui_scale, 2.0f);
  std::filesystem::remove_all(path.parent_path().parent_path());
}

TEST(Settings, BrokenFileWarnsAndGivesDefaults) {
  const auto dir = temp_dir();
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "settings.json") << "{\"ui_scale\": ";
  std::string warning;
  EXPECT_EQ(app::load_settings(dir / "settings.json", &warning).ui_scale, 0.0f);
  EXPECT_NE(warning.find("settings.json"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Settings, OutOfRangeScaleIsIgnored) {
  const auto dir = temp_dir();
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "settings.json") << "{\"ui_scale\": 40}";
  std::string warning;
  EXPECT_EQ(app::load_settings(dir / "settings.json", &warning).ui_scale, 0.0f);
  std::filesystem::remove_all(dir);
}

}  // namespace
