// A TCP server's accept loop and its connection threads.

#include "terraclean/link/connection_server.hpp"

#include <sys/socket.h>

#include <utility>

#include "terraclean/link/link.hpp"
#include "terraclean/link/tcp_listener.hpp"

namespace terraclean::link {

namespace {

/// How often the accept loop looks at the stop flag [ms].
constexpr int kPollMs = 100;

}  // namespace

struct ConnectionServer::Served {
  Connection connection;
  std::thread thread;
  bool finished = false;  ///< Guarded by the server's mutex.
};

ConnectionServer::ConnectionServer(FileDescriptor listener, std::string what, Serve serve, Admit admit,
                                   const std::function<void()>& on_accept_thread)
    : listener_(std::move(listener)), what_(std::move(what)), serve_(std::move(serve)), admit_(std::move(admit)) {
  port_ = bound_port(listener_);
  acceptor_ = std::thread([this, on_accept_thread] { accept_loop(on_accept_thread); });
}

ConnectionServer::~ConnectionServer() { stop(); }

void ConnectionServer::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  if (acceptor_.joinable()) {
    acceptor_.join();  // after this no connection is added
  }
  std::vector<std::shared_ptr<Served>> served;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    served.swap(served_);
    for (const auto& each : served) {
      ::shutdown(each->connection.socket.get(), SHUT_RDWR);
    }
  }
  for (const auto& each : served) {
    if (each->thread.joinable()) {
      each->thread.join();
    }
  }
}

std::size_t ConnectionServer::open() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t count = 0;
  for (const auto& each : served_) {
    count += each->finished ? 0 : 1;
  }
  return count;
}

void ConnectionServer::join_finished() {
  for (auto it = served_.begin(); it != served_.end();) {
    if ((*it)->finished) {
      (*it)->thread.join();
      it = served_.erase(it);
    } else {
      ++it;
    }
  }
}

void ConnectionServer::accept_loop(const std::function<void()>& on_accept_thread) {
  if (on_accept_thread) {
    on_accept_thread();
  }
  for (;;) {
    std::size_t open = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_) {
        return;
      }
      join_finished();
      open = served_.size();
    }
    bool readable = false;
    try {
      readable = wait_ready(listener_.get(), kPollMs, false, what_.c_str());
    } catch (const LinkError&) {
      return;
    }
    if (!readable) {
      continue;
    }
    auto served = std::make_shared<Served>();
    served->connection.socket = accept_client(listener_, &served->connection.peer);
    if (!served->connection.socket.valid()) {
      continue;  // the client gave up already, or a transient error
    }
    if (admit_ && !admit_(served->connection, open)) {
      continue;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) {
      return;
    }
    served_.push_back(served);
    served->thread = std::thread([this, served] {
      serve_(served->connection);
      std::lock_guard<std::mutex> done(mutex_);
      served->finished = true;
    });
  }
}

}  // namespace terraclean::link
