#pragma once
// A small HTTP + WebSocket (RFC 6455) server on one thread with poll(2): serves GET requests from a
// handler (the built-in page) and upgrades WebSocket requests that offer one of its subprotocols.
// Each client has a bounded outgoing queue: when a slow client lets it fill, the oldest droppable
// frames (message data) are dropped and counted, so a slow client never slows the sender; control
// and text frames (protocol messages) are never dropped. Handlers run on the server's thread.
#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace ddslam::bridge {

using ClientId = uint64_t;

// An HTTP response to a GET.
struct HttpResponse {
  int status = 200;
  std::string content_type = "text/html; charset=utf-8";
  std::string body;
};

// What the server binds to and how much it holds per client.
struct ServerOptions {
  std::string address = "0.0.0.0";
  uint16_t port = 8765;  // 0: any free port (port() says which)
  std::vector<std::string> subprotocols = {"foxglove.websocket.v1"};
  size_t max_clients = 16;
  size_t queue_frames = 256;                  // droppable frames held per client
  size_t queue_bytes = size_t{64} << 20;      // bytes held per client
  size_t max_client_message_bytes = 1 << 20;  // a larger client message closes the connection (1009)
};

// Per-client counters.
struct ClientStats {
  uint64_t sent_frames = 0;
  uint64_t dropped_frames = 0;
  size_t queued_bytes = 0;
};

struct ServerHandlers {
  std::function<void(ClientId, const std::string& subprotocol)> on_open;
  std::function<void(ClientId, const std::string& text)> on_text;
  std::function<void(ClientId, const ClientStats&)> on_close;
  std::function<HttpResponse(const std::string& path)> on_http;  // GET without an upgrade
};

class WebSocketServer {
 public:
  // Binds and listens, then serves on its own thread; throws std::runtime_error naming address:port.
  WebSocketServer(ServerOptions options, ServerHandlers handlers);
  ~WebSocketServer();
  WebSocketServer(const WebSocketServer&) = delete;
  WebSocketServer& operator=(const WebSocketServer&) = delete;

  uint16_t port() const { return port_; }
  // Thread-safe. Text frames are never dropped; binary frames may be (the oldest first).
  void SendText(ClientId client, const std::string& text);
  void SendBinary(ClientId client, std::vector<uint8_t> payload);
  void Close(ClientId client);
  std::vector<ClientId> Clients() const;
  std::optional<ClientStats> Stats(ClientId client) const;
  uint64_t dropped_total() const { return dropped_total_.load(); }

 private:
  struct Frame {
    std::vector<uint8_t> bytes;  // header + payload, ready to write
    bool droppable = false;
  };
  struct Connection {
    int fd = -1;
    bool upgraded = false;
    bool closing = false;  // close once the queue is written
    std::string subprotocol;
    std::vector<uint8_t> in;       // bytes read, not yet parsed
    std::vector<uint8_t> message;  // a fragmented client message being assembled
    uint8_t message_opcode = 0;
    std::deque<Frame> queue;
    Frame current;  // being written
    size_t current_offset = 0;
    size_t queued_bytes = 0;
    size_t queued_droppable = 0;  // droppable frames in `queue`
    ClientStats stats;
  };

  void Loop();
  void Accept();
  // Reads and handles what arrived; false: the connection is done.
  bool Read(ClientId id);
  bool Write(Connection& c);
  bool HandleHttp(ClientId id, Connection& c, std::vector<std::function<void()>>& calls);
  bool HandleFrames(ClientId id, Connection& c, std::vector<std::function<void()>>& calls);
  void Enqueue(Connection& c, Frame frame);
  void Wake();
  void Remove(ClientId id);

  ServerOptions options_;
  ServerHandlers handlers_;
  int listen_fd_ = -1;
  int wake_fd_ = -1;
  uint16_t port_ = 0;
  mutable std::mutex mutex_;
  std::map<ClientId, Connection> connections_;
  ClientId next_id_ = 1;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> dropped_total_{0};
  std::thread thread_;
};

// A server frame (unmasked, FIN) with the opcode (1 text, 2 binary, 8 close, 9 ping, 10 pong).
std::vector<uint8_t> EncodeFrame(uint8_t opcode, const uint8_t* payload, size_t size);

}  // namespace ddslam::bridge
