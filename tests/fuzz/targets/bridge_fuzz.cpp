// Fuzz target: what a browser or a hostile client can send the bridge. One real FoxgloveServer on
// loopback (its own thread, as in the bridge process) serves every input over a fresh connection. The
// first byte picks what the rest is: the HTTP request itself; WebSocket frames after a valid upgrade
// (the frame parser); or one text message after the upgrade (the protocol's JSON: subscribe,
// unsubscribe, anything else). The client then half-closes and reads until the server hangs up: the
// server must answer, close, and serve the next connection; a server that stops answering aborts.
// Delivery stalls (docs/reliability.md): on these VMs, about once in 30 000 connections the client's
// FIN stays unacknowledged (FIN_WAIT1) with the server's side already closed, no retransmission and
// the kernel's TIME_WAIT timers frozen, until the waiting process's own poll timer fires, whatever
// its limit (5, 20, 60 s and 1 s all tripped). So the client waits in 1 s slices: a slice that times
// out and is followed by progress is counted as a kernel stall and reported at exit; 60 idle slices
// are a server that stopped answering, and abort. With DDSLAM_FUZZ_STALL_GDB set, that abort prints
// every thread's stack (gdb) first.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "bridge/foxglove_server.hpp"
#include "fuzz_support.hpp"

namespace {

using ddslam::bridge::FoxgloveServer;

FoxgloveServer& Server() {
  static const std::unique_ptr<FoxgloveServer> server = [] {
    ddslam::bridge::ServerOptions options;
    options.address = "127.0.0.1";
    options.port = 0;
    options.max_client_message_bytes = 64 << 10;
    auto s = std::make_unique<FoxgloveServer>("fuzz", options, [](const std::string& path) {
      return ddslam::bridge::HttpResponse{path == "/" ? 200 : 404, "text/plain", "page\n"};
    });
    const auto map = s->AddChannel({"/map", "nav_msgs/msg/OccupancyGrid", "int8[] data\n", true});
    const uint8_t cdr[] = {0, 1, 0, 0, 0, 0, 0, 0};
    s->Publish(map, 1, cdr, sizeof cdr);  // a latched message for subscribers to get
    s->AddChannel({"/pose", "geometry_msgs/msg/PoseStamped", "float64 x\n", false});
    return s;
  }();
  return *server;
}

bool SendAll(int fd, const std::string& bytes) {
  for (size_t at = 0; at < bytes.size();) {
    const ssize_t n = send(fd, bytes.data() + at, bytes.size() - at, MSG_NOSIGNAL);
    if (n <= 0) return false;  // the server closed first: fine
    at += static_cast<size_t>(n);
  }
  return true;
}

// A masked client frame (RFC 6455 section 5.2).
std::string ClientFrame(uint8_t opcode, const std::string& payload) {
  std::string f;
  f.push_back(static_cast<char>(0x80 | opcode));
  if (payload.size() < 126) {
    f.push_back(static_cast<char>(0x80 | payload.size()));
  } else {
    f.push_back(static_cast<char>(0x80 | 126));
    f.push_back(static_cast<char>(payload.size() >> 8));
    f.push_back(static_cast<char>(payload.size()));
  }
  const char mask[4] = {0x11, 0x22, 0x33, 0x44};
  f.append(mask, 4);
  for (size_t i = 0; i < payload.size(); ++i) f.push_back(static_cast<char>(payload[i] ^ mask[i % 4]));
  return f;
}

const char kUpgrade[] =
    "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
    "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
    "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n";

// Connections whose delivery stopped for a poll slice and then went on (reported at exit).
int& KernelStalls() {
  static int stalls = [] {
    std::atexit([] {
      if (KernelStalls() > 0)
        std::fprintf(stderr, "bridge_fuzz: %d delivery stalls of 1 s or more recovered\n", KernelStalls());
    });
    return 0;
  }();
  return stalls;
}

// The connection's TCP state and the kernel's per-CPU backlog, printed the first time a wait times out.
void ReportSlowDelivery(int fd) {
  tcp_info info{};
  socklen_t length = sizeof info;
  getsockopt(fd, IPPROTO_TCP, TCP_INFO, &info, &length);
  std::fprintf(stderr,
               "bridge_fuzz: no answer within 1 s; client TCP state %u (4: FIN_WAIT1, 5: FIN_WAIT2), unacked %u\n",
               static_cast<unsigned>(info.tcpi_state), info.tcpi_unacked);
  if (FILE* f = std::fopen("/proc/net/softnet_stat", "r")) {
    char line[512];
    while (std::fgets(line, sizeof line, f) != nullptr) std::fprintf(stderr, "bridge_fuzz: softnet_stat %s", line);
    std::fclose(f);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > (60 << 10)) return 0;
  FoxgloveServer& server = Server();
  const std::string rest(reinterpret_cast<const char*>(data + 1), size - 1);
  std::string request;
  switch (data[0] % 3) {
    case 0: request = rest; break;
    case 1: request = kUpgrade + rest; break;
    default: request = kUpgrade + ClientFrame(1, rest); break;
  }
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(server.port());
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  // Each connection from another loopback source address, so hundreds per second never wait for a port
  // (the server closes first, and its side of each connection stays in TIME_WAIT).
  static uint32_t connections = 0;
  sockaddr_in source{};
  source.sin_family = AF_INET;
  source.sin_addr.s_addr = htonl(0x7F000000u | (1 + (++connections % 0xFFFFFD)));
  if (fd < 0 || bind(fd, reinterpret_cast<sockaddr*>(&source), sizeof source) != 0 ||
      connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    std::perror("bridge_fuzz: connect");
    std::abort();
  }
  SendAll(fd, request);
  shutdown(fd, SHUT_WR);
  char buffer[65536];
  // Waits in 1 s slices (see the comment at the top).
  int idle_slices = 0;
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 1000) != 1) {
      if (idle_slices == 0) ReportSlowDelivery(fd);
      if (++idle_slices < 60) continue;
      std::fprintf(stderr, "bridge_fuzz: the server did not close the connection within 60 s\n");
      if (std::getenv("DDSLAM_FUZZ_STALL_GDB") != nullptr) {  // where every thread is, for the report
        std::system(("gdb -p " + std::to_string(getpid()) + " -batch -ex 'thread apply all bt' 1>&2").c_str());
      }
      std::abort();
    }
    if (idle_slices > 0) {
      ++KernelStalls();
      idle_slices = 0;
    }
    if (recv(fd, buffer, sizeof buffer, 0) <= 0) break;
  }
  close(fd);
  return 0;
}
