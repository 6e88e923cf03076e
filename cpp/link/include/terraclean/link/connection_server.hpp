#pragma once
/// The accept loop of a small TCP server and a thread per connection, which
/// the camera stream and the operator console share: connections are
/// accepted on a thread of their own, each is served on a thread of its
/// own, and the threads of finished connections are joined as new ones come.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "terraclean/link/file_descriptor.hpp"

namespace terraclean::link {

/// One accepted connection, as a server's handlers see it.
struct Connection {
  FileDescriptor socket;
  std::string peer;  ///< The client's address, "host:port".
};

class ConnectionServer {
 public:
  /// Serves one connection, on that connection's thread. The socket is
  /// closed when the thread is next joined (by the accepting thread, within
  /// its 100 ms poll, or by stop()), so a handler that is done should shut
  /// its side down.
  using Serve = std::function<void(const Connection&)>;
  /// Decides, on the accepting thread, whether a new connection is served,
  /// given how many are open; one it refuses it may answer first, and it is
  /// then closed. Empty: every connection is served.
  using Admit = std::function<bool(const Connection&, std::size_t open)>;

  /// Starts accepting on `listener` (a listening socket, see listen_tcp).
  /// `what` names the server in errors; `on_accept_thread`, when given,
  /// runs first on the accepting thread (threads started from there inherit
  /// what it sets, such as a lower priority).
  ConnectionServer(FileDescriptor listener, std::string what, Serve serve, Admit admit = nullptr,
                   const std::function<void()>& on_accept_thread = nullptr);
  /// stop().
  ~ConnectionServer();
  ConnectionServer(const ConnectionServer&) = delete;
  ConnectionServer& operator=(const ConnectionServer&) = delete;

  /// Stops accepting, shuts every open connection down (which ends a send
  /// blocked on a client that stopped reading) and joins every thread. A
  /// handler waiting on something else must be woken by its owner first.
  /// Safe to call again.
  void stop();

  /// The bound port.
  std::uint16_t port() const { return port_; }
  /// Connections being served now.
  std::size_t open() const;

 private:
  struct Served;
  void accept_loop(const std::function<void()>& on_accept_thread);
  /// Joins the threads of finished connections. Needs mutex_.
  void join_finished();

  FileDescriptor listener_;
  std::string what_;
  Serve serve_;
  Admit admit_;
  std::uint16_t port_ = 0;

  mutable std::mutex mutex_;  // guards everything below
  bool stopping_ = false;
  std::vector<std::shared_ptr<Served>> served_;
  std::thread acceptor_;
};

}  // namespace terraclean::link
