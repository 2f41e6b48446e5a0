// What the demo remembers (the projector's UI scale): round trip, atomic replace, and a broken
// file that must not stop the demo from starting.
#include "app/settings.hpp"

#include <sys/stat.h>

#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace {

std::filesystem::path temp_dir() {
  const auto d = std::filesystem::temp_directory_path() / ("orientlab-settings-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                                          ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(d);
  return d;
}

TEST(Settings, MissingFileGivesDefaults) {
  std::vector<std::string> warnings;
  const app::Settings s = app::load_settings(temp_dir() / "none.json", &warnings);
  EXPECT_EQ(s.ui_scale, 0.0f);
  EXPECT_TRUE(warnings.empty());
}

TEST(Settings, RoundTripCreatesTheFolder) {
  const auto path = temp_dir() / "orientlab" / "settings.json";
  app::Settings s;
  s.ui_scale = 1.75f;
  std::string error;
  ASSERT_TRUE(app::save_settings(path, s, &error)) << error;
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp"));
  std::vector<std::string> warnings;
  EXPECT_EQ(app::load_settings(path, &warnings).ui_scale, 1.75f);
  s.ui_scale = 2.0f;
  s.screenshots_dir = "shots";
  ASSERT_TRUE(app::save_settings(path, s, &error));
  EXPECT_EQ(app::load_settings(path, &warnings).ui_scale, 2.0f);
  EXPECT_EQ(app::load_settings(path, &warnings).screenshots_dir, "shots");
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  std::filesystem::remove_all(path.parent_path().parent_path());
}

// What load_settings says about a file of this text (its warnings joined by "|").
struct Loaded {
  app::Settings settings;
  std::string said;
};
Loaded load_text(const std::filesystem::path& dir, const std::string& text) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "settings.json", std::ios::binary) << text;
  std::vector<std::string> warnings;
  Loaded out{app::load_settings(dir / "settings.json", &warnings), {}};
  for (const std::string& w : warnings) out.said += (out.said.empty() ? "" : "|") + w;
  return out;
}

TEST(Settings, BrokenFileWarnsAndGivesDefaults) {
  const auto dir = temp_dir();
  const Loaded l = load_text(dir, "{\"ui_scale\": ");
  EXPECT_EQ(l.settings.ui_scale, 0.0f);
  EXPECT_NE(l.said.find((dir / "settings.json").string() + ": ignored, the defaults are used ("), std::string::npos)
      << l.said;
  std::filesystem::remove_all(dir);
}

// A bad value is skipped with a warning naming the file and the key; the good values beside it are kept.
TEST(Settings, BadValuesAreIgnoredWithAWarningNamingTheKey) {
  const auto dir = temp_dir();
  const std::string file = (dir / "settings.json").string();
  Loaded l = load_text(dir, "{\"ui_scale\": 40, \"screenshots_dir\": \"shots\"}");
  EXPECT_EQ(l.settings.ui_scale, 0.0f);
  EXPECT_EQ(l.settings.screenshots_dir, "shots");
  EXPECT_EQ(l.said, file + ": ui_scale: outside 0.5 ... 4 (ignored)");
  l = load_text(dir, "{\"ui_scale\": \"big\", \"screenshots_dir\": 7, \"colour\\u001b[31m\": 1}");
  EXPECT_EQ(l.said, file + ": colour\\x1b[31m: not a setting (ignored)|" + file + ": screenshots_dir: not a string (ignored)|" +
                        file + ": ui_scale: not a number (ignored)");
  l = load_text(dir, "{\"ui_scale\": 1e999}");  // over a double: the whole file is refused, not a crash
  EXPECT_NE(l.said.find("ignored, the defaults are used"), std::string::npos) << l.said;
  l = load_text(dir, "[1.5]");
  EXPECT_EQ(l.said, file + ": not a JSON object (ignored: the defaults are used)");
  l = load_text(dir, std::string("{\"ui_scale\": 2}\0{\"ui_scale\": 3}", 30));
  EXPECT_EQ(l.settings.ui_scale, 0.0f);
  EXPECT_NE(l.said.find("a NUL byte"), std::string::npos) << l.said;
  std::filesystem::remove_all(dir);
}

TEST(Settings, HugeAndDeepFilesAreRefusedWithoutACrash) {
  const auto dir = temp_dir();
  Loaded l = load_text(dir, "{\"screenshots_dir\": \"" + std::string(100000, 'a') + "\"}");
  EXPECT_NE(l.said.find("100023 bytes is larger than the limit for the settings file (65536 bytes)"), std::string::npos)
      << l.said;
  // 100,000 levels crashed a recursive parser; the limit stops the parser as it descends.
  l = load_text(dir, "{\"x\": " + std::string(30000, '[') + std::string(30000, ']') + "}");
  EXPECT_NE(l.said.find("nested deeper than 8 levels"), std::string::npos) << l.said;
  EXPECT_EQ(l.settings.ui_scale, 0.0f);
  std::filesystem::remove_all(dir);
}

// A FIFO at the settings path would block a plain read for ever (the demo would never open); a directory
// there is no file either.
TEST(Settings, AFifoOrAFolderAtThePathIsRefusedWithoutBlocking) {
  const auto dir = temp_dir();
  std::filesystem::create_directories(dir);
  ASSERT_EQ(::mkfifo((dir / "settings.json").c_str(), 0600), 0);
  std::vector<std::string> warnings;
  EXPECT_EQ(app::load_settings(dir / "settings.json", &warnings).ui_scale, 0.0f);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("settings.json: is a FIFO, not a regular file (the settings file) (ignored"),
            std::string::npos)
      << warnings[0];
  EXPECT_EQ(app::load_settings(dir, &warnings).ui_scale, 0.0f);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("is a directory"), std::string::npos) << warnings[0];
  std::filesystem::remove_all(dir);
}

}  // namespace
