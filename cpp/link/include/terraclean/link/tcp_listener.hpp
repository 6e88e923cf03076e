#pragma once
/// The small pieces of a TCP server on POSIX sockets that the camera stream
/// and the operator console share: a listening socket, whole writes, and
/// reading an HTTP request head with a deadline.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "terraclean/link/file_descriptor.hpp"

namespace terraclean::link {

/// "host:port", with an IPv6 host in brackets.
std::string endpoint(const std::string& host, std::uint16_t port);

/// A socket bound to `host` (numeric IPv4 or IPv6, or a name; empty: every
/// interface) and `port` (0: a free one) and listening. Throws LinkError
/// naming `what` and the address if it cannot resolve, bind or listen.
FileDescriptor listen_tcp(const std::string& host, std::uint16_t port, const std::string& what);

/// The port a bound socket has.
std::uint16_t bound_port(const FileDescriptor& socket);

/// Accepts one pending connection, with TCP_NODELAY set; an invalid
/// descriptor when the client already gave up.
FileDescriptor accept_client(const FileDescriptor& listener, std::string* peer_address = nullptr);

/// Writes all `size` bytes; false once the peer is gone (or, with a send
/// timeout set on the socket, stopped reading for that long).
bool send_all(int fd, const void* data, std::size_t size);
inline bool send_text(int fd, std::string_view text) { return send_all(fd, text.data(), text.size()); }

/// Reads an HTTP request head up to its blank line, at most `max_bytes`
/// and for at most `timeout_ms` [ms]; whatever arrived (possibly a partial
/// head, or more than the head) otherwise.
std::string read_request_head(int fd, std::size_t max_bytes, int timeout_ms);

}  // namespace terraclean::link
