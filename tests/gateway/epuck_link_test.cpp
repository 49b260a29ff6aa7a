#include "gateway/epuck_link.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "common/util/config_error.h"

namespace mact::gateway {
namespace {

using Bytes = std::vector<std::uint8_t>;
using namespace std::chrono_literals;

/// Poll timeouts below only keep a broken test from hanging; nothing asserts a duration.
constexpr int kGuardMillis = 5000;

/// A TCP socket on 127.0.0.1, port chosen by the system.
int bound_socket(int receive_buffer = 0) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) ADD_FAILURE() << "socket: " << errno;
  const int one = 1;
  ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (receive_buffer > 0) {
    ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &receive_buffer, sizeof receive_buffer);
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = 0;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    ADD_FAILURE() << "bind: " << errno;
  }
  return fd;
}

int port_of(int fd) {
  sockaddr_in address{};
  socklen_t size = sizeof address;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size);
  return ntohs(address.sin_port);
}

/// The robot's side: a listening socket, one accepted client at a time.
class LoopbackServer {
 public:
  explicit LoopbackServer(int receive_buffer = 0, int backlog = 4)
      : listen_fd_(bound_socket(receive_buffer)) {
    if (::listen(listen_fd_, backlog) != 0) ADD_FAILURE() << "listen: " << errno;
    port_ = port_of(listen_fd_);
  }
  ~LoopbackServer() {
    close_client();
    ::close(listen_fd_);
  }
  int port() const { return port_; }

  bool accept_client() {
    close_client();
    pollfd p{listen_fd_, POLLIN, 0};
    if (::poll(&p, 1, kGuardMillis) != 1) return false;
    client_fd_ = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    return client_fd_ >= 0;
  }
  void close_client() {
    if (client_fd_ >= 0) ::close(client_fd_);
    client_fd_ = -1;
  }
  /// Exactly `count` bytes (fewer only if the client closes or the guard expires).
  Bytes read_exactly(std::size_t count) {
    Bytes bytes;
    std::uint8_t buffer[4096];
    while (bytes.size() < count) {
      pollfd p{client_fd_, POLLIN, 0};
      if (::poll(&p, 1, kGuardMillis) != 1) break;
      const ssize_t n = ::recv(client_fd_, buffer, std::min(sizeof buffer, count - bytes.size()), 0);
      if (n <= 0) break;
      bytes.insert(bytes.end(), buffer, buffer + n);
    }
    return bytes;
  }
  /// Whatever has arrived, without waiting.
  Bytes read_available() {
    Bytes bytes;
    std::uint8_t buffer[4096];
    for (;;) {
      const ssize_t n = ::recv(client_fd_, buffer, sizeof buffer, MSG_DONTWAIT);
      if (n <= 0) break;
      bytes.insert(bytes.end(), buffer, buffer + n);
    }
    return bytes;
  }

 private:
  int listen_fd_ = -1;
  int client_fd_ = -1;
  int port_ = 0;
};

/// Packet number `k`: the sequence number rides in the wheel steps.
EpuckPacket numbered(int k) {
  EpuckCommand cmd;
  cmd.left_steps = static_cast<std::int16_t>(k % 30000);
  cmd.right_steps = static_cast<std::int16_t>(-(k % 1000));
  cmd.leds = static_cast<std::uint8_t>(k & 0x3F);
  return encode(cmd);
}

void append(Bytes& bytes, const EpuckPacket& packet) {
  bytes.insert(bytes.end(), packet.begin(), packet.end());
}

/// Splits a byte stream into packets; fails unless it is whole, valid packets.
std::vector<EpuckCommand> packets_of(const Bytes& bytes) {
  EXPECT_EQ(bytes.size() % kPacketSize, 0u) << bytes.size() << " bytes: not whole packets";
  std::vector<EpuckCommand> commands;
  for (std::size_t at = 0; at + kPacketSize <= bytes.size(); at += kPacketSize) {
    EpuckPacket packet;
    std::copy(bytes.begin() + static_cast<std::ptrdiff_t>(at),
              bytes.begin() + static_cast<std::ptrdiff_t>(at + kPacketSize), packet.begin());
    const std::optional<EpuckCommand> command = decode(packet);
    EXPECT_TRUE(command) << "bad header at byte " << at << ": framing lost";
    if (command) commands.push_back(*command);
  }
  return commands;
}

/// Lets real time pass for the kernel (loopback handshakes, FIN), 1 ms.
void breathe() { ::poll(nullptr, 0, 1); }

/// A link whose every stream can be checked packet for packet: no kernel
/// queue gate (loopback's delayed ACKs would make it drop commands).
EpuckLinkConfig ungated() {
  EpuckLinkConfig config;
  config.max_queued_packets = 0;
  return config;
}

/// Calls send(`packet`) until it was written, at most 2000 calls.
bool send_until_written(EpuckLink& link, const EpuckPacket& packet, double& now) {
  const std::uint64_t before = link.packets_sent();
  for (int call = 0; call < 2000; ++call) {
    link.send(packet, now);
    if (link.packets_sent() > before) return true;
    now += 0.01;
    breathe();
  }
  return false;
}

TEST(EpuckLinkTest, ConfigAndAddressAreValidated) {
  EXPECT_THROW(EpuckLink("localhost", 1000), common::ConfigError) << "no DNS";
  EXPECT_THROW(EpuckLink("256.1.1.1", 1000), common::ConfigError);
  EXPECT_THROW(EpuckLink("127.0.0.1", 0), common::ConfigError);
  EXPECT_THROW(EpuckLink("127.0.0.1", 65536), common::ConfigError);
  EpuckLinkConfig config;
  config.reconnect_interval = 0.0;
  EXPECT_THROW(EpuckLink("127.0.0.1", 1000, config), common::ConfigError);
  config = {};
  config.max_queued_packets = -1;
  try {
    config.validate("gw.yaml:link");
    FAIL();
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("gw.yaml:link.max_queued_packets"), std::string::npos);
  }
  const EpuckLink link("192.168.1.21", kEpuckTcpPort);
  EXPECT_EQ(link.endpoint(), "192.168.1.21:1000");
  EXPECT_FALSE(link.connected()) << "no connection before the first send()";
  EXPECT_EQ(link.connect_attempts(), 0u);
}

TEST(EpuckLinkTest, ServerReceivesTheGoldenBytesInOrder) {
  LoopbackServer server;
  EpuckLink link("127.0.0.1", server.port(), ungated());
  double now = 100.0;
  EpuckCommand first;
  first.left_steps = 500;
  first.right_steps = -300;
  first.leds = 0x21;
  first.rgb = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 100};
  first.sound = 2;
  // The golden bytes of tests/gateway/epuck_protocol_test.cpp.
  const Bytes golden = {0x80, 0x00, 0x00, 0xF4, 0x01, 0xD4, 0xFE, 0x21, 1, 2, 3,
                        4,    5,    6,    7,    8,    9,    10,   11,   100, 2};
  ASSERT_TRUE(send_until_written(link, encode(first), now));
  EXPECT_TRUE(link.connected());
  EXPECT_EQ(link.connects(), 1u);
  ASSERT_TRUE(server.accept_client());
  EXPECT_EQ(server.read_exactly(kPacketSize), golden);

  Bytes expected;
  for (int k = 1; k <= 50; ++k) {
    link.send(numbered(k), now += 0.032);
    EXPECT_EQ(link.packets_sent(), 1u + static_cast<unsigned>(k)) << "an empty socket takes it all";
    append(expected, numbered(k));
  }
  EXPECT_EQ(server.read_exactly(expected.size()), expected);
  EXPECT_EQ(link.commands_replaced(), 0u);
  EXPECT_EQ(link.connects(), 1u);
  EXPECT_EQ(link.disconnects(), 0u);
}

TEST(EpuckLinkTest, NoServerListeningReturnsAtOnceAndRetriesOnSchedule) {
  // A bound socket that does not listen: connections to it are refused.
  const int holder = bound_socket();
  EpuckLinkConfig config;
  config.reconnect_interval = 0.5;
  EpuckLink link("127.0.0.1", port_of(holder), config);
  double now = 0.0;
  // 2 s of a 100 Hz loop: attempts at about 0, 0.5, 1.0, 1.5 (a refusal may
  // surface one call after the attempt).
  for (int call = 0; call < 200; ++call, now += 0.01) {
    link.send(numbered(call), now);
    EXPECT_FALSE(link.connected());
  }
  EXPECT_GE(link.connect_attempts(), 3u);
  EXPECT_LE(link.connect_attempts(), 5u);
  EXPECT_EQ(link.connects(), 0u);
  EXPECT_EQ(link.packets_sent(), 0u);
  EXPECT_NE(link.last_error().find("refused"), std::string::npos) << link.last_error();
  EXPECT_EQ(link.commands_replaced(), 199u) << "only the newest command waits";
  EXPECT_FALSE(link.send_blocking(numbered(0), 200ms));
  ::close(holder);
}

TEST(EpuckLinkTest, APendingConnectIsGivenUpAfterTheTimeout) {
  // Backlog 0 and nobody accepting: the first client fills the accept queue,
  // the kernel drops the link's SYN and its connect stays pending.
  LoopbackServer server(0, 0);
  const int filler = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(server.port()));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::connect(filler, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);

  EpuckLinkConfig config;
  config.connect_timeout = 1.0;
  config.reconnect_interval = 0.5;
  EpuckLink link("127.0.0.1", server.port(), config);
  double now = 0.0;
  // Times are the link's clock, advanced by the test: 0.2 s per call.
  link.send(numbered(0), now);
  if (link.connected()) GTEST_SKIP() << "this kernel accepted past a full backlog";
  EXPECT_EQ(link.connect_attempts(), 1u);
  link.send(numbered(1), now += 0.9);
  EXPECT_EQ(link.connect_attempts(), 1u) << "still pending at 0.9 s";
  EXPECT_TRUE(link.last_error().empty()) << link.last_error();
  link.send(numbered(2), now += 0.2);  // 1.1 s: given up
  EXPECT_NE(link.last_error().find("timed out"), std::string::npos) << link.last_error();
  link.send(numbered(3), now += 0.4);  // 1.5 s: not yet due again
  EXPECT_EQ(link.connect_attempts(), 1u);
  link.send(numbered(4), now += 0.2);  // 1.7 s: the second attempt
  EXPECT_EQ(link.connect_attempts(), 2u);
  EXPECT_FALSE(link.connected());
  ::close(filler);
}

TEST(EpuckLinkTest, ReconnectsAfterTheServerClosesAndSendsTheNewestCommands) {
  LoopbackServer server;
  EpuckLinkConfig config = ungated();
  config.reconnect_interval = 0.5;
  EpuckLink link("127.0.0.1", server.port(), config);
  double now = 0.0;
  ASSERT_TRUE(send_until_written(link, numbered(0), now));
  ASSERT_TRUE(server.accept_client());
  for (int k = 1; k <= 5; ++k) link.send(numbered(k), now += 0.032);
  ASSERT_EQ(server.read_exactly(6 * kPacketSize).size(), 6 * kPacketSize);

  server.close_client();
  int k = 6;
  double lost_at = -1.0;
  for (int call = 0; call < 2000 && link.connects() < 2; ++call, ++k) {
    link.send(numbered(k), now += 0.032);
    if (lost_at < 0.0 && !link.connected()) lost_at = now;
    breathe();
  }
  ASSERT_EQ(link.connects(), 2u);
  EXPECT_EQ(link.disconnects(), 1u);
  ASSERT_GE(lost_at, 0.0);
  EXPECT_GE(now - lost_at, 0.5 - 1e-9) << "reconnect_interval respected (link clock)";
  const int first_new = k - 1;  // the command of the call that reconnected
  for (int j = 0; j < 10; ++j, ++k) link.send(numbered(k), now += 0.032);
  ASSERT_TRUE(server.accept_client());
  // The new stream: whole packets, the newest command at reconnection first,
  // then every later one; nothing from the dead connection's backlog.
  const std::size_t expected_packets = static_cast<std::size_t>(k - first_new);
  const std::vector<EpuckCommand> received =
      packets_of(server.read_exactly(expected_packets * kPacketSize));
  ASSERT_EQ(received.size(), expected_packets);
  for (std::size_t i = 0; i < received.size(); ++i) {
    EXPECT_EQ(received[i], *decode(numbered(first_new + static_cast<int>(i))));
  }
}

TEST(EpuckLinkTest, SendBlockingDeliversAZeroPacket) {
  LoopbackServer server;
  EpuckLink link("127.0.0.1", server.port());
  const EpuckPacket stop = encode(EpuckCommand{});
  ASSERT_TRUE(link.send_blocking(stop, 2000ms)) << link.last_error();
  EXPECT_TRUE(link.connected());
  EXPECT_EQ(link.packets_sent(), 1u);
  ASSERT_TRUE(server.accept_client());
  Bytes zero(kPacketSize, 0);
  zero[0] = 0x80;
  EXPECT_EQ(server.read_exactly(kPacketSize), zero);
  // Once more on the open connection.
  ASSERT_TRUE(link.send_blocking(stop, 2000ms));
  EXPECT_EQ(server.read_exactly(kPacketSize), zero);
  EXPECT_EQ(link.connects(), 1u);
}

TEST(EpuckLinkTest, SendBlockingReconnectsWhenTheRobotHasClosed) {
  LoopbackServer server;
  EpuckLink link("127.0.0.1", server.port(), ungated());
  double now = 0.0;
  ASSERT_TRUE(send_until_written(link, numbered(1), now));
  ASSERT_TRUE(server.accept_client());
  ASSERT_EQ(server.read_exactly(kPacketSize).size(), kPacketSize);
  server.close_client();
  for (int i = 0; i < 20; ++i) breathe();  // the FIN crosses loopback
  const EpuckPacket stop = encode(EpuckCommand{});
  ASSERT_TRUE(link.send_blocking(stop, 2000ms)) << link.last_error();
  EXPECT_EQ(link.connects(), 2u);
  EXPECT_EQ(link.disconnects(), 1u);
  ASSERT_TRUE(server.accept_client());
  const std::vector<EpuckCommand> received = packets_of(server.read_exactly(kPacketSize));
  ASSERT_EQ(received.size(), 1u);
  EXPECT_EQ(received[0], EpuckCommand{});
}

/// A robot that stops reading: a small receive buffer closes its window
/// within a few packets, a large send buffer lets the kernel queue thousands.
struct SlowServerResult {
  int max_queued = 0;  // kernel_queued_bytes() at most
  std::uint64_t written = 0;
};

SlowServerResult slow_server_case(const EpuckLinkConfig& base, int calls) {
  SlowServerResult result;
  LoopbackServer server(4096);
  EpuckLinkConfig config = base;
  config.send_buffer_bytes = 65536;
  config.stall_timeout = 0.0;  // the test must not depend on how fast it runs
  EpuckLink link("127.0.0.1", server.port(), config);
  double now = 0.0;
  EXPECT_TRUE(send_until_written(link, numbered(0), now));
  EXPECT_TRUE(server.accept_client());
  for (int k = 1; k <= calls; ++k) {
    link.send(numbered(k), now += 0.032);  // returns: the test would time out otherwise
    result.max_queued = std::max(result.max_queued, link.kernel_queued_bytes());
  }
  result.written = link.packets_sent();
  EXPECT_TRUE(link.connected());
  EXPECT_LT(link.packets_sent(), static_cast<std::uint64_t>(calls)) << "the socket filled up";
  EXPECT_GT(link.commands_replaced(), 0u);
  std::printf("max_queued_packets %d: %llu of %d packets written, %d bytes queued at most, "
              "%llu partial writes\n",
              config.max_queued_packets, static_cast<unsigned long long>(link.packets_sent()),
              calls, result.max_queued, static_cast<unsigned long long>(link.partial_writes()));

  // The robot reads again. One final command, sent until it is written;
  // then everything must arrive as whole packets, in increasing order, the
  // final one last.
  const int last = calls + 1;
  Bytes stream;
  bool final_written = false;
  for (int call = 0; call < 20000; ++call) {
    if (!final_written) {
      link.send(numbered(last), now += 0.032);
      final_written = !link.pending();
    }
    const Bytes chunk = server.read_available();
    stream.insert(stream.end(), chunk.begin(), chunk.end());
    if (final_written && stream.size() >= link.packets_sent() * kPacketSize) break;
    if (chunk.empty()) breathe();
  }
  EXPECT_TRUE(final_written);
  const std::vector<EpuckCommand> received = packets_of(stream);
  EXPECT_EQ(received.size(), link.packets_sent());
  if (received.empty()) return result;
  EXPECT_EQ(received.front(), *decode(numbered(0)));
  EXPECT_EQ(received.back(), *decode(numbered(last)));
  for (std::size_t i = 1; i < received.size(); ++i) {
    if (!(received[i].left_steps > received[i - 1].left_steps)) {
      ADD_FAILURE() << "order lost at packet " << i;
      break;
    }
  }
  EXPECT_EQ(link.connects(), 1u);
  return result;
}

TEST(EpuckLinkTest, ASlowServerDoesNotBlockAndGetsOnlyWholePackets) {
  const SlowServerResult r = slow_server_case(ungated(), 20000);
  // Without the gate the kernel holds thousands of stale commands.
  EXPECT_GT(r.max_queued, 1000 * static_cast<int>(kPacketSize));
}

TEST(EpuckLinkTest, TheKernelQueueGateKeepsCommandsFresh) {
  EpuckLinkConfig config;
  ASSERT_EQ(config.max_queued_packets, 8);
  const SlowServerResult r = slow_server_case(config, 2000);
  // Checked before each new packet: under the gate, plus the one written.
  EXPECT_LT(r.max_queued, 9 * static_cast<int>(kPacketSize));
  EXPECT_LT(r.written, 100u);
}

TEST(EpuckLinkTest, LinksMoveWithTheirConnection) {
  LoopbackServer server;
  std::vector<EpuckLink> links;
  links.emplace_back("127.0.0.1", server.port(), ungated());
  double now = 0.0;
  ASSERT_TRUE(send_until_written(links[0], numbered(1), now));
  ASSERT_TRUE(server.accept_client());
  for (int i = 0; i < 8; ++i) links.emplace_back("127.0.0.1", 9, ungated());  // reallocates
  links[0].send(numbered(2), now += 0.032);
  EXPECT_EQ(links[0].packets_sent(), 2u);
  const std::vector<EpuckCommand> received = packets_of(server.read_exactly(2 * kPacketSize));
  ASSERT_EQ(received.size(), 2u);
  EXPECT_EQ(received[1], *decode(numbered(2)));
}

}  // namespace
}  // namespace mact::gateway
