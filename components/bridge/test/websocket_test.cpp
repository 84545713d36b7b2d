// The bridge's server pieces: SHA-1 and the RFC 6455 handshake value, frames, a real TCP client
// through handshake, masked and fragmented messages, ping, the HTTP page, a client too slow to read
// (bounded queue, oldest dropped and counted), and the Foxglove protocol's advertise / subscribe /
// message data / latched delivery / status for bad requests.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <thread>

#include "bridge/foxglove_server.hpp"
#include "bridge/sha1.hpp"
#include "bridge/websocket_server.hpp"

namespace ddslam::bridge {
namespace {

std::string Hex(const std::array<uint8_t, 20>& d) {
  std::string s;
  char b[3];
  for (uint8_t v : d) {
    std::snprintf(b, sizeof b, "%02x", v);
    s += b;
  }
  return s;
}

TEST(Sha1, MatchesTheFipsExamplesAndTheRfc6455Handshake) {
  EXPECT_EQ(Hex(Sha1("abc")), "a9993e364706816aba3e25717850c26c9cd0d89d");
  EXPECT_EQ(Hex(Sha1("")), "da39a3ee5e6b4b0d3255bfef95601890afd80709");
  EXPECT_EQ(Hex(Sha1("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "84983e441c3bd26ebaae4aa1f95129e5e54670f1");
  EXPECT_EQ(WebSocketAccept("dGhlIHNhbXBsZSBub25jZQ=="), "s3pPLMBiTxaQ9kYGzzhZRbK+xOo=");  // RFC 6455 1.3
  const uint8_t f[] = {'f', 'o', 'o', 'b', 'a', 'r'};
  EXPECT_EQ(Base64(f, 6), "Zm9vYmFy");
  EXPECT_EQ(Base64(f, 5), "Zm9vYmE=");
  EXPECT_EQ(Base64(f, 4), "Zm9vYg==");
}

TEST(Frames, UseTheShortestLengthEncoding) {
  std::vector<uint8_t> payload(70000, 7);
  EXPECT_EQ(EncodeFrame(2, payload.data(), 125).size(), 127u);
  const auto mid = EncodeFrame(2, payload.data(), 300);
  EXPECT_EQ(mid[1], 126);
  EXPECT_EQ((mid[2] << 8) | mid[3], 300);
  const auto big = EncodeFrame(2, payload.data(), payload.size());
  EXPECT_EQ(big[1], 127);
  EXPECT_EQ(big.size(), payload.size() + 10);
  EXPECT_EQ(big[0], 0x82);  // FIN, binary
}

// A minimal blocking WebSocket client for the tests.
class TestClient {
 public:
  explicit TestClient(uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~TestClient() { ::close(fd_); }
  bool connected() const { return connected_; }
  void SendRaw(const std::string& s) { ASSERT_EQ(::send(fd_, s.data(), s.size(), 0), static_cast<ssize_t>(s.size())); }
  // Reads until `text` has arrived (or the timeout); returns everything read.
  std::string ReadUntil(const std::string& text, int timeout_ms = 5000) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (in_.find(text) == std::string::npos && std::chrono::steady_clock::now() < end) {
      if (!ReadSome(50)) break;
    }
    return in_;
  }
  std::string Handshake(const std::string& protocols = "foxglove.websocket.v1") {
    SendRaw(
        "GET / HTTP/1.1\r\nHost: x\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: "
        "dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\nSec-WebSocket-Protocol: " +
        protocols + "\r\n\r\n");
    const std::string reply = ReadUntil("\r\n\r\n");
    in_.erase(0, reply.find("\r\n\r\n") + 4);
    return reply.substr(0, reply.find("\r\n\r\n") + 4);
  }
  // Sends a masked frame (opcode, FIN as given).
  void SendFrame(uint8_t opcode, const std::string& payload, bool fin = true) {
    std::string f;
    f += static_cast<char>((fin ? 0x80 : 0) | opcode);
    const uint8_t mask[4] = {0x12, 0x34, 0x56, 0x78};
    if (payload.size() < 126) {
      f += static_cast<char>(0x80 | payload.size());
    } else {
      f += static_cast<char>(0x80 | 126);
      f += static_cast<char>(payload.size() >> 8);
      f += static_cast<char>(payload.size() & 0xFF);
    }
    f.append(reinterpret_cast<const char*>(mask), 4);
    for (size_t i = 0; i < payload.size(); ++i) f += static_cast<char>(payload[i] ^ mask[i % 4]);
    SendRaw(f);
  }
  // The next whole server frame: opcode and payload (opcode 0 after the timeout).
  std::pair<uint8_t, std::string> NextFrame(int timeout_ms = 5000) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (std::chrono::steady_clock::now() < end) {
      if (in_.size() >= 2) {
        uint64_t length = static_cast<uint8_t>(in_[1]) & 0x7F;
        size_t header = 2;
        if (length == 126 && in_.size() >= 4) {
          length = (static_cast<uint8_t>(in_[2]) << 8) | static_cast<uint8_t>(in_[3]);
          header = 4;
        } else if (length == 127 && in_.size() >= 10) {
          length = 0;
          for (int i = 0; i < 8; ++i) length = (length << 8) | static_cast<uint8_t>(in_[2 + i]);
          header = 10;
        }
        if ((length < 126 || header > 2) && in_.size() >= header + length) {
          const uint8_t opcode = static_cast<uint8_t>(in_[0]) & 0x0F;
          std::string payload = in_.substr(header, length);
          in_.erase(0, header + length);
          return {opcode, payload};
        }
      }
      if (!ReadSome(50) && in_.empty()) break;
    }
    return {0, ""};
  }

 private:
  bool ReadSome(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return true;
    char b[65536];
    const ssize_t n = ::recv(fd_, b, sizeof b, 0);
    if (n <= 0) return false;
    in_.append(b, static_cast<size_t>(n));
    return true;
  }
  int fd_ = -1;
  bool connected_ = false;
  std::string in_;
};

ServerOptions LocalOptions() {
  ServerOptions o;
  o.address = "127.0.0.1";
  o.port = 0;
  return o;
}

TEST(WebSocketServer, HandshakesEchoesFragmentedTextAnswersPingsAndServesPages) {
  std::vector<std::string> texts;
  std::mutex m;
  ServerHandlers h;
  h.on_text = [&](ClientId, const std::string& t) {
    std::lock_guard<std::mutex> lock(m);
    texts.push_back(t);
  };
  h.on_http = [](const std::string& path) { return HttpResponse{200, "text/html", "page " + path}; };
  WebSocketServer server(LocalOptions(), h);
  {
    TestClient page(server.port());
    page.SendRaw("GET /view HTTP/1.1\r\nHost: x\r\n\r\n");
    const std::string reply = page.ReadUntil("page /view");
    EXPECT_EQ(reply.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << reply;
    EXPECT_NE(reply.find("page /view"), std::string::npos);
  }
  {
    TestClient wrong(server.port());
    EXPECT_NE(wrong.Handshake("chat").find("400 Bad Request"), std::string::npos);
  }
  TestClient c(server.port());
  ASSERT_TRUE(c.connected());
  const std::string reply = c.Handshake("other, foxglove.websocket.v1");
  EXPECT_NE(reply.find("101 Switching Protocols"), std::string::npos) << reply;
  EXPECT_NE(reply.find("Sec-WebSocket-Accept: s3pPLMBiTxaQ9kYGzzhZRbK+xOo="), std::string::npos) << reply;
  EXPECT_NE(reply.find("Sec-WebSocket-Protocol: foxglove.websocket.v1"), std::string::npos) << reply;
  c.SendFrame(1, "hel", false);
  c.SendFrame(9, "ping!");  // a control frame between fragments
  c.SendFrame(0, "lo");
  const auto pong = c.NextFrame();
  EXPECT_EQ(pong.first, 10);
  EXPECT_EQ(pong.second, "ping!");
  c.SendFrame(1, std::string(300, 'x'));
  c.SendFrame(8, "\x03\xe8");
  EXPECT_EQ(c.NextFrame().first, 8);  // the close is answered
  std::lock_guard<std::mutex> lock(m);
  ASSERT_EQ(texts.size(), 2u);
  EXPECT_EQ(texts[0], "hello");
  EXPECT_EQ(texts[1], std::string(300, 'x'));
}

TEST(WebSocketServer, AClientThatDoesNotReadLosesItsOldestFramesNotTheSendersTime) {
  ServerOptions o = LocalOptions();
  o.queue_frames = 8;
  o.queue_bytes = 1 << 20;
  std::atomic<ClientId> opened{0};
  ServerHandlers h;
  h.on_open = [&](ClientId id, const std::string&) { opened = id; };
  WebSocketServer server(o, h);
  TestClient c(server.port());
  c.Handshake();
  while (opened == 0) std::this_thread::yield();
  // 200 frames of 256 KB: far more than the socket buffers and the queue hold.
  for (int i = 0; i < 200; ++i) server.SendBinary(opened, std::vector<uint8_t>(256 * 1024, static_cast<uint8_t>(i)));
  const auto stats = server.Stats(opened);
  ASSERT_TRUE(stats.has_value());
  EXPECT_GT(stats->dropped_frames, 150u);
  EXPECT_LE(stats->queued_bytes, o.queue_bytes + 256 * 1024 + 16);
  EXPECT_EQ(server.dropped_total(), stats->dropped_frames);
  // What the client then reads is the newest frames, in order.
  int last = -1;
  for (auto f = c.NextFrame(2000); f.first == 2; f = c.NextFrame(500)) {
    const int value = static_cast<uint8_t>(f.second[0]);
    EXPECT_GT(value, last);
    last = value;
  }
  EXPECT_EQ(last, 199);
}

TEST(FoxgloveServer, AdvertisesSubscribesSendsMessageDataAndLatchedMessagesAndReportsBadRequests) {
  FoxgloveServer server("test", LocalOptions(), nullptr);
  const ChannelId map = server.AddChannel({"/map", "nav_msgs/msg/OccupancyGrid", "int8[] data\n", true});
  const ChannelId scan = server.AddChannel({"/scan", "sensor_msgs/msg/LaserScan", "float32[] ranges\n", false});
  const uint8_t latched[] = {0, 1, 0, 0, 42};
  server.Publish(map, 5, latched, sizeof latched);   // before anyone subscribes: kept
  server.Publish(scan, 6, latched, sizeof latched);  // not latched: gone
  TestClient c(server.port());
  c.Handshake();
  const YAML::Node info = YAML::Load(c.NextFrame().second);
  EXPECT_EQ(info["op"].as<std::string>(), "serverInfo");
  EXPECT_EQ(info["supportedEncodings"][0].as<std::string>(), "cdr");
  const YAML::Node advertise = YAML::Load(c.NextFrame().second);
  ASSERT_EQ(advertise["op"].as<std::string>(), "advertise");
  ASSERT_EQ(advertise["channels"].size(), 2u);
  EXPECT_EQ(advertise["channels"][0]["topic"].as<std::string>(), "/map");
  EXPECT_EQ(advertise["channels"][0]["schema"].as<std::string>(), "int8[] data\n");
  EXPECT_EQ(advertise["channels"][0]["schemaEncoding"].as<std::string>(), "ros2msg");
  c.SendFrame(1, "{\"op\":\"subscribe\",\"subscriptions\":[{\"id\":7,\"channelId\":" + std::to_string(map) +
                     "},{\"id\":8,\"channelId\":" + std::to_string(scan) + "}]}");
  const auto first = c.NextFrame();
  ASSERT_EQ(first.first, 2);
  ASSERT_EQ(first.second.size(), 13u + sizeof latched);
  EXPECT_EQ(first.second[0], 1);  // message data
  EXPECT_EQ(first.second[1], 7);  // subscription 7, little endian
  EXPECT_EQ(first.second[5], 5);  // the time it was received
  EXPECT_EQ(first.second.back(), 42);
  while (server.SubscriberCount(scan) == 0) std::this_thread::yield();
  const uint8_t live[] = {0, 1, 0, 0, 9, 9};
  server.Publish(scan, 11, live, sizeof live);
  const auto second = c.NextFrame();
  EXPECT_EQ(second.second[1], 8);
  EXPECT_EQ(second.second.substr(13), std::string("\0\1\0\0\t\t", 6));
  c.SendFrame(1, "{not json");
  const YAML::Node bad = YAML::Load(c.NextFrame().second);
  EXPECT_EQ(bad["op"].as<std::string>(), "status");
  EXPECT_EQ(bad["level"].as<int>(), 2);
  c.SendFrame(1, "{\"op\":\"subscribe\",\"subscriptions\":[{\"id\":9,\"channelId\":999}]}");
  const YAML::Node unknown = YAML::Load(c.NextFrame().second);
  EXPECT_NE(unknown["message"].as<std::string>().find("no channel 999"), std::string::npos);
  c.SendFrame(1, "{\"op\":\"unsubscribe\",\"subscriptionIds\":[8]}");
  while (server.SubscriberCount(scan) != 0) std::this_thread::yield();
  EXPECT_EQ(JsonString("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
}

}  // namespace
}  // namespace ddslam::bridge
