// Status and Result<T>: the one error convention (slam/status.hpp).
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>

#include "activemap/slam/status.hpp"

namespace activemap {
namespace {

Result<int> half(int x) {
  if (x % 2) return Status::bad_input("half: " + std::to_string(x) + " is odd");
  return x / 2;
}

TEST(Status, OkByDefaultAndErrorsCarryTheirKindAndMessage) {
  EXPECT_TRUE(Status{}.ok());
  const Status e = Status::failure("no GL");
  EXPECT_FALSE(e.ok());
  EXPECT_FALSE(static_cast<bool>(e));
  EXPECT_EQ(e.kind(), ErrorKind::kFailure);
  EXPECT_EQ(e.with_context("render").why(), "render: no GL");
  EXPECT_TRUE(Status{}.with_context("x").ok());
  EXPECT_EQ(Status::bad_input("x").kind(), ErrorKind::kBadInput);
}

TEST(Result, HoldsAValueOrTheErrorAndRefusesToHandOutAValueItDoesNotHave) {
  const Result<int> ok = half(8);
  ASSERT_TRUE(ok);
  EXPECT_EQ(*ok, 4);
  const Result<int> bad = half(3);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.status().kind(), ErrorKind::kBadInput);
  EXPECT_EQ(bad.why(), "half: 3 is odd");
  EXPECT_THROW((void)bad.value(), std::logic_error);  // a programmer error
  EXPECT_THROW(Result<int>(Status{}), std::logic_error);
  Result<std::unique_ptr<int>> moved(std::make_unique<int>(5));
  std::unique_ptr<int> p = std::move(moved).value();
  EXPECT_EQ(*p, 5);
}

}  // namespace
}  // namespace activemap
