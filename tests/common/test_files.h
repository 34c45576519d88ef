// File and shell helpers shared by the tests that drive programs (the tool, lmp).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace dsph_test {

namespace fs = std::filesystem;

// "<suite>.<test>" of the running test, as a folder name ("" outside a test).
inline std::string current_test_folder()
{
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (!info) return "";
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  std::replace(name.begin(), name.end(), '/', '_');  // parameterised tests have '/' in their names
  return name;
}

// A fresh directory per test under DSPH_TEST_WORK_DIR/group, so tests can run in
// parallel and leave their evidence behind.
inline fs::path fresh_work_dir(const std::string& group)
{
  const fs::path dir = fs::path(DSPH_TEST_WORK_DIR) / group / current_test_folder();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline void write_text(const fs::path& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

// The file's content, empty when it cannot be read.
inline std::string read_text(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::vector<std::string> split(const std::string& text, char separator)
{
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  return parts;
}

inline std::vector<std::string> directory_entries(const fs::path& dir)
{
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

inline std::string shell_quote(const std::string& word)
{
  std::string quoted = "'";
  for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace dsph_test
