// Parsing an HTTP/1.x request head.

#include "terraclean/console/http_request.hpp"

#include <algorithm>
#include <cctype>

namespace terraclean::console {

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// `text` with %XX escapes decoded (and, in a query, '+' as a space).
std::string percent_decode(std::string_view text, bool query) {
  std::string decoded;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '%') {
      const int high = i + 1 < text.size() ? hex_value(text[i + 1]) : -1;
      const int low = i + 2 < text.size() ? hex_value(text[i + 2]) : -1;
      if (high < 0 || low < 0) {
        throw BadRequest("bad percent escape in \"" + std::string(text) + "\"");
      }
      decoded.push_back(static_cast<char>(high * 16 + low));
      i += 2;
    } else if (c == '+' && query) {
      decoded.push_back(' ');
    } else {
      decoded.push_back(c);
    }
  }
  return decoded;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
  return text;
}

bool is_token(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("!#$%&'*+-.^_`|~").find(c) != std::string_view::npos;
  });
}

void parse_query(std::string_view query, std::map<std::string, std::string>& into) {
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    if (!pair.empty()) {
      const std::size_t equals = pair.find('=');
      into[percent_decode(pair.substr(0, equals), true)] =
          equals == std::string_view::npos ? "" : percent_decode(pair.substr(equals + 1), true);
    }
    if (amp == std::string_view::npos) break;
    query.remove_prefix(amp + 1);
  }
}

}  // namespace

std::optional<std::string> HttpRequest::parameter(const std::string& name) const {
  const auto found = query.find(name);
  return found == query.end() ? std::nullopt : std::optional<std::string>(found->second);
}

std::optional<std::string> HttpRequest::header(const std::string& name) const {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  const auto found = headers.find(lower);
  return found == headers.end() ? std::nullopt : std::optional<std::string>(found->second);
}

HttpRequest parse_request(std::string_view head) {
  std::size_t end = head.find("\r\n\r\n");
  if (end == std::string_view::npos) end = head.find("\n\n");
  if (end == std::string_view::npos) {
    throw BadRequest("incomplete request head (no blank line within the first " + std::to_string(head.size()) +
                     " bytes)");
  }
  head = head.substr(0, end);
  const std::size_t line_end = head.find('\n');
  const std::string_view line = trim(head.substr(0, line_end));
  const std::size_t first = line.find(' ');
  const std::size_t second = first == std::string_view::npos ? first : line.find(' ', first + 1);
  if (first == std::string_view::npos || second == std::string_view::npos ||
      line.find(' ', second + 1) != std::string_view::npos) {
    throw BadRequest("malformed request line \"" + std::string(line.substr(0, 200)) + "\"");
  }
  HttpRequest request;
  request.method = std::string(line.substr(0, first));
  if (!is_token(request.method)) {
    throw BadRequest("malformed method \"" + request.method.substr(0, 40) + "\"");
  }
  const std::string_view target = line.substr(first + 1, second - first - 1);
  const std::string_view version = line.substr(second + 1);
  if (version != "HTTP/1.1" && version != "HTTP/1.0") {
    throw BadRequest("unsupported version \"" + std::string(version.substr(0, 40)) + "\"");
  }
  if (target.empty() || target.front() != '/') {
    throw BadRequest("request target must be an absolute path, got \"" + std::string(target.substr(0, 200)) + "\"");
  }
  const std::string_view without_fragment = target.substr(0, target.find('#'));
  const std::size_t question = without_fragment.find('?');
  request.path = percent_decode(without_fragment.substr(0, question), false);
  if (question != std::string_view::npos) {
    parse_query(without_fragment.substr(question + 1), request.query);
  }
  std::string_view rest = line_end == std::string_view::npos ? std::string_view() : head.substr(line_end + 1);
  while (!rest.empty()) {
    const std::size_t next = rest.find('\n');
    const std::string_view header = trim(rest.substr(0, next));
    rest = next == std::string_view::npos ? std::string_view() : rest.substr(next + 1);
    if (header.empty()) continue;
    const std::size_t colon = header.find(':');
    if (colon == std::string_view::npos || !is_token(header.substr(0, colon))) {
      throw BadRequest("malformed header \"" + std::string(header.substr(0, 200)) + "\"");
    }
    std::string name(header.substr(0, colon));
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
    request.headers[name] = std::string(trim(header.substr(colon + 1)));
  }
  return request;
}

}  // namespace terraclean::console
