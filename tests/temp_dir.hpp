// Test helper shared by the suites: a fresh empty directory for one test, removed afterwards.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

namespace ppfxt::test {

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    static int counter = 0;  // several directories may live in one test
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path = std::filesystem::temp_directory_path() /
           ("ppfxt_test_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" +
            info->name() + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  /// Number of entries in the directory.
  std::size_t entries() const {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path)) ++n;
    return n;
  }
};

}  // namespace ppfxt::test
