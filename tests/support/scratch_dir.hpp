// A scratch directory of the running test's own. ctest runs every test as its own process, in
// parallel (-j2 and more), so two tests of one file that wrote a fixed temp name raced: one
// truncated the deck while the other read it. The name carries the process id and the test;
// the directories a process made are removed when it exits.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

namespace cabledyn::test {

struct ScratchDirs {
  std::vector<std::filesystem::path> made;
  ~ScratchDirs() {
    std::error_code ignored;
    for (const auto& dir : made) std::filesystem::remove_all(dir, ignored);
  }
};

inline std::filesystem::path scratch_dir(const std::string& tag) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "none";
  for (char& c : test)
    if (c == '/') c = '_';  // parameterised test names carry slashes
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("cabledyn_" + tag + "_" + std::to_string(::getpid()) + "_" + test);
  static ScratchDirs dirs;
  if (std::filesystem::create_directories(dir)) dirs.made.push_back(dir);
  return dir;
}

}  // namespace cabledyn::test
