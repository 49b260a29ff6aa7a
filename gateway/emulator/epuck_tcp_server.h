#pragma once
/// The Wi-Fi side of one emulated E-puck2: a TCP server on 127.0.0.1 that
/// takes a stream of 21-byte actuator packets (gateway/epuck_protocol.h), as
/// the robot's firmware does on its port 1000. Non-blocking throughout: one
/// service() call polls the listening and the client socket once, accepts,
/// reads what has arrived (bounded) and returns; it never waits.
///
///   EpuckTcpServer server(41001);          // 0: any free port, see port()
///   every physics step:
///     const EpuckLinkEvents events = server.service();
///     if (events.newest) apply(events.newest->left_steps, events.newest->right_steps);
///     if (events.link_lost) ...             // the robot keeps its speed (no watchdog)
///
/// One client at a time: a new connection replaces the current one (the old
/// socket is closed; that is not a link loss, the link goes on with the new
/// client). A packet whose first byte is not 0x80 is counted and the
/// connection closed (a link loss). Request bits (sensor or image replies)
/// are ignored: nothing is ever sent back. Settings (bit 2, positions instead
/// of speeds) are ignored: the steps are always speeds.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "gateway/epuck_protocol.h"

namespace mact::gateway {

/// Reassembles actuator packets from a byte stream split anywhere.
class EpuckPacketStream {
 public:
  /// Appends `bytes`; each packet completed is decoded and appended to
  /// `commands`, in order. Returns false at the first packet with a bad header
  /// byte (that packet and every byte after it are discarded, the stream is
  /// cleared): the caller closes the connection.
  bool feed(std::span<const std::uint8_t> bytes, std::vector<EpuckCommand>& commands);
  /// Forgets a partial packet (a new connection).
  void clear() { size_ = 0; }
  /// Bytes of the packet being assembled, in [0, kPacketSize).
  std::size_t pending() const { return size_; }

 private:
  EpuckPacket partial_{};
  std::size_t size_ = 0;
};

/// What one EpuckTcpServer::service() call saw.
struct EpuckLinkEvents {
  /// The last complete packet received, if any.
  std::optional<EpuckCommand> newest;
  /// Complete packets received.
  int packets = 0;
  /// A client connected (possibly replacing the previous one).
  bool connected = false;
  /// The client went away: closed, reset, or cut off after a bad header.
  bool link_lost = false;
  /// A packet with a bad header byte arrived (the connection was closed).
  bool bad_header = false;
};

struct EpuckServerCounters {
  std::uint64_t connections = 0;   ///< clients accepted
  std::uint64_t replaced = 0;      ///< clients closed because a new one connected
  std::uint64_t links_lost = 0;    ///< clients that went away (incl. bad headers)
  std::uint64_t bad_headers = 0;   ///< packets refused for their first byte
  std::uint64_t packets = 0;       ///< complete, valid packets
};

class EpuckTcpServer {
 public:
  /// Bytes read from the client per service() call at most (then the rest
  /// waits for the next call, so a flooding client cannot stall the loop).
  static constexpr std::size_t kMaxBytesPerService = 64 * 1024;

  /// Listens on 127.0.0.1:`port`, port in [0, 65535] (0: a free port chosen
  /// by the system, see port()). Throws ConfigError naming the port when it
  /// cannot listen (in use, not permitted).
  explicit EpuckTcpServer(int port);
  ~EpuckTcpServer();
  EpuckTcpServer(EpuckTcpServer&& other) noexcept;
  EpuckTcpServer& operator=(EpuckTcpServer&& other) noexcept;
  EpuckTcpServer(const EpuckTcpServer&) = delete;
  EpuckTcpServer& operator=(const EpuckTcpServer&) = delete;

  /// The port listened on.
  int port() const { return port_; }
  /// A client is connected now.
  bool connected() const { return client_fd_ >= 0; }
  /// Non-blocking: accepts waiting connections (the newest stays), reads and
  /// decodes what the client sent, notices a closed or reset link.
  EpuckLinkEvents service();
  const EpuckServerCounters& counters() const { return counters_; }

 private:
  void close_client();
  void release() noexcept;

  int listen_fd_ = -1;
  int client_fd_ = -1;
  int port_ = 0;
  EpuckPacketStream stream_;
  std::vector<EpuckCommand> commands_;
  std::array<std::uint8_t, 4096> buffer_{};
  EpuckServerCounters counters_;
};

}  // namespace mact::gateway
