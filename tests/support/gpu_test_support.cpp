#include "support/gpu_test_support.h"

namespace salamander::test {

gpu::ContextOptions GpuTest::contextOptions() const { return {.validation = true}; }

void GpuTest::SetUp() {
  auto context = gpu::GpuContext::create(contextOptions());
  ASSERT_TRUE(context.ok()) << context.error().message;
  context_ = std::move(context).value();
}

void GpuTest::TearDown() {
  if (!context_) return;
  context_->waitIdle();
  const auto validation = context_->validationCounters();
  // Destroying the context also reports leaked objects through the validation layer; count after it.
  context_.reset();
  const std::uint32_t errors = validation->errors.load();
  const std::uint32_t warnings = validation->warnings.load();
  EXPECT_EQ(errors, 0u) << "validation errors (see the log above)";
  EXPECT_EQ(warnings, 0u) << "validation warnings not on the allow-list (see the log above)";
}

}  // namespace salamander::test
