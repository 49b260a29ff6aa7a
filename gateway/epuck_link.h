#pragma once
/// One TCP client per real E-puck2 (its Wi-Fi "advanced sercom": the robot is
/// the server on port 1000, the gateway connects and streams 21-byte actuator
/// packets, gateway/epuck_protocol.h). Built for a control loop that drives
/// ten robots at 31 Hz of which any may be off or out of range:
///
///   - send() never blocks: a non-blocking connect (EINPROGRESS, then a
///     zero-timeout poll and SO_ERROR), non-blocking writes with
///     MSG_NOSIGNAL (a closed peer is EPIPE, not SIGPIPE), TCP_NODELAY;
///   - only the newest command waits in user space; a packet already partly
///     written is finished first so the stream stays framed in 21-byte
///     packets; a newer command replaces an older one not yet started (a
///     packet cut off by a lost connection is sent whole on the next one,
///     unless a newer command waits);
///   - the kernel may hold at most max_queued_packets unacknowledged
///     packets (SIOCOUTQ): over a congested Wi-Fi link newer commands wait
///     in user space (and replace each other) instead of queueing behind
///     seconds of stale ones;
///   - a peer that closes (read 0, EPIPE, ECONNRESET) or stops acknowledging
///     for stall_timeout (TCP_USER_TIMEOUT) is disconnected; a new
///     connection is tried reconnect_interval later, a pending one is given
///     up after connect_timeout.
///
///   EpuckLink link("192.168.1.21", kEpuckTcpPort);
///   every control step:  link.send(encode(cmd), now);        // now: seconds, monotonic
///   at exit:             link.send_blocking(encode(EpuckCommand{}), 200ms);
///
/// Single-threaded: one thread calls everything. Movable, not copyable.

#include <chrono>
#include <cstdint>
#include <limits>
#include <string>

#include "gateway/epuck_protocol.h"

namespace mact::gateway {

struct EpuckLinkConfig {
  /// Seconds between a failed or lost connection and the next attempt, > 0.
  double reconnect_interval = 0.5;
  /// Seconds a non-blocking connect may stay pending, > 0.
  double connect_timeout = 1.0;
  /// Packets the kernel may hold written but unacknowledged before newer
  /// commands wait in user space; 8 is 0.26 s of commands at 31 Hz.
  /// 0: no limit (the socket buffer's). In [0, 1000].
  int max_queued_packets = 8;
  /// Seconds written data may stay unacknowledged before the connection is
  /// dropped and re-made (TCP_USER_TIMEOUT); 0: the kernel's default
  /// (retransmissions for ~15 minutes). >= 0.
  double stall_timeout = 2.0;
  /// SO_SNDBUF, bytes; 0: the system default. In [0, 16 MiB].
  int send_buffer_bytes = 0;

  /// Throws ConfigError naming `context`.field.
  void validate(const std::string& context) const;
};

class EpuckLink {
 public:
  /// `host`: a numeric IPv4 address (no DNS in the control loop); `port` in
  /// [1, 65535]. Throws ConfigError naming the bad value. Does not connect
  /// yet (the first send() does).
  EpuckLink(std::string host, int port, const EpuckLinkConfig& config = {});
  /// Closes the socket (send zeros first with send_blocking()).
  ~EpuckLink();
  EpuckLink(EpuckLink&& other) noexcept;
  EpuckLink& operator=(EpuckLink&& other) noexcept;
  EpuckLink(const EpuckLink&) = delete;
  EpuckLink& operator=(const EpuckLink&) = delete;

  /// Non-blocking: makes `packet` the newest command and sends as much as
  /// the socket takes; a packet already partly written is finished first,
  /// older unsent commands are replaced by the newest. (Re)connects when
  /// due. `now`: seconds, monotonic, the clock of every send() call.
  void send(const EpuckPacket& packet, double now);
  /// Blocking up to `timeout`: connects if needed (at once, whatever
  /// reconnect_interval says; a connection found closed by the robot gets
  /// one fresh one) and writes `packet` completely, after any partly written
  /// one. True when it was written. Used to send zeros at exit.
  bool send_blocking(const EpuckPacket& packet, std::chrono::milliseconds timeout);

  bool connected() const { return state_ == State::kConnected; }
  /// Complete packets written to the socket.
  std::uint64_t packets_sent() const { return packets_sent_; }
  /// Successful connections (1 + reconnects).
  std::uint64_t connects() const { return connects_; }
  /// Connections started (successful or not).
  std::uint64_t connect_attempts() const { return connect_attempts_; }
  /// Established connections that were lost.
  std::uint64_t disconnects() const { return disconnects_; }
  /// Commands replaced by a newer one before a byte of them was written.
  std::uint64_t commands_replaced() const { return commands_replaced_; }
  /// Writes the socket took only part of (the rest followed later).
  std::uint64_t partial_writes() const { return partial_writes_; }
  /// A command waits, or a packet is partly written.
  bool pending() const { return !idle(); }
  /// Bytes the kernel holds written but unacknowledged (SIOCOUTQ); 0 when
  /// not connected.
  int kernel_queued_bytes() const;
  /// The newest connection or socket error, e.g. "connect: Connection
  /// refused"; "" before any.
  const std::string& last_error() const { return last_error_; }
  /// "host:port".
  std::string endpoint() const;

 private:
  enum class State { kDisconnected, kConnecting, kConnected };

  void queue(const EpuckPacket& packet);
  void start_connect(double now);
  void finish_connect(double now);  // the pending connect became writable
  void poll_connect(double now);
  bool peer_alive(double now);
  /// Writes what the socket takes; `gated`: respect max_queued_packets.
  void flush(double now, bool gated);
  bool idle() const { return !have_queued_ && offset_ == 0; }
  void fail(double now, const std::string& what, int error);
  void close_socket();

  std::string host_;
  int port_ = 0;
  EpuckLinkConfig config_;
  std::uint32_t address_ = 0;  // network byte order

  int fd_ = -1;
  State state_ = State::kDisconnected;
  // Times on the send() clock; -infinity: before any send().
  double next_attempt_ = -std::numeric_limits<double>::infinity();  // due at once
  double connect_deadline_ = 0.0;
  double last_now_ = -std::numeric_limits<double>::infinity();  // newest `now` seen

  EpuckPacket queued_{};     // the newest command, not yet started
  bool have_queued_ = false;
  EpuckPacket sending_{};    // the packet being written when offset_ > 0
  std::size_t offset_ = 0;   // bytes of sending_ written, in [0, kPacketSize)

  std::uint64_t packets_sent_ = 0;
  std::uint64_t connects_ = 0;
  std::uint64_t connect_attempts_ = 0;
  std::uint64_t disconnects_ = 0;
  std::uint64_t commands_replaced_ = 0;
  std::uint64_t partial_writes_ = 0;
  std::string last_error_;
};

}  // namespace mact::gateway
