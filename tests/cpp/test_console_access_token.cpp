// The per-run control token.

#include <gtest/gtest.h>

#include <set>

#include "terraclean/console/access_token.hpp"

namespace terraclean::console {
namespace {

TEST(AccessToken, Is32HexDigitsAndFreshEachTime) {
  std::set<std::string> seen;
  for (int i = 0; i < 50; ++i) {
    const std::string token = make_access_token();
    ASSERT_EQ(token.size(), 32u);
    EXPECT_EQ(token.find_first_not_of("0123456789abcdef"), std::string::npos) << token;
    seen.insert(token);
  }
  EXPECT_EQ(seen.size(), 50u);
}

TEST(AccessToken, MatchesOnlyItself) {
  const std::string token = make_access_token();
  EXPECT_TRUE(token_matches(token, token));
  EXPECT_FALSE(token_matches(token, ""));
  EXPECT_FALSE(token_matches(token, token.substr(1)));
  std::string other = token;
  other.back() = other.back() == '0' ? '1' : '0';
  EXPECT_FALSE(token_matches(token, other));
  EXPECT_FALSE(token_matches("", ""));  // a console without a token accepts nothing
}

}  // namespace
}  // namespace terraclean::console
