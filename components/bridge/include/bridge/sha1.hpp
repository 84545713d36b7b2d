#pragma once
// SHA-1 (FIPS 180-4) and base64 (RFC 4648), as much as the WebSocket handshake needs (RFC 6455 4.2.2:
// Sec-WebSocket-Accept = base64(SHA-1(key + the protocol's GUID))).
#include <array>
#include <cstdint>
#include <string>

namespace ddslam::bridge {

std::array<uint8_t, 20> Sha1(const std::string& data);
std::string Base64(const uint8_t* data, size_t size);
// The Sec-WebSocket-Accept value for a client's Sec-WebSocket-Key.
std::string WebSocketAccept(const std::string& key);

}  // namespace ddslam::bridge
