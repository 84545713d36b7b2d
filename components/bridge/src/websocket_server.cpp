// The HTTP + WebSocket server (see websocket_server.hpp). Frame layout: RFC 6455 section 5.2.
#include "bridge/websocket_server.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "bridge/sha1.hpp"

namespace ddslam::bridge {
namespace {

constexpr size_t kMaxHttpHeaderBytes = 16 * 1024;

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string Trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> SplitComma(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!Trim(item).empty()) out.push_back(Trim(item));
  return out;
}

std::vector<uint8_t> Bytes(const std::string& s) { return std::vector<uint8_t>(s.begin(), s.end()); }

std::string HttpText(int status, const std::string& reason, const std::string& type, const std::string& body) {
  return "HTTP/1.1 " + std::to_string(status) + " " + reason + "\r\nContent-Type: " + type +
         "\r\nContent-Length: " + std::to_string(body.size()) +
         "\r\nCache-Control: no-cache\r\nConnection: close\r\n\r\n" + body;
}

}  // namespace

std::vector<uint8_t> EncodeFrame(uint8_t opcode, const uint8_t* payload, size_t size) {
  std::vector<uint8_t> f;
  f.reserve(size + 10);
  f.push_back(static_cast<uint8_t>(0x80 | opcode));
  if (size < 126) {
    f.push_back(static_cast<uint8_t>(size));
  } else if (size <= 0xFFFF) {
    f.push_back(126);
    f.push_back(static_cast<uint8_t>(size >> 8));
    f.push_back(static_cast<uint8_t>(size));
  } else {
    f.push_back(127);
    for (int i = 7; i >= 0; --i) f.push_back(static_cast<uint8_t>(static_cast<uint64_t>(size) >> (8 * i)));
  }
  f.insert(f.end(), payload, payload + size);
  return f;
}

WebSocketServer::WebSocketServer(ServerOptions options, ServerHandlers handlers)
    : options_(std::move(options)), handlers_(std::move(handlers)) {
  const std::string where = options_.address + ":" + std::to_string(options_.port);
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw std::runtime_error(where + ": socket: " + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(options_.port);
  if (::inet_pton(AF_INET, options_.address.c_str(), &addr.sin_addr) != 1) {
    ::close(listen_fd_);
    throw std::runtime_error(where + ": not an IPv4 address");
  }
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(listen_fd_, 16) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw std::runtime_error(where + ": cannot listen: " + why);
  }
  socklen_t len = sizeof addr;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  thread_ = std::thread([this] { Loop(); });
}

WebSocketServer::~WebSocketServer() {
  stop_ = true;
  Wake();
  if (thread_.joinable()) thread_.join();
  for (auto& [id, c] : connections_) ::close(c.fd);
  ::close(listen_fd_);
  ::close(wake_fd_);
}

void WebSocketServer::Wake() {
  const uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);
}

void WebSocketServer::Enqueue(Connection& c, Frame frame) {
  c.queued_bytes += frame.bytes.size();
  c.queued_droppable += frame.droppable;
  c.queue.push_back(std::move(frame));
  // Over a bound: the oldest droppable frames go first (never the one being written).
  while ((c.queued_droppable > options_.queue_frames || c.queued_bytes > options_.queue_bytes) &&
         c.queued_droppable > 0) {
    const auto oldest = std::find_if(c.queue.begin(), c.queue.end(), [](const Frame& f) { return f.droppable; });
    c.queued_bytes -= oldest->bytes.size();
    c.queue.erase(oldest);
    --c.queued_droppable;
    ++c.stats.dropped_frames;
    ++dropped_total_;
  }
}

void WebSocketServer::SendText(ClientId client, const std::string& text) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = connections_.find(client);
    if (it == connections_.end() || !it->second.upgraded || it->second.closing) return;
    Enqueue(it->second, {EncodeFrame(1, reinterpret_cast<const uint8_t*>(text.data()), text.size()), false});
  }
  Wake();
}

void WebSocketServer::SendBinary(ClientId client, std::vector<uint8_t> payload) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = connections_.find(client);
    if (it == connections_.end() || !it->second.upgraded || it->second.closing) return;
    Enqueue(it->second, {EncodeFrame(2, payload.data(), payload.size()), true});
  }
  Wake();
}

void WebSocketServer::Close(ClientId client) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = connections_.find(client);
    if (it == connections_.end()) return;
    const uint8_t normal[2] = {0x03, 0xE8};  // 1000
    Enqueue(it->second, {EncodeFrame(8, normal, 2), false});
    it->second.closing = true;
  }
  Wake();
}

std::vector<ClientId> WebSocketServer::Clients() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<ClientId> out;
  for (const auto& [id, c] : connections_)
    if (c.upgraded) out.push_back(id);
  return out;
}

std::optional<ClientStats> WebSocketServer::Stats(ClientId client) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = connections_.find(client);
  if (it == connections_.end()) return std::nullopt;
  ClientStats s = it->second.stats;
  s.queued_bytes = it->second.queued_bytes;
  return s;
}

void WebSocketServer::Loop() {
  while (!stop_) {
    std::vector<pollfd> fds{{listen_fd_, POLLIN, 0}, {wake_fd_, POLLIN, 0}};
    std::vector<ClientId> ids;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& [id, c] : connections_) {
        const bool pending = !c.current.bytes.empty() || !c.queue.empty();
        fds.push_back({c.fd, static_cast<short>(POLLIN | (pending ? POLLOUT : 0)), 0});
        ids.push_back(id);
      }
    }
    if (::poll(fds.data(), fds.size(), 1000) < 0 && errno != EINTR) break;
    if (fds[1].revents & POLLIN) {
      uint64_t count = 0;
      [[maybe_unused]] const ssize_t n = ::read(wake_fd_, &count, sizeof count);
    }
    if (fds[0].revents & POLLIN) Accept();
    for (size_t i = 0; i < ids.size(); ++i) {
      const short events = fds[i + 2].revents;
      bool alive = true;
      if (events & (POLLIN | POLLHUP | POLLERR)) alive = Read(ids[i]);
      if (alive) {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = connections_.find(ids[i]);
        if (it != connections_.end()) alive = Write(it->second);
      }
      if (!alive) Remove(ids[i]);
    }
  }
}

void WebSocketServer::Accept() {
  while (true) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (connections_.size() >= options_.max_clients) {
      const std::string busy = HttpText(503, "Service Unavailable", "text/plain", "too many clients\n");
      [[maybe_unused]] const ssize_t n = ::send(fd, busy.data(), busy.size(), MSG_NOSIGNAL);
      ::close(fd);
      continue;
    }
    const int yes = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
    Connection c;
    c.fd = fd;
    connections_.emplace(next_id_++, std::move(c));
  }
}

void WebSocketServer::Remove(ClientId id) {
  std::optional<ClientStats> stats;
  bool upgraded = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = connections_.find(id);
    if (it == connections_.end()) return;
    ::close(it->second.fd);
    upgraded = it->second.upgraded;
    stats = it->second.stats;
    connections_.erase(it);
  }
  if (upgraded && handlers_.on_close) handlers_.on_close(id, *stats);
}

bool WebSocketServer::Read(ClientId id) {
  std::vector<std::function<void()>> calls;  // handlers, run after the lock is released
  bool alive = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = connections_.find(id);
    if (it == connections_.end()) return false;
    Connection& c = it->second;
    uint8_t buffer[65536];
    while (true) {
      const ssize_t n = ::recv(c.fd, buffer, sizeof buffer, 0);
      if (n > 0) {
        c.in.insert(c.in.end(), buffer, buffer + n);
        continue;
      }
      if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) alive = false;
      break;
    }
    if (!c.closing) alive = (c.upgraded ? HandleFrames(id, c, calls) : HandleHttp(id, c, calls)) && alive;
  }
  for (auto& call : calls) call();
  return alive;
}

bool WebSocketServer::HandleHttp(ClientId id, Connection& c, std::vector<std::function<void()>>& calls) {
  const std::string text(c.in.begin(), c.in.end());
  const size_t end = text.find("\r\n\r\n");
  if (end == std::string::npos) {
    if (text.size() <= kMaxHttpHeaderBytes) return true;  // wait for the rest
    Enqueue(c, {Bytes(HttpText(431, "Request Header Fields Too Large", "text/plain", "header too large\n")), false});
    c.closing = true;
    return true;
  }
  c.in.erase(c.in.begin(), c.in.begin() + static_cast<std::ptrdiff_t>(end + 4));
  std::stringstream lines(text.substr(0, end));
  std::string request;
  std::getline(lines, request);
  std::stringstream request_line(request);
  std::string method, path;
  request_line >> method >> path;
  std::map<std::string, std::string> headers;
  for (std::string line; std::getline(lines, line);) {
    const size_t colon = line.find(':');
    if (colon != std::string::npos) headers[Lower(Trim(line.substr(0, colon)))] = Trim(line.substr(colon + 1));
  }
  const auto reply = [&](int status, const std::string& reason, const std::string& body) {
    Enqueue(c, {Bytes(HttpText(status, reason, "text/plain", body)), false});
    c.closing = true;
    return true;
  };
  if (method != "GET") return reply(405, "Method Not Allowed", "GET only\n");
  const bool upgrade = Lower(headers["upgrade"]) == "websocket";
  if (!upgrade) {
    HttpResponse r = handlers_.on_http ? handlers_.on_http(path) : HttpResponse{404, "text/plain", "not found\n"};
    Enqueue(c, {Bytes(HttpText(r.status, r.status == 200 ? "OK" : "Not Found", r.content_type, r.body)), false});
    c.closing = true;
    return true;
  }
  const std::string key = headers["sec-websocket-key"];
  if (key.empty() || headers["sec-websocket-version"] != "13")
    return reply(400, "Bad Request", "WebSocket version 13 with a Sec-WebSocket-Key is required\n");
  std::string chosen;
  for (const std::string& offered : SplitComma(headers["sec-websocket-protocol"])) {
    if (std::find(options_.subprotocols.begin(), options_.subprotocols.end(), offered) != options_.subprotocols.end()) {
      chosen = offered;
      break;
    }
  }
  if (chosen.empty()) {
    std::string supported;
    for (const auto& p : options_.subprotocols) supported += (supported.empty() ? "" : ", ") + p;
    return reply(400, "Bad Request", "no supported subprotocol offered (supported: " + supported + ")\n");
  }
  const std::string response =
      "HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Accept: " +
      WebSocketAccept(key) + "\r\nSec-WebSocket-Protocol: " + chosen + "\r\n\r\n";
  Enqueue(c, {Bytes(response), false});
  c.upgraded = true;
  c.subprotocol = chosen;
  if (handlers_.on_open) calls.push_back([this, id, chosen] { handlers_.on_open(id, chosen); });
  return HandleFrames(id, c, calls);
}

bool WebSocketServer::HandleFrames(ClientId id, Connection& c, std::vector<std::function<void()>>& calls) {
  const auto fail = [&](uint16_t code) {
    const uint8_t payload[2] = {static_cast<uint8_t>(code >> 8), static_cast<uint8_t>(code)};
    Enqueue(c, {EncodeFrame(8, payload, 2), false});
    c.closing = true;
    c.in.clear();
    return true;
  };
  size_t at = 0;
  while (c.in.size() - at >= 2) {
    const uint8_t b0 = c.in[at], b1 = c.in[at + 1];
    const bool fin = b0 & 0x80;
    const uint8_t opcode = b0 & 0x0F;
    if ((b1 & 0x80) == 0) return fail(1002);  // client frames must be masked
    uint64_t length = b1 & 0x7F;
    size_t header = 2;
    if (length == 126 || length == 127) {
      const size_t extra = length == 126 ? 2 : 8;
      if (c.in.size() - at < 2 + extra) break;
      length = 0;
      for (size_t i = 0; i < extra; ++i) length = (length << 8) | c.in[at + 2 + i];
      header += extra;
    }
    if (length > options_.max_client_message_bytes) return fail(1009);
    if (c.in.size() - at < header + 4 + length) break;
    const uint8_t* mask = &c.in[at + header];
    std::vector<uint8_t> payload(c.in.begin() + static_cast<std::ptrdiff_t>(at + header + 4),
                                 c.in.begin() + static_cast<std::ptrdiff_t>(at + header + 4 + length));
    for (size_t i = 0; i < payload.size(); ++i) payload[i] ^= mask[i % 4];
    at += header + 4 + length;
    if (opcode == 8) {  // close: answer and go
      Enqueue(c, {EncodeFrame(8, payload.data(), std::min<size_t>(payload.size(), 2)), false});
      c.closing = true;
      break;
    }
    if (opcode == 9) {
      Enqueue(c, {EncodeFrame(10, payload.data(), payload.size()), false});
      continue;
    }
    if (opcode == 10) continue;
    if (opcode == 0) {
      if (c.message_opcode == 0) return fail(1002);  // a continuation of nothing
    } else if (opcode == 1 || opcode == 2) {
      if (c.message_opcode != 0) return fail(1002);  // a new message inside a fragmented one
      c.message_opcode = opcode;
      c.message.clear();
    } else {
      return fail(1002);
    }
    if (c.message.size() + payload.size() > options_.max_client_message_bytes) return fail(1009);
    c.message.insert(c.message.end(), payload.begin(), payload.end());
    if (!fin) continue;
    if (c.message_opcode == 1 && handlers_.on_text) {
      std::string text(c.message.begin(), c.message.end());
      calls.push_back([this, id, text = std::move(text)] { handlers_.on_text(id, text); });
    }
    c.message_opcode = 0;
    c.message.clear();
  }
  c.in.erase(c.in.begin(), c.in.begin() + static_cast<std::ptrdiff_t>(at));
  return true;
}

bool WebSocketServer::Write(Connection& c) {
  while (true) {
    if (c.current_offset == c.current.bytes.size()) {
      if (!c.current.bytes.empty()) ++c.stats.sent_frames;
      c.current = Frame{};
      c.current_offset = 0;
      if (c.queue.empty()) return !c.closing;  // a closing connection ends once everything is out
      c.current = std::move(c.queue.front());
      c.queue.pop_front();
      c.queued_bytes -= c.current.bytes.size();
      c.queued_droppable -= c.current.droppable;
    }
    const ssize_t n = ::send(c.fd, c.current.bytes.data() + c.current_offset, c.current.bytes.size() - c.current_offset,
                             MSG_NOSIGNAL);
    if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
    c.current_offset += static_cast<size_t>(n);
  }
}

}  // namespace ddslam::bridge
