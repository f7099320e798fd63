// cannelloni v2 over loopback UDP: the datagram format byte for byte, two
// endpoints on 127.0.0.1 ephemeral ports, and malformed input survived.
#include "drivers/linux/cannelloni_udp_can_bus.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <random>
#include <thread>
#include <vector>

namespace {

using drivers::CannelloniUdpCanBus;
using drivers::CannelloniUdpConfig;
using Bytes = std::vector<std::uint8_t>;

hal::CanFrame make_frame(std::uint32_t id, std::initializer_list<std::uint8_t> bytes,
                         bool extended = false, bool remote = false) {
  hal::CanFrame frame;
  frame.id = id;
  frame.extended = extended;
  frame.remote = remote;
  frame.dlc = static_cast<std::uint8_t>(bytes.size());
  std::copy(bytes.begin(), bytes.end(), frame.data.begin());
  return frame;
}

TEST(CannelloniCodec, EncodesHeaderAndFramesBigEndian) {
  const hal::CanFrame frames[] = {make_frame(0x566, {0x85, 0x00, 0x02, 0x00}),
                                  make_frame(0x12345678, {0xAB}, true),
                                  make_frame(0x0B, {}, false, true)};
  std::uint8_t out[64];
  const std::size_t size = drivers::encode_cannelloni_datagram(frames, 0x2A, out);
  const Bytes expected = {2,    0,    0x2A, 0x00, 0x03,                          // header
                          0x00, 0x00, 0x05, 0x66, 4,    0x85, 0x00, 0x02, 0x00,  // standard
                          0x92, 0x34, 0x56, 0x78, 1,    0xAB,                    // EFF flag
                          0x40, 0x00, 0x00, 0x0B, 0};                            // RTR, no data
  EXPECT_EQ(Bytes(out, out + size), expected);
}

TEST(CannelloniCodec, DecodeInvertsEncode) {
  const hal::CanFrame frames[] = {make_frame(0x7FF, {1, 2, 3, 4, 5, 6, 7, 8}),
                                  make_frame(0x1FFFFFFF, {9}, true), make_frame(0, {})};
  std::uint8_t out[64];
  const std::size_t size = drivers::encode_cannelloni_datagram(frames, 7, out);
  drivers::CannelloniFrame decoded[4];
  drivers::CannelloniDecodeInfo info;
  ASSERT_EQ(drivers::decode_cannelloni_datagram({out, size}, decoded, info),
            drivers::CannelloniDecodeStatus::ok);
  ASSERT_EQ(info.frame_count, 3u);
  EXPECT_EQ(info.sequence, 7);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(decoded[i].frame.id, frames[i].id);
    EXPECT_EQ(decoded[i].frame.extended, frames[i].extended);
    EXPECT_EQ(decoded[i].frame.dlc, frames[i].dlc);
    EXPECT_EQ(decoded[i].frame.data, frames[i].data);
  }
}

TEST(CannelloniCodec, RejectsMalformedDatagramsWhole) {
  drivers::CannelloniFrame decoded[4];
  drivers::CannelloniDecodeInfo info;
  const auto status = [&](Bytes datagram) {
    return drivers::decode_cannelloni_datagram(datagram, decoded, info);
  };
  using S = drivers::CannelloniDecodeStatus;
  EXPECT_EQ(status({2, 0, 0, 0}), S::malformed);                          // short
  EXPECT_EQ(status({1, 0, 0, 0, 0}), S::malformed);                       // version
  EXPECT_EQ(status({2, 1, 0, 0, 0}), S::not_data);                        // ACK
  EXPECT_EQ(status({2, 0, 0, 0, 1, 0, 0, 0, 1, 2, 0xAA}), S::malformed);  // truncated data
  EXPECT_EQ(status({2, 0, 0, 0, 1, 0, 0, 0, 1, 9, 1, 2, 3, 4, 5, 6, 7, 8, 9}), S::malformed);
  EXPECT_EQ(status({2, 0, 0, 0, 0, 0xFF}), S::malformed);              // trailing byte
  EXPECT_EQ(status({2, 0, 0, 0, 2, 0, 0, 0, 1, 0}), S::malformed);     // count lies
  EXPECT_EQ(status({2, 0, 0, 0, 1, 0, 0, 0x08, 0, 0}), S::malformed);  // stray ID bits
  EXPECT_EQ(info.frame_count, 0u);
  EXPECT_EQ(status({2, 0, 0, 0, 0}), S::ok);
}

TEST(CannelloniCodec, SkipsCanFdFramesButKeepsTheRest) {
  const Bytes datagram = {2,    0,    0,    0, 2, 0, 0, 0, 1,   0x80 | 2,
                          0x04, 0xAA, 0xBB, 0, 0, 0, 2, 1, 0xCC};
  drivers::CannelloniFrame decoded[4];
  drivers::CannelloniDecodeInfo info;
  ASSERT_EQ(drivers::decode_cannelloni_datagram(datagram, decoded, info),
            drivers::CannelloniDecodeStatus::ok);
  EXPECT_EQ(info.fd_frames_skipped, 1u);
  ASSERT_EQ(info.frame_count, 1u);
  EXPECT_EQ(decoded[0].frame.id, 2u);
  EXPECT_EQ(decoded[0].frame.data[0], 0xCC);
}

TEST(CannelloniCodec, RandomBytesNeverWritePastTheOutput) {
  std::mt19937 random(20260512);
  struct Guarded {
    drivers::CannelloniFrame frames[3];
    std::uint64_t sentinel = 0xDEADBEEFCAFEF00D;
  } guarded;
  std::size_t accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    Bytes datagram(random() % 40);
    for (auto& b : datagram) {
      b = static_cast<std::uint8_t>(random());
    }
    if (datagram.size() >= 2 && (i % 2) == 0) {
      datagram[0] = 2;  // half of them pass the version and op code checks
      datagram[1] = 0;
      if (datagram.size() >= 5) {
        datagram[3] = 0;
        datagram[4] = static_cast<std::uint8_t>(random() % 5);
      }
    }
    drivers::CannelloniDecodeInfo info;
    if (drivers::decode_cannelloni_datagram(datagram, guarded.frames, info) ==
        drivers::CannelloniDecodeStatus::ok) {
      ++accepted;
      EXPECT_LE(info.frame_count, 3u);
    }
    ASSERT_EQ(guarded.sentinel, 0xDEADBEEFCAFEF00D);
  }
  EXPECT_GT(accepted, 0u) << "the generator should hit some valid datagrams";
}

class CannelloniPair : public ::testing::Test {
 protected:
  void SetUp() override {
    CannelloniUdpConfig config;
    config.remote_port = 9;  // replaced below once both ports are known
    ASSERT_EQ(a_.open(config), hal::Status::ok) << a_.error_message();
    ASSERT_EQ(b_.open(config), hal::Status::ok) << b_.error_message();
    a_.set_remote_port(b_.local_port());
    b_.set_remote_port(a_.local_port());
  }

  // Loopback UDP is asynchronous: poll for up to a second.
  static hal::Status receive_within_1s(CannelloniUdpCanBus& bus, hal::CanFrame& frame) {
    for (int i = 0; i < 1000; ++i) {
      const hal::Status status = bus.receive(frame);
      if (status != hal::Status::would_block) {
        return status;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return hal::Status::would_block;
  }

  void send_raw_to_b(const Bytes& datagram) {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    to.sin_port = htons(b_.local_port());
    ::sendto(fd, datagram.data(), datagram.size(), 0, reinterpret_cast<const sockaddr*>(&to),
             sizeof to);
    ::close(fd);
  }

  CannelloniUdpCanBus a_;
  CannelloniUdpCanBus b_;
};

TEST_F(CannelloniPair, FrameRoundTripsBetweenTwoLoopbackEndpoints) {
  const hal::CanFrame sent = make_frame(0x405, {0xAA, 1, 2, 3, 4, 5, 6, 7});
  ASSERT_EQ(a_.send(sent, 0), hal::Status::ok);
  hal::CanFrame received;
  ASSERT_EQ(receive_within_1s(b_, received), hal::Status::ok);
  EXPECT_EQ(received.id, 0x405u);
  EXPECT_EQ(received.dlc, 8);
  EXPECT_EQ(received.data, sent.data);
  ASSERT_EQ(b_.send(make_frame(0x566, {0x85, 0, 2, 0}), 0), hal::Status::ok);
  ASSERT_EQ(receive_within_1s(a_, received), hal::Status::ok);
  EXPECT_EQ(received.id, 0x566u);
  EXPECT_EQ(a_.counters().frames_tx, 1u);
  EXPECT_EQ(a_.counters().frames_rx, 1u);
}

TEST_F(CannelloniPair, FiltersApplyOnReceive) {
  const hal::CanFilter only_group_six{0x406, 0x41F, false};
  ASSERT_EQ(b_.set_filters({&only_group_six, 1}), hal::Status::ok);
  a_.send(make_frame(0x563, {1, 2, 3}), 0);
  a_.send(make_frame(0x566, {0x85, 0, 2, 0}), 0);
  hal::CanFrame received;
  ASSERT_EQ(receive_within_1s(b_, received), hal::Status::ok);
  EXPECT_EQ(received.id, 0x566u);
}

TEST_F(CannelloniPair, MalformedDatagramsAreCountedAndTheBusKeepsWorking) {
  send_raw_to_b({1, 0, 0, 0, 0});
  send_raw_to_b({2, 0, 0, 0, 5, 0});
  send_raw_to_b({2, 2, 0, 0, 0});
  a_.send(make_frame(0x100, {42}), 0);
  hal::CanFrame received;
  ASSERT_EQ(receive_within_1s(b_, received), hal::Status::ok);
  EXPECT_EQ(received.id, 0x100u);
  EXPECT_EQ(b_.transport_counters().malformed_datagrams, 2u);
  EXPECT_EQ(b_.transport_counters().non_data_datagrams, 1u);
}

TEST_F(CannelloniPair, RandomDatagramsFromAFixedSeedAreSurvived) {
  std::mt19937 random(12345);
  constexpr int kDatagrams = 100;  // well within the default socket buffer
  for (int i = 0; i < kDatagrams; ++i) {
    Bytes datagram(1 + random() % 30);
    for (auto& b : datagram) {
      b = static_cast<std::uint8_t>(random());
    }
    datagram[0] = 2;  // keep most of them past the version check
    if (datagram.size() > 1) {
      datagram[1] = 0;
    }
    send_raw_to_b(datagram);
  }
  a_.send(make_frame(0x7A, {7}), 0);
  hal::CanFrame received;
  int frames = 0;
  bool saw_marker = false;
  while (receive_within_1s(b_, received) == hal::Status::ok) {
    ++frames;
    if (received.id == 0x7A && received.dlc == 1 && received.data[0] == 7) {
      saw_marker = true;
      break;
    }
  }
  EXPECT_TRUE(saw_marker);
  const auto& transport = b_.transport_counters();
  EXPECT_EQ(transport.datagrams_rx, static_cast<std::uint64_t>(kDatagrams + 1));
  EXPECT_GE(transport.malformed_datagrams, 95u);
}

TEST_F(CannelloniPair, BusOffErrorFrameFromThePeerStopsSending) {
  // Error frame, class BUSOFF (0x40), DLC 8.
  send_raw_to_b({2, 0, 0, 0, 1, 0x20, 0x00, 0x00, 0x40, 8, 0, 0, 0, 0, 0, 0, 0, 0});
  a_.send(make_frame(0x1, {}), 0);
  hal::CanFrame received;
  receive_within_1s(b_, received);
  EXPECT_EQ(b_.state(), hal::CanBusState::bus_off);
  EXPECT_EQ(b_.counters().bus_off_events, 1u);
  EXPECT_EQ(b_.send(make_frame(0x2, {}), 0), hal::Status::bus_off);
}

TEST(CannelloniUdpCanBus, RefusesNonLoopbackAddressesWithAClearMessage) {
  CannelloniUdpCanBus bus;
  CannelloniUdpConfig config;
  config.remote_address = "192.168.1.20";
  EXPECT_EQ(bus.open(config), hal::Status::invalid_argument);
  EXPECT_NE(bus.error_message().find("non-loopback"), std::string::npos) << bus.error_message();
  config.remote_address = "127.0.0.1";
  config.local_address = "0.0.0.0";
  CannelloniUdpCanBus other;
  EXPECT_EQ(other.open(config), hal::Status::invalid_argument);
  config.local_address = "localhost";
  CannelloniUdpCanBus named;
  EXPECT_EQ(named.open(config), hal::Status::invalid_argument);
  EXPECT_NE(named.error_message().find("not an IPv4 address"), std::string::npos);
}

}  // namespace
