// The map_server process's keys: topics, saving, the map's thresholds (docs/map_server.md).
#include "node_config.hpp"

#include "common/key_loader.hpp"
#include "runtime/component.hpp"

namespace ddslam::map_server {

const ProcessInfo<NodeConfig> kProcess{"map_server", "Keeps the newest /map latched, saves and loads nav2 map files.",
                                       &LoadNodeConfig, &NodeKeys};

const keys::KeySet<NodeConfig>& NodeKeys() {
  using N = NodeConfig;
  using keys::Range;
  static const auto keys =
      keys::KeySet<N>()
          .Text("input_topic", &N::input_topic, "The SLAM backend's map.", TopicKind())
          .Text("output_topic", &N::output_topic, "Republished latched (the same topic: late joiners get it at once).",
                TopicKind())
          .Text("frame_id", &N::frame_id, "The frame of a map loaded from a file.", FrameKind())
          .Text("load_map_yaml", &N::load_map_yaml, "A nav2 map.yaml to publish at start (\"\": none).")
          .Flag("save_on_shutdown", &N::save_on_shutdown, "Save to save_prefix at shutdown.")
          .Number("save_period_s", &N::save_period_s, Range::Closed(0.0, 1e6), "s",
                  "Wall-clock period of saves to save_prefix (0: off).")
          .Include(&N::store, StoreKeys())
          .Text("request_topic", &N::request_topic, "Save requests (nav2's map_saver, over DDS).", TopicKind())
          .Text("response_topic", &N::response_topic, "Save responses.", TopicKind())
          .Require("save_period_s", "needs save_prefix",
                   [](const N& c) { return c.save_period_s == 0 || !c.store.save_prefix.empty(); });
  return keys;
}

NodeConfig LoadNodeConfig(const ConfigTree& tree) { return LoadKeys(NodeKeys(), tree, "map_server"); }

}  // namespace ddslam::map_server
