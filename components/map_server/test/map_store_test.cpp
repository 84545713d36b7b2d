// The map server's core: which offered maps are served, what a newer session does to the served
// map (archived, or kept with on_new_session: keep), and the saves, with real files.
#include "map_server/map_store.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "temp_files.hpp"

namespace ddslam::map_server {
namespace {

// A 4 x 3 map whose cells all hold `value` (0 free, 100 occupied, -1 unknown).
ServedMap MapOf(int8_t value, double stamp_s, double session_s) {
  ServedMap m;
  m.map.resolution_m = 0.1;
  m.map.width = 4;
  m.map.height = 3;
  m.map.data.assign(12, value);
  m.stamp_s = stamp_s;
  m.session_s = session_s;
  return m;
}

std::string TempDir(const std::string& name) { return ddslam::test_files::TempSubdir("map_store_" + name); }

bool Exists(const std::string& path) { return std::ifstream(path).good(); }

TEST(MapStore, TheSameSessionsNewerMapsAreServedAndTheServedMapItselfChangesNothing) {
  MapStore store{StorePolicy{}};
  EXPECT_EQ(store.Offer(MapOf(0, 10, 1)), Offered::kServed);
  EXPECT_EQ(store.Offer(MapOf(0, 10, 1)), Offered::kSame);
  EXPECT_EQ(store.Offer(MapOf(100, 15, 1)), Offered::kServed);
  ASSERT_TRUE(store.served().has_value());
  EXPECT_EQ(store.served()->map.data.front(), 100);
}

TEST(MapStore, AnOlderSessionIsDroppedANewerOneReplacesTheServedMapAfterArchivingIt) {
  StorePolicy policy;
  policy.save_prefix = TempDir("archive") + "/map";
  MapStore store(policy);
  store.Offer(MapOf(100, 20, 1765813285));  // 2025-12-15 15:41:25 UTC
  EXPECT_EQ(store.Offer(MapOf(0, 30, 1000)), Offered::kOlderSession);
  std::string note;
  EXPECT_EQ(store.Offer(MapOf(0, 40, 1765900000), &note), Offered::kNewSession);
  const std::string archive = policy.save_prefix + "-session-20251215-154125.yaml";
  EXPECT_EQ(note, "it was saved to " + archive);
  EXPECT_TRUE(Exists(archive));
  EXPECT_EQ(store.served()->session_s, 1765900000);
}

TEST(MapStore, KeepServesTheOldSessionAndAFilesMapGivesWayToAnySession) {
  StorePolicy policy;
  policy.on_new_session = NewSession::kKeep;
  MapStore store(policy);
  store.Offer(MapOf(100, 20, 5));
  EXPECT_EQ(store.Offer(MapOf(0, 30, 9)), Offered::kKeptServed);
  EXPECT_EQ(store.served()->session_s, 5);
  MapStore from_file(policy);
  ServedMap loaded = MapOf(100, 1, 1);
  loaded.from_file = true;
  from_file.Offer(loaded);
  EXPECT_EQ(from_file.Offer(MapOf(0, 30, 0.5)), Offered::kServed);  // even an older session's
}

TEST(MapStore, ANewSessionWithoutASavePrefixSaysTheOldMapWasNotSaved) {
  MapStore store{StorePolicy{}};
  store.Offer(MapOf(100, 20, 5));
  std::string note;
  EXPECT_EQ(store.Offer(MapOf(0, 30, 9), &note), Offered::kNewSession);
  EXPECT_EQ(note, "it was not saved (map_server.save_prefix is empty)");
}

TEST(MapStore, SavesNeedAMapAndTheConfiguredOneAPrefix) {
  MapStore empty{StorePolicy{}};
  EXPECT_THROW(empty.Save(TempDir("none") + "/map", grid::MapMode::kTrinary), grid::MapIoError);
  EXPECT_FALSE(empty.SaveConfigured().has_value());
  StorePolicy policy;
  policy.save_prefix = TempDir("configured") + "/map";
  MapStore store(policy);
  EXPECT_FALSE(store.SaveConfigured().has_value());  // no map yet
  store.Offer(MapOf(100, 20, 5));
  const auto files = store.SaveConfigured();
  ASSERT_TRUE(files.has_value());
  EXPECT_EQ(files->yaml_path, policy.save_prefix + ".yaml");
  EXPECT_TRUE(Exists(files->image_path));
  const grid::OccupancyMap back = grid::LoadMap(files->yaml_path);
  EXPECT_EQ(back.width, 4);
  EXPECT_EQ(back.data.front(), 100);
}

TEST(SessionName, IsTheStartInUtc) { EXPECT_EQ(SessionName(1765813285), "20251215-154125"); }

}  // namespace
}  // namespace ddslam::map_server
