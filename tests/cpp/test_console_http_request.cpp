// The console's request-head parser: what it accepts and what it refuses.

#include <gtest/gtest.h>

#include "terraclean/console/http_request.hpp"

namespace terraclean::console {
namespace {

TEST(HttpRequest, ParsesMethodPathQueryAndHeaders) {
  const HttpRequest request =
      parse_request("POST /api/stop?token=ab%20c&x=1+2 HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Console-Token:  t0k \r\n\r\n");
  EXPECT_EQ(request.method, "POST");
  EXPECT_EQ(request.path, "/api/stop");
  EXPECT_EQ(request.parameter("token"), "ab c");
  EXPECT_EQ(request.parameter("x"), "1 2");
  EXPECT_EQ(request.parameter("missing"), std::nullopt);
  EXPECT_EQ(request.header("x-console-token"), "t0k");
  EXPECT_EQ(request.header("HOST"), "127.0.0.1");
}

TEST(HttpRequest, AcceptsBareNewlines) {
  const HttpRequest request = parse_request("GET / HTTP/1.0\nAccept: */*\n\n");
  EXPECT_EQ(request.path, "/");
  EXPECT_EQ(request.header("accept"), "*/*");
}

TEST(HttpRequest, RefusesMalformedHeads) {
  EXPECT_THROW(parse_request("GET / HTTP/1.1\r\nHost: x\r\n"), BadRequest);          // no blank line
  EXPECT_THROW(parse_request("GET /\r\n\r\n"), BadRequest);                           // no version
  EXPECT_THROW(parse_request("GET / HTTP/2.0\r\n\r\n"), BadRequest);                  // unsupported version
  EXPECT_THROW(parse_request("GET http://x/ HTTP/1.1\r\n\r\n"), BadRequest);          // not an absolute path
  EXPECT_THROW(parse_request("GET /a b HTTP/1.1\r\n\r\n"), BadRequest);               // too many spaces
  EXPECT_THROW(parse_request("GET /%zz HTTP/1.1\r\n\r\n"), BadRequest);               // bad escape
  EXPECT_THROW(parse_request("GET /%4 HTTP/1.1\r\n\r\n"), BadRequest);                // short escape
  EXPECT_THROW(parse_request("GET / HTTP/1.1\r\nno colon here\r\n\r\n"), BadRequest);  // bad header
  EXPECT_THROW(parse_request("G(T / HTTP/1.1\r\n\r\n"), BadRequest);                  // bad method
}

TEST(HttpRequest, NamesWhatIsWrong) {
  try {
    parse_request("GET / HTTP/9\r\n\r\n");
    FAIL() << "accepted HTTP/9";
  } catch (const BadRequest& error) {
    EXPECT_NE(std::string(error.what()).find("HTTP/9"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace terraclean::console
