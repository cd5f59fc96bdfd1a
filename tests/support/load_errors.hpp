// The first error of a configuration that must be refused: at the expected line, path and message (the
// edited-file tests of tests/config). Header only, with GoogleTest. Included as "../support/load_errors.hpp".
#pragma once

#include "helix/config/aircraft_config.hpp"

#include <gtest/gtest.h>

#include <string>

namespace helix::test {

// The load failed and its first error is `line`: `path`: a message that contains `message`; every error is
// printed when it is not.
inline void expect_first_error(const config::LoadResult& r, int line, const std::string& path, const std::string& message) {
  EXPECT_FALSE(r.config.has_value());
  ASSERT_FALSE(r.errors.empty());
  std::string all;
  for (const config::LoadError& err : r.errors) all += err.to_string() + "\n";
  const config::LoadError& first = r.errors.front();
  EXPECT_EQ(first.line, line) << all;
  EXPECT_EQ(first.path, path) << all;
  EXPECT_NE(first.message.find(message), std::string::npos) << all;
}

}  // namespace helix::test
