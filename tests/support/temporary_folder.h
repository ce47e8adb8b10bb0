// A fresh folder for one test's files, removed with everything in it.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

namespace test_support
{
  /// <temp>/heartloop_<prefix>_<pid>_<test name>, empty at the start.
  class TemporaryFolder
  {
  public:
    explicit TemporaryFolder(const std::string &prefix)
        : path_(
            std::filesystem::temp_directory_path() /
            ("heartloop_" + prefix + "_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name()))
    {
      std::filesystem::remove_all(path_);
      std::filesystem::create_directories(path_);
    }

    ~TemporaryFolder()
    {
      std::error_code ignored;
      std::filesystem::remove_all(path_, ignored);
    }

    const std::filesystem::path &
    path() const
    {
      return path_;
    }

  private:
    std::filesystem::path path_;
  };
} // namespace test_support
