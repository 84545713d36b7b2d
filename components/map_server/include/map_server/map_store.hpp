#pragma once
// The map server's core, free of DDS: the served map and its SLAM session, the check a map of another
// session must pass, and the saves (nav2 map files through grid::SaveMap, which never leaves a torn
// file). A map names its session by its start (OccupancyGrid info.map_load_time).
#include <optional>
#include <string>

#include "grid/map_io.hpp"
#include "keys/key_set.hpp"

namespace ddslam::map_server {

// A map of a newer SLAM session than the served one: replace the served map (archived first) or keep it.
enum class NewSession { kReplace, kKeep };

// How the store saves and judges sessions (the map_server.* keys).
struct StorePolicy {
  NewSession on_new_session = NewSession::kReplace;
  std::string save_prefix;  // periodic, shutdown and archive saves go here ("": on request only)
  grid::MapMode mode = grid::MapMode::kTrinary;
  double occupied_thresh = 0.65;
  double free_thresh = 0.25;
};

// save_prefix, mode, occupied_thresh, free_thresh, on_new_session (at the section's top level).
const keys::KeySet<StorePolicy>& StoreKeys();

// One map as served: its cells, stamp and session start.
struct ServedMap {
  grid::OccupancyMap map;
  double stamp_s = 0;
  double session_s = 0;
  bool from_file = false;  // loaded from a file: any SLAM session replaces it
};

// What became of an offered map.
enum class Offered {
  kServed,        // served now: the first map, the same session's newer map, or one replacing a file's
  kSame,          // the served map itself (the server's own republication coming back): nothing changes
  kOlderSession,  // dropped: its session started before the served one's
  kKeptServed,    // dropped: a newer session, and on_new_session is keep
  kNewSession,    // served: a newer session replaced the served map (archived first with a save prefix)
};

// "20261215-154125": a session start as UTC text, for logs and file names.
std::string SessionName(double start_s);

// The newest map and what may replace it.
class MapStore {
 public:
  explicit MapStore(StorePolicy policy) : policy_(std::move(policy)) {}

  // Judges `offer` against the served map and serves it when it passes. With kNewSession,
  // `archive_note` (if given) says where the replaced map went: PREFIX-session-<start>, or why not.
  Offered Offer(ServedMap offer, std::string* archive_note = nullptr);
  const std::optional<ServedMap>& served() const { return served_; }

  // The served map saved to PREFIX.yaml + PREFIX.pgm; throws grid::MapIoError, also with no map yet.
  grid::SavedMapFiles Save(const std::string& prefix, grid::MapMode mode) const;
  // The configured save (periodic, at shutdown): nullopt with no save prefix or no map yet.
  std::optional<grid::SavedMapFiles> SaveConfigured() const;

 private:
  bool SameAsServed(const ServedMap& offer) const;
  std::string Archive() const;

  StorePolicy policy_;
  std::optional<ServedMap> served_;
};

}  // namespace ddslam::map_server
