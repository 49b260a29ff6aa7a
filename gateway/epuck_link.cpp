#include "gateway/epuck_link.h"

#include <arpa/inet.h>
#include <linux/sockios.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <utility>

#include "common/util/config_error.h"

namespace mact::gateway {
namespace {

std::string error_text(const std::string& what, int error) {
  return what + ": " + std::strerror(error);
}

/// Milliseconds left until `deadline`, >= 0, for poll().
int millis_until(std::chrono::steady_clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now());
  return static_cast<int>(std::clamp<std::int64_t>(left.count(), 0, 1'000'000));
}

}  // namespace

void EpuckLinkConfig::validate(const std::string& context) const {
  common::require_positive(context, "reconnect_interval", reconnect_interval);
  common::require_positive(context, "connect_timeout", connect_timeout);
  common::require(max_queued_packets >= 0 && max_queued_packets <= 1000, context,
                  "max_queued_packets", max_queued_packets, "in [0, 1000]");
  common::require_in_range(context, "stall_timeout", stall_timeout, 0.0, 3600.0);
  common::require(send_buffer_bytes >= 0 && send_buffer_bytes <= (16 << 20), context,
                  "send_buffer_bytes", send_buffer_bytes, "in [0, 16 MiB]");
}

EpuckLink::EpuckLink(std::string host, int port, const EpuckLinkConfig& config)
    : host_(std::move(host)), port_(port), config_(config) {
  config_.validate("epuck_link");
  in_addr address{};
  if (::inet_pton(AF_INET, host_.c_str(), &address) != 1) {
    throw common::ConfigError("epuck_link.host = '" + host_ +
                              "': must be a numeric IPv4 address (no DNS in the control loop)");
  }
  address_ = address.s_addr;
  common::require(port >= 1 && port <= 65535, "epuck_link", "port", port, "in [1, 65535]");
}

EpuckLink::~EpuckLink() { close_socket(); }

EpuckLink::EpuckLink(EpuckLink&& other) noexcept
    : host_(std::move(other.host_)),
      port_(other.port_),
      config_(other.config_),
      address_(other.address_),
      fd_(std::exchange(other.fd_, -1)),
      state_(std::exchange(other.state_, State::kDisconnected)),
      next_attempt_(other.next_attempt_),
      connect_deadline_(other.connect_deadline_),
      last_now_(other.last_now_),
      queued_(other.queued_),
      have_queued_(std::exchange(other.have_queued_, false)),
      sending_(other.sending_),
      offset_(std::exchange(other.offset_, 0)),
      packets_sent_(other.packets_sent_),
      connects_(other.connects_),
      connect_attempts_(other.connect_attempts_),
      disconnects_(other.disconnects_),
      commands_replaced_(other.commands_replaced_),
      partial_writes_(other.partial_writes_),
      last_error_(std::move(other.last_error_)) {}

EpuckLink& EpuckLink::operator=(EpuckLink&& other) noexcept {
  if (this != &other) {
    close_socket();
    host_ = std::move(other.host_);
    port_ = other.port_;
    config_ = other.config_;
    address_ = other.address_;
    fd_ = std::exchange(other.fd_, -1);
    state_ = std::exchange(other.state_, State::kDisconnected);
    next_attempt_ = other.next_attempt_;
    connect_deadline_ = other.connect_deadline_;
    last_now_ = other.last_now_;
    queued_ = other.queued_;
    have_queued_ = std::exchange(other.have_queued_, false);
    sending_ = other.sending_;
    offset_ = std::exchange(other.offset_, 0);
    packets_sent_ = other.packets_sent_;
    connects_ = other.connects_;
    connect_attempts_ = other.connect_attempts_;
    disconnects_ = other.disconnects_;
    commands_replaced_ = other.commands_replaced_;
    partial_writes_ = other.partial_writes_;
    last_error_ = std::move(other.last_error_);
  }
  return *this;
}

std::string EpuckLink::endpoint() const { return host_ + ":" + std::to_string(port_); }

int EpuckLink::kernel_queued_bytes() const {
  if (state_ != State::kConnected) return 0;
  int bytes = 0;
  if (::ioctl(fd_, SIOCOUTQ, &bytes) != 0) return 0;
  return bytes;
}

void EpuckLink::queue(const EpuckPacket& packet) {
  if (have_queued_) ++commands_replaced_;
  queued_ = packet;
  have_queued_ = true;
}

void EpuckLink::send(const EpuckPacket& packet, double now) {
  last_now_ = now;
  queue(packet);
  if (state_ == State::kDisconnected && !(now < next_attempt_)) start_connect(now);
  if (state_ == State::kConnecting) poll_connect(now);
  if (state_ == State::kConnected && peer_alive(now)) flush(now, true);
}

bool EpuckLink::send_blocking(const EpuckPacket& packet, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  queue(packet);
  // A connection found dead on the way gets one fresh one.
  for (int connection = 0; connection < 2; ++connection) {
    if (state_ == State::kDisconnected) start_connect(last_now_);
    while (state_ == State::kConnecting) {
      pollfd p{fd_, POLLOUT, 0};
      const int ready = ::poll(&p, 1, millis_until(deadline));
      if (ready > 0) {
        finish_connect(last_now_);
      } else if (ready == 0) {
        // Out of time: give the pending connect up, due again at the next send().
        fail(-std::numeric_limits<double>::infinity(), "connect", ETIMEDOUT);
        return false;
      } else if (errno != EINTR) {
        fail(last_now_, "poll", errno);
        return false;
      }
    }
    if (state_ != State::kConnected) return false;  // refused, unreachable
    if (!peer_alive(last_now_)) continue;
    for (;;) {
      flush(last_now_, false);
      if (state_ != State::kConnected) break;
      if (idle()) return true;
      pollfd p{fd_, POLLOUT, 0};
      const int ready = ::poll(&p, 1, millis_until(deadline));
      if (ready == 0) return false;  // the rest waits for the next send()
      if (ready < 0 && errno != EINTR) return false;
    }
  }
  return false;
}

void EpuckLink::start_connect(double now) {
  ++connect_attempts_;
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    fail(now, "socket", errno);
    return;
  }
  const int one = 1;
  ::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  if (config_.send_buffer_bytes > 0) {
    ::setsockopt(fd_, SOL_SOCKET, SO_SNDBUF, &config_.send_buffer_bytes,
                 sizeof config_.send_buffer_bytes);
  }
  if (config_.stall_timeout > 0.0) {
    const auto millis = static_cast<unsigned>(std::lround(config_.stall_timeout * 1000.0));
    ::setsockopt(fd_, IPPROTO_TCP, TCP_USER_TIMEOUT, &millis, sizeof millis);
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port_));
  address.sin_addr.s_addr = address_;
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0) {
    state_ = State::kConnected;
    ++connects_;
    return;
  }
  if (errno != EINPROGRESS) {
    fail(now, "connect", errno);
    return;
  }
  state_ = State::kConnecting;
  connect_deadline_ = now + config_.connect_timeout;
}

void EpuckLink::finish_connect(double now) {
  int error = 0;
  socklen_t size = sizeof error;
  if (::getsockopt(fd_, SOL_SOCKET, SO_ERROR, &error, &size) != 0) error = errno;
  if (error != 0) {
    fail(now, "connect", error);
    return;
  }
  state_ = State::kConnected;
  ++connects_;
}

void EpuckLink::poll_connect(double now) {
  pollfd p{fd_, POLLOUT, 0};
  const int ready = ::poll(&p, 1, 0);
  if (ready > 0) {
    finish_connect(now);
  } else if (ready == 0 && !(now < connect_deadline_)) {
    fail(now, "connect", ETIMEDOUT);
  }
}

bool EpuckLink::peer_alive(double now) {
  // The robot sends nothing unless asked (request bits 0); whatever comes is
  // read and dropped, a bounded amount per call. 0 bytes: the peer closed.
  std::array<std::uint8_t, 256> scratch{};
  for (int reads = 0; reads < 16; ++reads) {
    const ssize_t n = ::recv(fd_, scratch.data(), scratch.size(), MSG_DONTWAIT);
    if (n > 0) continue;
    if (n == 0) {
      fail(now, "recv", ECONNRESET);
      last_error_ = "the robot closed the connection";
      return false;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
    if (errno == EINTR) continue;
    fail(now, "recv", errno);
    return false;
  }
  return true;
}

void EpuckLink::flush(double now, bool gated) {
  const int gate = config_.max_queued_packets * static_cast<int>(kPacketSize);
  for (;;) {
    const bool partial = offset_ > 0;
    if (!partial) {
      if (!have_queued_) return;
      if (gated && gate > 0 && kernel_queued_bytes() >= gate) return;
    }
    const EpuckPacket& source = partial ? sending_ : queued_;
    const ssize_t n = ::send(fd_, source.data() + offset_, kPacketSize - offset_,
                             MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      if (!partial) {
        sending_ = queued_;
        have_queued_ = false;
      }
      offset_ += static_cast<std::size_t>(n);
      if (offset_ == kPacketSize) {
        offset_ = 0;
        ++packets_sent_;
        continue;
      }
      ++partial_writes_;
      return;  // the socket is full
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    fail(now, "send", n < 0 ? errno : EPIPE);
    return;
  }
}

void EpuckLink::fail(double now, const std::string& what, int error) {
  if (state_ == State::kConnected) ++disconnects_;
  close_socket();
  last_error_ = error_text(what, error);
  next_attempt_ = now + config_.reconnect_interval;
}

void EpuckLink::close_socket() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  state_ = State::kDisconnected;
  // A new connection is a new stream: a partly written packet is abandoned,
  // and sent whole on the next connection unless a newer command waits.
  if (offset_ > 0 && !have_queued_) {
    queued_ = sending_;
    have_queued_ = true;
  }
  offset_ = 0;
}

}  // namespace mact::gateway
