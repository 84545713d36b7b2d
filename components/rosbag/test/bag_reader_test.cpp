// rosbag2 bags: sqlite3 files with Humble's and Foxy's tables, directories with metadata.yaml and
// split MCAP files, the offered QoS in both spellings, and the errors that name file and row or key.
#include "rosbag/bag_reader.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include "rosbag/mcap_writer.hpp"

namespace ddslam::rosbag {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/" + std::to_string(::getpid()) + "_" + name;
}

void Exec(sqlite3* db, const std::string& sql) {
  char* error = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK) << (error ? error : "");
}

// A bag as rosbag2's sqlite3 storage writes it (Humble: the topics table has offered_qos_profiles).
std::string WriteSqliteBag(const std::string& name, bool with_qos, bool orphan_message = false) {
  const std::string path = TempPath(name);
  ::unlink(path.c_str());
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  Exec(db, "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL);");
  Exec(db, std::string("CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
                       "serialization_format TEXT NOT NULL") +
               (with_qos ? ",offered_qos_profiles TEXT NOT NULL" : "") + ");");
  Exec(db,
       "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp INTEGER NOT NULL,"
       "data BLOB NOT NULL);");
  const std::string latched = "- history: 3\n  depth: 0\n  reliability: 1\n  durability: 1\n";
  Exec(db, std::string("INSERT INTO topics VALUES(1,'/scan','sensor_msgs/msg/LaserScan','cdr'") +
               (with_qos ? ",'- history: 3\n  depth: 0\n  reliability: 2\n  durability: 2\n'" : "") + ");");
  Exec(db, std::string("INSERT INTO topics VALUES(2,'/tf_static','tf2_msgs/msg/TFMessage','cdr'") +
               (with_qos ? ",'" + latched + "'" : "") + ");");
  // Inserted out of stamp order: the reader returns them by timestamp.
  Exec(db, "INSERT INTO messages VALUES(1,1,300,x'00010000aa');");
  Exec(db, "INSERT INTO messages VALUES(2,2,100,x'00010000bb');");
  Exec(db, "INSERT INTO messages VALUES(3,1,200,x'00010000cc');");
  if (orphan_message) Exec(db, "INSERT INTO messages VALUES(4,9,400,x'00');");
  sqlite3_close(db);
  return path;
}

TEST(SqliteBag, ReadsTopicsWithTheirQosAndMessagesInStampOrder) {
  auto bag = OpenBag(WriteSqliteBag("humble.db3", true));
  std::vector<std::pair<std::string, int64_t>> seen;
  std::vector<uint8_t> last_bytes;
  while (auto m = bag->Next()) {
    seen.emplace_back(m->topic->name, m->log_time_ns);
    last_bytes = m->cdr;
  }
  EXPECT_EQ(seen, (std::vector<std::pair<std::string, int64_t>>{{"/tf_static", 100}, {"/scan", 200}, {"/scan", 300}}));
  EXPECT_EQ(last_bytes, (std::vector<uint8_t>{0, 1, 0, 0, 0xaa}));
  const auto topics = bag->Topics();
  ASSERT_EQ(topics.size(), 2u);
  EXPECT_EQ(topics[0]->type, "sensor_msgs/msg/LaserScan");
  EXPECT_FALSE(topics[0]->qos.reliable);  // Humble's 2 = best effort
  EXPECT_FALSE(topics[0]->qos.transient_local);
  EXPECT_TRUE(topics[1]->qos.reliable);
  EXPECT_TRUE(topics[1]->qos.transient_local);  // Humble's 1 = transient local: latched
}

TEST(SqliteBag, FoxyTablesWithoutQosReadWithDefaults) {
  auto bag = OpenBag(WriteSqliteBag("foxy.db3", false));
  size_t n = 0;
  while (bag->Next()) ++n;
  EXPECT_EQ(n, 3u);
  EXPECT_TRUE(bag->Topics()[0]->qos.reliable);
}

TEST(SqliteBag, AMessageOfAnUnknownTopicNamesItsRow) {
  const std::string path = WriteSqliteBag("orphan.db3", true, true);
  auto bag = OpenBag(path);
  try {
    while (bag->Next()) {
    }
    FAIL() << "an orphan message was accepted";
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": messages row 4: topic_id 9"), std::string::npos) << e.what();
  }
}

TEST(BagDirectory, ReadsSplitMcapFilesInTheOrderMetadataListsThem) {
  const std::string dir = TempPath("split_bag");
  ::mkdir(dir.c_str(), 0755);
  for (int part = 0; part < 2; ++part) {
    McapWriter writer(dir + "/split_" + std::to_string(part) + ".mcap");
    const uint16_t schema = writer.AddSchema("nav_msgs/msg/Odometry", "ros2msg", {});
    const uint16_t channel =
        writer.AddChannel(schema, "/odom", "cdr", {{"offered_qos_profiles", OfferedQosYaml({}, 10)}});
    for (int i = 0; i < 5; ++i) {
      const uint8_t byte = static_cast<uint8_t>(part * 5 + i);
      writer.Write(channel, 10 * byte, 10 * byte, &byte, 1);
    }
  }
  std::ofstream(dir + "/metadata.yaml") << "rosbag2_bagfile_information:\n  version: 9\n  storage_identifier: mcap\n"
                                           "  relative_file_paths:\n    - split_0.mcap\n    - split_1.mcap\n";
  EXPECT_TRUE(IsRosbag(dir));
  auto bag = OpenBag(dir);
  std::vector<uint8_t> order;
  const BagTopic* first_topic = nullptr;
  while (auto m = bag->Next()) {
    order.push_back(m->cdr.at(0));
    if (!first_topic) first_topic = m->topic;
    EXPECT_EQ(m->topic, first_topic);  // one topic across files, still valid after the first file closed
    EXPECT_EQ(m->topic->type, "nav_msgs/msg/Odometry");
  }
  EXPECT_EQ(order, (std::vector<uint8_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_EQ(bag->Topics().size(), 1u);
}

TEST(BagDirectory, MetadataErrorsNameTheFileAndKey) {
  const std::string dir = TempPath("bad_bag");
  ::mkdir(dir.c_str(), 0755);
  std::ofstream(dir + "/metadata.yaml") << "rosbag2_bagfile_information:\n  storage_identifier: leveldb\n";
  try {
    OpenBag(dir);
    FAIL() << "an unknown storage was accepted";
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/metadata.yaml: rosbag2_bagfile_information.storage_identifier"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(dir + "/metadata.yaml") << "rosbag2_bagfile_information: [unclosed\n";
  EXPECT_THROW(OpenBag(dir), BagError);
  const std::string empty = TempPath("empty_dir");
  ::mkdir(empty.c_str(), 0755);
  EXPECT_FALSE(IsRosbag(empty));
  EXPECT_THROW(OpenBag(empty), BagError);
  EXPECT_THROW(OpenBag(TempPath("missing.mcap")), BagError);
}

TEST(OfferedQos, ReadsJazzyNamesHumbleNumbersAndWhatItWrites) {
  EXPECT_TRUE(ParseOfferedQos("- reliability: reliable\n  durability: transient_local\n").transient_local);
  EXPECT_FALSE(ParseOfferedQos("- reliability: best_effort\n  durability: volatile\n").reliable);
  EXPECT_TRUE(ParseOfferedQos("").reliable);
  EXPECT_TRUE(ParseOfferedQos("[: not yaml").reliable);
  const RecordedQos latched{true, true};
  const RecordedQos back = ParseOfferedQos(OfferedQosYaml(latched, 1));
  EXPECT_TRUE(back.reliable);
  EXPECT_TRUE(back.transient_local);
  EXPECT_FALSE(ParseOfferedQos(OfferedQosYaml({false, false}, 5)).reliable);
}

}  // namespace
}  // namespace ddslam::rosbag
