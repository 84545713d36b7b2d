// rosbag2 directories, MCAP files and sqlite3 files behind BagReader (see bag_reader.hpp).
#include "rosbag/bag_reader.hpp"

#include <sqlite3.h>
#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <cstring>
#include <fstream>
#include <map>

#include "rosbag/ros1_bag.hpp"

namespace ddslam::rosbag {
namespace {

bool IsDirectory(const std::string& path) {
  struct stat info {};
  return stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

bool IsSqliteFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[16] = {};
  return in.read(magic, sizeof magic) && std::memcmp(magic, "SQLite format 3", 16) == 0;
}

// An MCAP file: topics are its channels, their types the schema names.
class McapBag : public BagReader {
 public:
  McapBag(const std::string& path, const BagOptions& options) : reader_(path) {
    reader_.set_allow_truncated(options.allow_truncated);
    if (reader_.profile() != "ros2" && !reader_.profile().empty())
      throw BagError(path + ": profile '" + reader_.profile() + "': expected ros2 (a rosbag2 recording)");
  }
  std::optional<BagMessage> Next() override {
    std::optional<McapMessage> m = reader_.Next();
    if (!m) return std::nullopt;
    return BagMessage{TopicOf(m->channel_id), static_cast<int64_t>(m->log_time_ns), std::move(m->data)};
  }
  std::vector<const BagTopic*> Topics() const override {
    std::vector<const BagTopic*> out;
    for (const auto& [id, topic] : topics_) out.push_back(topic.get());
    return out;
  }
  std::string Notes() const override {
    return reader_.truncated() ? reader_.path() + ": the file is cut off (no footer); read up to its last whole record"
                               : "";
  }

 private:
  const BagTopic* TopicOf(uint16_t channel_id) {
    auto& slot = topics_[channel_id];
    if (!slot) {
      const mcap::Channel* c = reader_.FindChannel(channel_id);  // the reader checked it exists
      const mcap::Schema* s = c != nullptr ? reader_.FindSchema(c->schema_id) : nullptr;
      slot = std::make_unique<BagTopic>();
      slot->name = c->topic;
      slot->type = s != nullptr ? s->name : "";
      slot->serialization_format = c->message_encoding;
      const auto qos = c->metadata.find("offered_qos_profiles");
      if (qos != c->metadata.end()) slot->offered_qos_profiles = qos->second;
      slot->qos = ParseOfferedQos(slot->offered_qos_profiles);
    }
    return slot.get();
  }
  McapReader reader_;
  std::map<uint16_t, std::unique_ptr<BagTopic>> topics_;
};

// A rosbag2 sqlite3 file (Foxy..Jazzy): the topics table, then messages by timestamp.
class SqliteBag : public BagReader {
 public:
  explicit SqliteBag(const std::string& path) : path_(path) {
    // A constructor that throws runs no destructor: what it opened is closed here (the fuzzer found the
    // leak with a file that is only sqlite's 16-byte header).
    try {
      Open();
    } catch (...) {
      Finalize();
      sqlite3_close(db_);
      throw;
    }
  }
  ~SqliteBag() override {
    Finalize();
    sqlite3_close(db_);
  }
  std::optional<BagMessage> Next() override;
  std::vector<const BagTopic*> Topics() const override;
  std::string Notes() const override { return ""; }

 private:
  // Opens the file and reads the topics table; the messages statement is left prepared.
  void Open() {
    if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) Fail("cannot open");
    bool has_qos = false;
    Prepare("PRAGMA table_info(topics)");
    while (Step()) has_qos = has_qos || Text(1) == "offered_qos_profiles";
    Finalize();
    Prepare(std::string("SELECT id, name, type, serialization_format") + (has_qos ? ", offered_qos_profiles" : "") +
            " FROM topics");
    while (Step()) {
      auto t = std::make_unique<BagTopic>();
      const int64_t id = sqlite3_column_int64(statement_, 0);
      t->name = Text(1);
      t->type = Text(2);
      t->serialization_format = Text(3);
      if (has_qos) t->offered_qos_profiles = Text(4);
      t->qos = ParseOfferedQos(t->offered_qos_profiles);
      topics_[id] = std::move(t);
    }
    Finalize();
    Prepare("SELECT id, topic_id, timestamp, data FROM messages ORDER BY timestamp, id");
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw BagError(path_ + ": " + what + ": " + (db_ != nullptr ? sqlite3_errmsg(db_) : "out of memory"));
  }
  void Prepare(const std::string& sql) {
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK)
      Fail("not a rosbag2 sqlite3 file (" + sql + ")");
  }
  bool Step() {
    if (statement_ == nullptr) return false;
    const int rc = sqlite3_step(statement_);
    if (rc == SQLITE_ROW) return true;
    if (rc != SQLITE_DONE) Fail("reading");
    return false;
  }
  void Finalize() {
    sqlite3_finalize(statement_);
    statement_ = nullptr;
  }
  std::string Text(int column) const {
    const auto* text = sqlite3_column_text(statement_, column);
    return text != nullptr ? reinterpret_cast<const char*>(text) : "";
  }

  std::string path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* statement_ = nullptr;
  std::map<int64_t, std::unique_ptr<BagTopic>> topics_;
};

std::optional<BagMessage> SqliteBag::Next() {
  if (!Step()) {
    Finalize();
    return std::nullopt;
  }
  const int64_t row = sqlite3_column_int64(statement_, 0);
  const int64_t topic_id = sqlite3_column_int64(statement_, 1);
  const auto topic = topics_.find(topic_id);
  if (topic == topics_.end())
    throw BagError(path_ + ": messages row " + std::to_string(row) + ": topic_id " + std::to_string(topic_id) +
                   " is not in the topics table");
  BagMessage m;
  m.topic = topic->second.get();
  m.log_time_ns = sqlite3_column_int64(statement_, 2);
  const auto* blob = static_cast<const uint8_t*>(sqlite3_column_blob(statement_, 3));
  const int size = sqlite3_column_bytes(statement_, 3);
  if (blob != nullptr && size > 0) m.cdr.assign(blob, blob + size);
  return m;
}

std::vector<const BagTopic*> SqliteBag::Topics() const {
  std::vector<const BagTopic*> out;
  for (const auto& [id, topic] : topics_) out.push_back(topic.get());
  return out;
}

std::unique_ptr<BagReader> OpenFile(const std::string& path, const BagOptions& options) {
  if (IsMcapFile(path)) return std::make_unique<McapBag>(path, options);
  if (IsSqliteFile(path)) return std::make_unique<SqliteBag>(path);
  if (IsRos1Bag(path)) return OpenRos1Bag(path, options);
  std::ifstream probe(path);
  if (!probe) throw BagError(path + ": cannot open");
  throw BagError(path + ": neither an MCAP, a sqlite3 nor a ROS 1 bag file");
}

// A bag directory: its files one after the other, as metadata.yaml lists them.
class DirectoryBag : public BagReader {
 public:
  DirectoryBag(const std::string& dir, const BagOptions& options) : options_(options) {
    const std::string metadata = dir + "/metadata.yaml";
    try {
      const YAML::Node root = YAML::LoadFile(metadata);
      const YAML::Node info = root["rosbag2_bagfile_information"];
      if (!info) throw BagError(metadata + ": no rosbag2_bagfile_information key");
      const std::string storage = info["storage_identifier"] ? info["storage_identifier"].as<std::string>() : "";
      if (storage != "mcap" && storage != "sqlite3")
        throw BagError(metadata + ": rosbag2_bagfile_information.storage_identifier '" + storage +
                       "': expected mcap or sqlite3");
      const std::string compression = info["compression_format"] ? info["compression_format"].as<std::string>() : "";
      if (!compression.empty())
        throw BagError(metadata + ": rosbag2_bagfile_information.compression_format '" + compression +
                       "': rosbag2's file/message compression is not supported (MCAP chunk compression is; "
                       "`ros2 bag convert` can write an uncompressed bag)");
      const YAML::Node files = info["relative_file_paths"];
      if (!files || !files.IsSequence() || files.size() == 0)
        throw BagError(metadata + ": rosbag2_bagfile_information.relative_file_paths: expected a list of files");
      for (const auto& f : files) files_.push_back(dir + "/" + f.as<std::string>());
    } catch (const YAML::Exception& e) {
      throw BagError(metadata + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
  }
  // Topics are kept by name across files, so a message's topic outlives the file it came from.
  std::optional<BagMessage> Next() override {
    while (true) {
      if (!current_) {
        if (next_file_ == files_.size()) return std::nullopt;
        current_ = OpenFile(files_[next_file_++], options_);
      }
      if (auto m = current_->Next()) {
        m->topic = Keep(*m->topic);
        return m;
      }
      for (const BagTopic* t : current_->Topics()) Keep(*t);
      notes_ += current_->Notes();
      current_.reset();
    }
  }
  std::vector<const BagTopic*> Topics() const override {
    std::vector<const BagTopic*> out;
    for (const auto& [name, t] : kept_) out.push_back(t.get());
    return out;
  }
  std::string Notes() const override { return notes_ + (current_ ? current_->Notes() : ""); }

 private:
  const BagTopic* Keep(const BagTopic& topic) {
    auto& slot = kept_[topic.name];
    if (!slot) slot = std::make_unique<BagTopic>(topic);
    return slot.get();
  }
  BagOptions options_;
  std::vector<std::string> files_;
  size_t next_file_ = 0;
  std::unique_ptr<BagReader> current_;
  std::map<std::string, std::unique_ptr<BagTopic>> kept_;
  std::string notes_;
};

}  // namespace

bool IsRosbag(const std::string& path) {
  if (IsDirectory(path)) {
    struct stat info {};
    return stat((path + "/metadata.yaml").c_str(), &info) == 0;
  }
  return IsMcapFile(path) || IsSqliteFile(path) || IsRos1Bag(path);
}

std::unique_ptr<BagReader> OpenBag(const std::string& path, const BagOptions& options) {
  if (IsDirectory(path)) {
    struct stat info {};
    if (stat((path + "/metadata.yaml").c_str(), &info) != 0)
      throw BagError(path + ": a directory without metadata.yaml is not a rosbag2 bag");
    return std::make_unique<DirectoryBag>(path, options);
  }
  return OpenFile(path, options);
}

}  // namespace ddslam::rosbag
