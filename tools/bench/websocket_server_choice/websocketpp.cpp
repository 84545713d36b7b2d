// The same probe on websocketpp 0.8 + standalone asio (Debian libwebsocketpp-dev, libasio-dev).
//   websocketpp PORT COUNT BYTES
#define ASIO_STANDALONE
#include <cstdio>
#include <cstdlib>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

using Server = websocketpp::server<websocketpp::config::asio>;

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  const int count = std::atoi(argv[2]);
  const size_t bytes = static_cast<size_t>(std::atol(argv[3]));
  Server server;
  server.clear_access_channels(websocketpp::log::alevel::all);
  server.init_asio();
  server.set_validate_handler([&](websocketpp::connection_hdl hdl) {
    auto con = server.get_con_from_hdl(hdl);
    for (const auto& p : con->get_requested_subprotocols()) {
      if (p == "foxglove.websocket.v1") con->select_subprotocol(p);
    }
    return true;
  });
  server.set_open_handler([&](websocketpp::connection_hdl hdl) {
    for (int i = 0; i < count; ++i) {
      const std::string payload(bytes, static_cast<char>(i));
      server.send(hdl, payload, websocketpp::frame::opcode::binary);
    }
  });
  server.set_close_handler([&](websocketpp::connection_hdl) {
    server.stop_listening();
    server.stop();
  });
  server.set_reuse_addr(true);
  server.listen(static_cast<uint16_t>(std::atoi(argv[1])));
  server.start_accept();
  std::printf("listening\n");
  std::fflush(stdout);
  server.run();
}
