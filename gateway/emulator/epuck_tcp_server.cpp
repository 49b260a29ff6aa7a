#include "gateway/emulator/epuck_tcp_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>
#include <utility>

#include "common/util/config_error.h"

namespace mact::gateway {

bool EpuckPacketStream::feed(std::span<const std::uint8_t> bytes, std::vector<EpuckCommand>& commands) {
  while (!bytes.empty()) {
    const std::size_t take = std::min(kPacketSize - size_, bytes.size());
    std::copy_n(bytes.begin(), take, partial_.begin() + static_cast<std::ptrdiff_t>(size_));
    size_ += take;
    bytes = bytes.subspan(take);
    if (size_ < kPacketSize) break;
    size_ = 0;
    const std::optional<EpuckCommand> command = decode(std::span<const std::uint8_t, kPacketSize>(partial_));
    if (!command) return false;
    commands.push_back(*command);
  }
  return true;
}

EpuckTcpServer::EpuckTcpServer(int port) {
  const std::string where = "tcp port " + std::to_string(port);
  if (port < 0 || port > 65535) throw common::ConfigError(where + ": must be in [0, 65535]");
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw common::ConfigError(where + ": socket(): " + std::strerror(errno));
  // A restarted emulator may take its ports back while old connections are in TIME_WAIT.
  const int yes = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0 ||
      ::listen(listen_fd_, 4) != 0) {
    const std::string why = std::strerror(errno);
    release();
    throw common::ConfigError("127.0.0.1:" + std::to_string(port) + ": cannot listen: " + why);
  }
  socklen_t length = sizeof(address);
  if (::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length) != 0) {
    const std::string why = std::strerror(errno);
    release();
    throw common::ConfigError(where + ": getsockname(): " + why);
  }
  port_ = ntohs(address.sin_port);
}

EpuckTcpServer::~EpuckTcpServer() { release(); }

EpuckTcpServer::EpuckTcpServer(EpuckTcpServer&& other) noexcept
    : listen_fd_(std::exchange(other.listen_fd_, -1)),
      client_fd_(std::exchange(other.client_fd_, -1)),
      port_(other.port_),
      stream_(other.stream_),
      counters_(other.counters_) {}

EpuckTcpServer& EpuckTcpServer::operator=(EpuckTcpServer&& other) noexcept {
  if (this != &other) {
    release();
    listen_fd_ = std::exchange(other.listen_fd_, -1);
    client_fd_ = std::exchange(other.client_fd_, -1);
    port_ = other.port_;
    stream_ = other.stream_;
    counters_ = other.counters_;
  }
  return *this;
}

void EpuckTcpServer::release() noexcept {
  if (client_fd_ >= 0) ::close(client_fd_);
  if (listen_fd_ >= 0) ::close(listen_fd_);
  client_fd_ = listen_fd_ = -1;
}

void EpuckTcpServer::close_client() {
  if (client_fd_ >= 0) ::close(client_fd_);
  client_fd_ = -1;
  stream_.clear();
}

EpuckLinkEvents EpuckTcpServer::service() {
  EpuckLinkEvents events;
  if (listen_fd_ < 0) return events;
  pollfd fds[2] = {{listen_fd_, POLLIN, 0}, {client_fd_, POLLIN, 0}};  // fd -1: ignored by poll
  if (::poll(fds, 2, 0) <= 0) return events;  // nothing, or EINTR: next step

  if ((fds[0].revents & POLLIN) != 0) {
    for (;;) {
      const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) break;  // EAGAIN: none left (other errors: the client already gave up)
      if (client_fd_ >= 0) {
        close_client();
        ++counters_.replaced;
      }
      client_fd_ = fd;
      ++counters_.connections;
      events.connected = true;
    }
  }

  // A client accepted just now may have sent already; its fd was not polled.
  if (client_fd_ >= 0 && (events.connected || fds[1].revents != 0)) {
    commands_.clear();
    std::size_t total = 0;
    auto lose_link = [&] {
      close_client();
      ++counters_.links_lost;
      events.link_lost = true;
    };
    while (client_fd_ >= 0 && total < kMaxBytesPerService) {
      const ssize_t got = ::recv(client_fd_, buffer_.data(), buffer_.size(), 0);
      if (got > 0) {
        total += static_cast<std::size_t>(got);
        if (!stream_.feed(std::span<const std::uint8_t>(buffer_.data(), static_cast<std::size_t>(got)), commands_)) {
          ++counters_.bad_headers;
          events.bad_header = true;
          lose_link();
        }
        continue;
      }
      if (got == 0) {
        lose_link();  // orderly close (also what a killed client's kernel sends)
      } else if (errno == EINTR) {
        continue;
      } else if (errno != EAGAIN && errno != EWOULDBLOCK) {
        lose_link();  // ECONNRESET and the like
      }
      break;
    }
    if (!commands_.empty()) {
      events.newest = commands_.back();
      events.packets = static_cast<int>(commands_.size());
      counters_.packets += commands_.size();
    }
  }
  return events;
}

}  // namespace mact::gateway
