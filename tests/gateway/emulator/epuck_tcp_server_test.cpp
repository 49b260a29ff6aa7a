#include "gateway/emulator/epuck_tcp_server.h"

#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "common/util/config_error.h"
#include "tests/gateway/emulator/tcp_client.h"

namespace mact::gateway {
namespace {

using testing::TcpClient;

EpuckCommand command(std::int16_t left, std::int16_t right, std::uint8_t leds = 0) {
  EpuckCommand c;
  c.left_steps = left;
  c.right_steps = right;
  c.leds = leds;
  return c;
}

std::vector<std::uint8_t> stream_of(const std::vector<EpuckCommand>& commands) {
  std::vector<std::uint8_t> bytes;
  for (const EpuckCommand& c : commands) {
    const EpuckPacket p = encode(c);
    bytes.insert(bytes.end(), p.begin(), p.end());
  }
  return bytes;
}

// Services `server` until `done(events)` holds for the events of one call
// (bounded: loopback delivery takes microseconds, the bound is only a guard).
template <typename Done>
EpuckLinkEvents service_until(EpuckTcpServer& server, Done done) {
  EpuckLinkEvents events;
  for (int k = 0; k < 5000; ++k) {
    events = server.service();
    if (done(events)) return events;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ADD_FAILURE() << "no such events within 5 s";
  return events;
}

TEST(EpuckPacketStreamTest, StreamSplitAtOddBoundariesDecodesEveryPacketInOrder) {
  const std::vector<EpuckCommand> sent = {command(100, -100), command(-1100, 1100, 0x3F), command(0, 0),
                                          command(517, 518), command(-3, 7)};
  const std::vector<std::uint8_t> bytes = stream_of(sent);
  ASSERT_EQ(bytes.size(), 105u);
  for (const std::size_t chunk : {1u, 2u, 5u, 7u, 13u, 20u, 22u, 104u}) {
    EpuckPacketStream stream;
    std::vector<EpuckCommand> got;
    for (std::size_t at = 0; at < bytes.size(); at += chunk) {
      const std::size_t n = std::min(chunk, bytes.size() - at);
      ASSERT_TRUE(stream.feed(std::span<const std::uint8_t>(bytes.data() + at, n), got));
      EXPECT_EQ(got.size(), (at + n) / kPacketSize) << "chunk " << chunk;
      EXPECT_EQ(stream.pending(), (at + n) % kPacketSize) << "chunk " << chunk;
    }
    EXPECT_EQ(got, sent) << "chunk " << chunk;
  }
}

TEST(EpuckPacketStreamTest, BadHeaderStopsTheStreamAfterTheGoodPackets) {
  std::vector<std::uint8_t> bytes = stream_of({command(10, 20), command(30, 40), command(50, 60)});
  bytes[kPacketSize] = 0x81;  // second packet's header
  EpuckPacketStream stream;
  std::vector<EpuckCommand> got;
  EXPECT_FALSE(stream.feed(bytes, got));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], command(10, 20));
  EXPECT_EQ(stream.pending(), 0u);
}

TEST(EpuckTcpServerTest, PortZeroPicksAFreePortAndATakenPortIsAnError) {
  EpuckTcpServer server(0);
  EXPECT_GT(server.port(), 0);
  EXPECT_FALSE(server.connected());
  try {
    EpuckTcpServer clash(server.port());
    FAIL() << "a second server on port " << server.port();
  } catch (const common::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(server.port())), std::string::npos) << e.what();
  }
  EXPECT_THROW(EpuckTcpServer(70000), common::ConfigError);
}

TEST(EpuckTcpServerTest, PacketSplitAcrossSendsArrivesWhole) {
  EpuckTcpServer server(0);
  TcpClient client(server.port());
  EXPECT_TRUE(service_until(server, [](const EpuckLinkEvents& e) { return e.connected; }).connected);
  EXPECT_TRUE(server.connected());
  const std::vector<std::uint8_t> bytes = stream_of({command(300, 301), command(-250, 250)});
  // 0..8 | 9..30 | 31..41: the first packet is completed by the second send,
  // the second by the third.
  ASSERT_TRUE(client.send(std::span(bytes).subspan(0, 9)));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(server.service().newest);
  ASSERT_TRUE(client.send(std::span(bytes).subspan(9, 22)));
  EpuckLinkEvents events = service_until(server, [](const EpuckLinkEvents& e) { return e.packets > 0; });
  ASSERT_TRUE(events.newest);
  EXPECT_EQ(*events.newest, command(300, 301));
  ASSERT_TRUE(client.send(std::span(bytes).subspan(31)));
  events = service_until(server, [](const EpuckLinkEvents& e) { return e.packets > 0; });
  ASSERT_TRUE(events.newest);
  EXPECT_EQ(*events.newest, command(-250, 250));
  EXPECT_EQ(server.counters().packets, 2u);
  EXPECT_FALSE(events.link_lost);
}

TEST(EpuckTcpServerTest, BadHeaderIsCountedAndClosesTheConnection) {
  EpuckTcpServer server(0);
  TcpClient client(server.port());
  std::vector<std::uint8_t> bytes = stream_of({command(1, 2)});
  bytes[0] = 0x00;
  ASSERT_TRUE(client.send(bytes));
  const EpuckLinkEvents events = service_until(server, [](const EpuckLinkEvents& e) { return e.bad_header; });
  EXPECT_TRUE(events.link_lost);
  EXPECT_FALSE(events.newest);
  EXPECT_FALSE(server.connected());
  EXPECT_EQ(server.counters().bad_headers, 1u);
  EXPECT_TRUE(client.closed_by_peer(5000));
  // The server takes the next client.
  TcpClient again(server.port());
  ASSERT_TRUE(again.send(stream_of({command(5, 6)})));
  const EpuckLinkEvents next = service_until(server, [](const EpuckLinkEvents& e) { return e.packets > 0; });
  EXPECT_EQ(*next.newest, command(5, 6));
}

TEST(EpuckTcpServerTest, ClosedClientIsALinkLossAndANewClientReplacesTheOld) {
  EpuckTcpServer server(0);
  auto first = std::make_unique<TcpClient>(server.port());
  ASSERT_TRUE(first->send(stream_of({command(7, 8)})));
  service_until(server, [](const EpuckLinkEvents& e) { return e.packets > 0; });
  // A second client replaces the first (not a link loss); the first is closed by the server.
  TcpClient second(server.port());
  ASSERT_TRUE(second.send(stream_of({command(9, 10)})));
  const EpuckLinkEvents replaced = service_until(server, [](const EpuckLinkEvents& e) { return e.packets > 0; });
  EXPECT_EQ(*replaced.newest, command(9, 10));
  EXPECT_FALSE(replaced.link_lost);
  EXPECT_EQ(server.counters().replaced, 1u);
  EXPECT_TRUE(first->closed_by_peer(5000));
  EXPECT_TRUE(server.connected());
  // The second goes away: a link loss.
  second.close();
  service_until(server, [](const EpuckLinkEvents& e) { return e.link_lost; });
  EXPECT_FALSE(server.connected());
  EXPECT_EQ(server.counters().links_lost, 1u);
  EXPECT_EQ(server.counters().connections, 2u);
}

TEST(EpuckTcpServerTest, PacketsThenCloseGiveTheNewestCommandAndTheLoss) {
  EpuckTcpServer server(0);
  {
    TcpClient client(server.port());
    ASSERT_TRUE(client.send(stream_of({command(11, 12), command(13, 14)})));
  }  // closed before the server looked
  int packets = 0;
  std::optional<EpuckCommand> newest;
  const EpuckLinkEvents last = service_until(server, [&](const EpuckLinkEvents& e) {
    packets += e.packets;
    if (e.newest) newest = e.newest;
    return e.link_lost;
  });
  EXPECT_EQ(packets, 2);
  ASSERT_TRUE(newest);
  EXPECT_EQ(*newest, command(13, 14));
  EXPECT_TRUE(last.link_lost);
  EXPECT_FALSE(server.connected());
}

}  // namespace
}  // namespace mact::gateway
