// The served map, the session check and the saves (see map_store.hpp).
#include "map_server/map_store.hpp"

#include <ctime>

namespace ddslam::map_server {

const keys::KeySet<StorePolicy>& StoreKeys() {
  using P = StorePolicy;
  using keys::Range;
  static const auto keys =
      keys::KeySet<P>()
          .Text("save_prefix", &P::save_prefix,
                "PREFIX(.yaml, .pgm) of periodic and shutdown saves (\"\": on request only).")
          .Choice(
              "mode", &P::mode,
              {{"trinary", grid::MapMode::kTrinary}, {"scale", grid::MapMode::kScale}, {"raw", grid::MapMode::kRaw}},
              "How saved maps encode cells (a request may name its own; nav2's modes).")
          .Number("occupied_thresh", &P::occupied_thresh, Range::Closed(0.0, 1.0), "",
                  "Cells at least this likely occupied are saved occupied.")
          .Number("free_thresh", &P::free_thresh, Range::Closed(0.0, 1.0), "",
                  "Cells at most this likely occupied are saved free (docs/map_server.md).")
          .Choice(
              "on_new_session", &P::on_new_session, {{"replace", NewSession::kReplace}, {"keep", NewSession::kKeep}},
              "A map of a newer SLAM session: replace (the served map saved to PREFIX-session-START first) or keep.")
          .Require("free_thresh", "must be less than occupied_thresh",
                   [](const P& p) { return p.free_thresh < p.occupied_thresh; });
  return keys;
}

std::string SessionName(double start_s) {
  const std::time_t t = static_cast<std::time_t>(start_s);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%d-%H%M%S", &utc);
  return text;
}

bool MapStore::SameAsServed(const ServedMap& offer) const {
  const grid::OccupancyMap& a = served_->map;
  const grid::OccupancyMap& b = offer.map;
  return served_->stamp_s == offer.stamp_s && a.width == b.width && a.height == b.height &&
         a.resolution_m == b.resolution_m && a.data == b.data;
}

std::string MapStore::Archive() const {
  if (policy_.save_prefix.empty()) return "it was not saved (map_server.save_prefix is empty)";
  try {
    return "it was saved to " +
           Save(policy_.save_prefix + "-session-" + SessionName(served_->session_s), policy_.mode).yaml_path;
  } catch (const grid::MapIoError& e) {
    return std::string("saving it failed: ") + e.what();
  }
}

Offered MapStore::Offer(ServedMap offer, std::string* archive_note) {
  Offered verdict = Offered::kServed;
  if (served_) {
    if (SameAsServed(offer)) return Offered::kSame;
    if (!served_->from_file && offer.session_s != served_->session_s) {
      if (offer.session_s < served_->session_s) return Offered::kOlderSession;
      if (policy_.on_new_session == NewSession::kKeep) return Offered::kKeptServed;
      const std::string note = Archive();
      if (archive_note != nullptr) *archive_note = note;
      verdict = Offered::kNewSession;
    }
  }
  served_ = std::move(offer);
  return verdict;
}

grid::SavedMapFiles MapStore::Save(const std::string& prefix, grid::MapMode mode) const {
  if (!served_) throw grid::MapIoError("no map received yet");
  return grid::SaveMap(served_->map, prefix, mode, policy_.occupied_thresh, policy_.free_thresh);
}

std::optional<grid::SavedMapFiles> MapStore::SaveConfigured() const {
  if (policy_.save_prefix.empty() || !served_) return std::nullopt;
  return Save(policy_.save_prefix, policy_.mode);
}

}  // namespace ddslam::map_server
