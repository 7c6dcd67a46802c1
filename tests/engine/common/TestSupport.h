#pragma once
// Shared helpers for the engine tests: real-data paths that skip when absent,
// per-test temporary folders, and the list of devices present for parameterised tests.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

#include "hf/core/Device.h"

namespace hf::test {

/// ../shared/data/<relative>, or an empty path when it is absent.
inline std::filesystem::path sharedData(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(HF_SHARED_DATA) / relative;
  return std::filesystem::exists(path) ? path : std::filesystem::path();
}

/// A fresh empty folder for one test, under the build tree.
inline std::filesystem::path freshTempDir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string unique = name;
  if (info) unique = std::string(info->test_suite_name()) + "." + info->name() + "." + name;
  for (char& c : unique)
    if (c == '/') c = '_';
  const std::filesystem::path path = std::filesystem::path(HF_TEST_TMP) / unique;
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return path;
}

/// A folder for data one test process shares between its tests (a suite fixture),
/// named by the process id: ctest runs each test in its own process, in parallel.
inline std::filesystem::path processTempDir(const std::string& name) {
  return std::filesystem::path(HF_TEST_TMP) / (name + "-" + std::to_string(::getpid()));
}

/// The CPU, and every CUDA GPU when this build has CUDA and a GPU is present.
inline std::vector<Device> devicesPresent() {
  std::vector<Device> devices{Device::cpu()};
  for (int i = 0; i < cudaDeviceCount(); ++i) devices.push_back(Device::cuda(i));
  return devices;
}

inline std::string deviceTestName(const ::testing::TestParamInfo<Device>& info) {
  return info.param.isCpu() ? std::string("cpu") : "cuda" + std::to_string(info.param.index());
}

}  // namespace hf::test

/// Skips the current test with a message when ../shared/data/<relative> is absent.
#define HF_REQUIRE_SHARED_DATA(var, relative)                                              \
  const std::filesystem::path var = ::hf::test::sharedData(relative);                      \
  if (var.empty()) GTEST_SKIP() << "real data ../shared/data/" << (relative)                \
                                << " is absent; this test needs it"

/// Skips the current test unless a CUDA GPU is usable.
#define HF_REQUIRE_CUDA()                                                                 \
  if (::hf::cudaDeviceCount() == 0)                                                       \
  GTEST_SKIP() << (::hf::cudaBuilt() ? "no CUDA GPU present" : "built without CUDA")
