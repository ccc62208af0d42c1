// A folder of the running test's own, removed when the test ends: the process id and the test's
// name keep CTest's parallel processes and gtest's shards apart.
#pragma once
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

namespace pcphong {

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() / ("pcphong_test_" + std::to_string(getpid()) + "_" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

}  // namespace pcphong
