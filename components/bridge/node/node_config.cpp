// The one place the bridge parameters are read from configuration.
#include "node_config.hpp"

#include <arpa/inet.h>

#include "common/component.hpp"

namespace ddslam::bridge {

NodeConfig LoadNodeConfig(const ConfigTree& tree) {
  NodeConfig c;
  const ConfigSection s(tree, "bridge");
  s.Get("address", c.address);
  in_addr parsed{};
  if (inet_pton(AF_INET, c.address.c_str(), &parsed) != 1)
    s.Fail("address", "expected an IPv4 address such as 0.0.0.0");
  s.Get("port", c.port, int64_t{0}, int64_t{65535});
  s.Get("name", c.name);
  s.Get("topics", c.topics);
  for (const auto& t : c.topics)
    if (t.empty() || t.front() != '/') s.Fail("topics", "'" + t + "' is not an absolute topic name");
  s.Get("max_clients", c.max_clients, int64_t{1}, int64_t{1024});
  s.Get("queue_messages", c.queue_messages, int64_t{1}, int64_t{1000000});
  s.Get("queue_megabytes", c.queue_megabytes, 0.01, 4096.0);
  s.Get("web_page", c.web_page);
  s.Get("discovery_period_s", c.discovery_period_s, 0.01, 60.0);
  return c;
}

}  // namespace ddslam::bridge
