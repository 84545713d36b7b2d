// Throughput probe for the server choice (README.md here): ddslam's WebSocketServer sends COUNT
// binary frames of BYTES to the first client that connects, then exits when it has closed.
//   ours PORT COUNT BYTES
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "bridge/websocket_server.hpp"

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  using namespace ddslam::bridge;
  ServerOptions o;
  o.address = "127.0.0.1";
  o.port = static_cast<uint16_t>(std::atoi(argv[1]));
  o.queue_frames = 1 << 20;
  o.queue_bytes = size_t{8} << 30;
  const int count = std::atoi(argv[2]);
  const size_t bytes = static_cast<size_t>(std::atol(argv[3]));
  std::atomic<ClientId> client{0};
  std::atomic<bool> closed{false};
  ServerHandlers h;
  h.on_open = [&](ClientId id, const std::string&) { client = id; };
  h.on_close = [&](ClientId, const ClientStats&) { closed = true; };
  WebSocketServer server(o, h);
  std::printf("listening\n");
  std::fflush(stdout);
  while (client == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  for (int i = 0; i < count; ++i) server.SendBinary(client, std::vector<uint8_t>(bytes, static_cast<uint8_t>(i)));
  while (!closed) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::printf("dropped %llu\n", static_cast<unsigned long long>(server.dropped_total()));
}
