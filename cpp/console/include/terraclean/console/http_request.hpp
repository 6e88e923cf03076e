#pragma once
/// The head of one HTTP/1.x request, as the console reads it: the method,
/// the path, the query parameters and the headers. The body is never read:
/// every console request is a bodiless GET or POST.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace terraclean::console {

struct HttpRequest {
  std::string method;                          ///< "GET", "POST", ...
  std::string path;                            ///< Percent-decoded, without the query: "/api/stop".
  std::map<std::string, std::string> query;    ///< Percent-decoded query parameters.
  std::map<std::string, std::string> headers;  ///< Names lower-cased, values trimmed.

  /// The query parameter or header `name`, if present.
  std::optional<std::string> parameter(const std::string& name) const;
  std::optional<std::string> header(const std::string& name) const;
};

/// A request head that breaks HTTP/1.x; the message names what is wrong.
class BadRequest : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a request head (the request line and the headers, up to the blank
/// line). Throws BadRequest for an incomplete head, a malformed request
/// line, a target that is not an absolute path, a version other than
/// HTTP/1.0 or HTTP/1.1, a bad percent escape or a header without a colon.
HttpRequest parse_request(std::string_view head);

}  // namespace terraclean::console
