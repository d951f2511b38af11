// GPU test fixture: a lavapipe device with validation on. Every test fails if the validation layer
// reported any error or any warning that is not on the allow-list (src/gpu/context.cpp).
#pragma once

#include <memory>

#include <gtest/gtest.h>

#include "gpu/context.h"

namespace salamander::test {

// Creates the context once per test; TearDown checks the validation counters.
class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  gpu::GpuContext& context() { return *context_; }
  // For tests that enable synchronization validation / best practices.
  virtual gpu::ContextOptions contextOptions() const;

  std::unique_ptr<gpu::GpuContext> context_;
};

}  // namespace salamander::test
