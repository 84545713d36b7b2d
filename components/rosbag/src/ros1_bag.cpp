// ROS 1 bag files behind BagReader (see ros1_bag.hpp). The layout (format 2.0): "#ROSBAG V2.0\n",
// the bag header record (index_pos, conn_count, chunk_count; padded to 4096 bytes), then chunks,
// each followed by one index data record per connection in it, then at index_pos the connection
// records and the chunk info records.
#include "rosbag/ros1_bag.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>

#include "ros1_records.hpp"
#include "rosbag/chunk_codec.hpp"
#include "rosbag/ros1_message.hpp"

namespace ddslam::rosbag {
namespace {

using ros1::Op;
using ros1::Record;

constexpr uint32_t kMaxRecordHeaderBytes = 64u << 20;  // a connection's definition fits many times
// rosbag closes a chunk at 768 KB; one message larger than that makes a chunk of its own (a 128-ring
// cloud: about 10 MB). A bigger claim is refused before decompressing, so a bz2 bomb cannot grow.
constexpr uint32_t kMaxChunkBytes = 256u << 20;

// One connection: the topic it feeds and how its messages become CDR.
struct Connection {
  BagTopic* topic = nullptr;
  std::string ros1_type;
  std::optional<Ros1Definition> definition;  // nullopt: its messages are left out (see Notes())
};

// A message of the chunk in hand.
struct ChunkMessage {
  uint32_t connection = 0;
  int64_t time_ns = 0;
  uint64_t offset = 0;  // in the uncompressed chunk
  const uint8_t* data = nullptr;
  uint32_t size = 0;
};

// A chunk as the index describes it.
struct ChunkInfo {
  uint64_t position = 0;
  std::map<uint32_t, uint32_t> counts;  // connection -> messages
  std::string where;
};

// The file, read record by record.
class BagFile {
 public:
  explicit BagFile(const std::string& path) : path_(path), in_(path, std::ios::binary) {
    if (!in_) throw BagError(path + ": cannot be opened");
    in_.seekg(0, std::ios::end);
    size_ = static_cast<uint64_t>(in_.tellg());
  }
  uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }

  // The record at `pos`, its bytes kept in `storage`; `next` is set past it.
  Record ReadRecord(uint64_t pos, std::vector<uint8_t>& storage, uint64_t& next) {
    const std::string where = path_ + ": record at offset " + std::to_string(pos);
    uint8_t length[4];
    Read(pos, length, 4, where + ": cut off before its header length");
    const uint32_t header_size = ros1::LoadU32(length);
    if (header_size > kMaxRecordHeaderBytes || header_size > size_ - pos - 4)
      throw BagError(where + ": a header of " + std::to_string(header_size) + " bytes, " +
                     std::to_string(size_ - pos - 4) + " left in the file");
    uint8_t data_length[4];
    Read(pos + 4 + header_size, data_length, 4, where + ": cut off before its data length");
    const uint64_t total = 8ull + header_size + ros1::LoadU32(data_length);
    if (total > size_ - pos)
      throw BagError(where + ": its data runs " + std::to_string(total - (size_ - pos)) +
                     " bytes past the end of the file");
    storage.resize(total);
    Read(pos, storage.data(), total, where + ": cannot be read");
    size_t end = 0;
    Record r = ros1::RecordAt(storage.data(), storage.size(), 0, end, path_ + ": ", pos);
    next = pos + end;
    return r;
  }

  void Read(uint64_t pos, uint8_t* out, uint64_t n, const std::string& error) {
    if (pos > size_ || n > size_ - pos) throw BagError(error);
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(pos));
    if (!in_.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(n))) throw BagError(error);
  }

 private:
  std::string path_;
  std::ifstream in_;
  uint64_t size_ = 0;
};

std::string CodecName(const std::string& compression, const std::string& where) {
  if (compression == "none") return "";
  if (compression == "bz2" || compression == "lz4") return compression;
  throw BagError(where + ": unknown compression '" + compression + "' (a ROS 1 bag's are none, bz2 and lz4)");
}

class Ros1Bag : public BagReader {
 public:
  Ros1Bag(const std::string& path, const BagOptions& options) : file_(path), options_(options) {
    uint8_t magic[ros1::kMagicSize];
    file_.Read(0, magic, ros1::kMagicSize, path + ": shorter than a bag's first line");
    if (std::memcmp(magic, ros1::kMagic, ros1::kMagicSize) != 0) {
      throw BagError(path + ": '" + std::string(reinterpret_cast<char*>(magic), ros1::kMagicSize - 1) +
                     "': not a ROS 1 bag of format 2.0 (rosbag reindex or rosbag fix writes one)");
    }
    std::vector<uint8_t> storage;
    uint64_t next = 0;
    const Record header = file_.ReadRecord(ros1::kMagicSize, storage, next);
    if (header.op() != Op::kBagHeader) throw BagError(header.where + ": the first record is not the bag header");
    first_chunk_at_ = next;
    const uint64_t index_pos = header.U64("index_pos");
    const uint32_t connections = header.U32("conn_count");
    const uint32_t chunks = header.U32("chunk_count");
    if (index_pos != 0 && index_pos >= first_chunk_at_ && index_pos < file_.size()) {
      ReadIndex(index_pos, connections, chunks);
      return;
    }
    const std::string why = index_pos == 0 ? "has no index (its recording was not closed)"
                                           : "names an index at offset " + std::to_string(index_pos) + ", beyond its " +
                                                 std::to_string(file_.size()) + " bytes";
    if (!options_.allow_truncated)
      throw BagError(path + ": the bag " + why + "; --skip-bad-lines reads its chunks in order");
    notes_ += path + ": the bag " + why + ": its chunks were read in order. ";
    sequential_ = true;
    sequential_at_ = first_chunk_at_;
  }

  std::optional<BagMessage> Next() override {
    for (;;) {
      while (next_message_ < messages_.size()) {
        const ChunkMessage& m = messages_[next_message_++];
        const Connection& c = connections_.at(m.connection);
        if (!c.definition) continue;
        BagMessage out{c.topic, m.time_ns, {}};
        try {
          out.cdr = Ros1ToCdr(*c.definition, m.data, m.size);
        } catch (const Ros1Error& e) {
          throw BagError(chunk_where_ + ", message at chunk offset " + std::to_string(m.offset) + " on " +
                         c.topic->name + ": " + e.what());
        }
        return out;
      }
      if (!LoadNextChunk()) return std::nullopt;
    }
  }

  std::vector<const BagTopic*> Topics() const override {
    std::vector<const BagTopic*> out;
    for (const auto& [name, topic] : topics_) out.push_back(topic.get());
    return out;
  }
  std::string Notes() const override { return notes_; }

 private:
  // The connections and chunk infos at index_pos.
  void ReadIndex(uint64_t pos, uint32_t connections, uint32_t chunks) {
    std::vector<uint8_t> storage;
    for (uint32_t i = 0; i < connections; ++i) {
      const Record r = file_.ReadRecord(pos, storage, pos);
      if (r.op() != Op::kConnection)
        throw BagError(r.where + ": bad index: connection " + std::to_string(i + 1) + " of " +
                       std::to_string(connections) + " expected, op " + std::to_string(static_cast<int>(r.op())));
      AddConnection(r);
    }
    for (uint32_t i = 0; i < chunks; ++i) {
      const Record r = file_.ReadRecord(pos, storage, pos);
      if (r.op() != Op::kChunkInfo)
        throw BagError(r.where + ": bad index: chunk info " + std::to_string(i + 1) + " of " + std::to_string(chunks) +
                       " expected, op " + std::to_string(static_cast<int>(r.op())));
      chunk_infos_.push_back(ParseChunkInfo(r));
    }
    std::sort(chunk_infos_.begin(), chunk_infos_.end(),
              [](const ChunkInfo& a, const ChunkInfo& b) { return a.position < b.position; });
  }

  ChunkInfo ParseChunkInfo(const Record& r) {
    if (r.U32("ver") != 1) throw BagError(r.where + ": chunk info version " + std::to_string(r.U32("ver")) + ", not 1");
    ChunkInfo info;
    info.position = r.U64("chunk_pos");
    info.where = r.where;
    const uint32_t count = r.U32("count");
    if (static_cast<uint64_t>(count) * 8 != r.data_size)
      throw BagError(r.where + ": bad index: " + std::to_string(count) + " connections in " +
                     std::to_string(r.data_size) + " bytes of chunk info");
    for (uint32_t i = 0; i < count; ++i) info.counts[ros1::LoadU32(r.data + 8 * i)] = ros1::LoadU32(r.data + 8 * i + 4);
    if (info.position < first_chunk_at_ || info.position >= file_.size())
      throw BagError(r.where + ": bad index: a chunk at offset " + std::to_string(info.position) +
                     ", outside the file's chunks");
    return info;
  }

  void AddConnection(const Record& r) {
    const uint32_t id = r.U32("conn");
    const std::map<std::string, std::string> header =
        ros1::ParseFields(r.data, r.data_size, r.where + " (connection header)");
    const auto get = [&](const char* name) -> std::string {
      const auto it = header.find(name);
      if (it == header.end()) throw BagError(r.where + ": connection " + std::to_string(id) + " has no '" + name + "'");
      return it->second;
    };
    const std::string topic_name = r.Text("topic");
    const std::string type = get("type");
    if (const auto known = connections_.find(id); known != connections_.end()) {
      if (known->second.topic->name != topic_name || known->second.ros1_type != type)
        throw BagError(r.where + ": connection " + std::to_string(id) + " is " + topic_name + " (" + type +
                       ") here and " + known->second.topic->name + " (" + known->second.ros1_type + ") before");
      return;
    }
    Connection c;
    c.ros1_type = type;
    c.topic = TopicFor(topic_name, type, header.count("latching") > 0 && header.at("latching") == "1", r.where);
    c.definition = CheckedDefinition(r.where, topic_name, type, get("md5sum"), get("message_definition"));
    connections_[id] = std::move(c);
  }

  // The connection's definition when it gives its md5sum. A known type with another md5sum is an
  // error; another type that does not parse or agree is left out with a note.
  std::optional<Ros1Definition> CheckedDefinition(const std::string& where, const std::string& topic,
                                                  const std::string& type, const std::string& md5,
                                                  const std::string& text) {
    const auto known = KnownRos1Md5s().find(type);
    std::string why;
    try {
      Ros1Definition d = Ros1Definition::Parse(type, text);
      if (d.Md5() == md5 && (known == KnownRos1Md5s().end() || known->second == md5)) return d;
      why = known != KnownRos1Md5s().end() && known->second != md5
                ? "md5sum " + md5 + ", not ROS 1's " + known->second + " for " + type
                : "its definition's md5 is " + d.Md5() + ", the connection says " + md5;
    } catch (const Ros1Error& e) {
      why = e.what();
    }
    if (known != KnownRos1Md5s().end()) throw BagError(where + ": " + topic + " (" + type + "): " + why);
    notes_ += topic + " (" + type + ") left out: " + why + ". ";
    return std::nullopt;
  }

  BagTopic* TopicFor(const std::string& name, const std::string& ros1_type, bool latched, const std::string& where) {
    std::unique_ptr<BagTopic>& slot = topics_[name];
    const std::string type = Ros2TypeName(ros1_type);
    if (slot) {
      if (slot->type != type)
        throw BagError(where + ": " + name + " carries " + type + " here and " + slot->type + " before");
      slot->qos.transient_local = slot->qos.transient_local || latched;
      return slot.get();
    }
    slot = std::make_unique<BagTopic>();
    slot->name = name;
    slot->type = type;
    slot->serialization_format = "cdr";  // converted from ROS 1's serialization as read
    slot->qos.transient_local = latched;
    return slot.get();
  }

  bool LoadNextChunk() {
    messages_.clear();
    next_message_ = 0;
    if (sequential_) return LoadSequentialChunk();
    if (next_chunk_ >= chunk_infos_.size()) return false;
    const ChunkInfo& info = chunk_infos_[next_chunk_++];
    uint64_t after = 0;
    const Record chunk = file_.ReadRecord(info.position, chunk_record_, after);
    if (chunk.op() != Op::kChunk)
      throw BagError(info.where + ": bad index: offset " + std::to_string(info.position) + " holds op " +
                     std::to_string(static_cast<int>(chunk.op())) + ", not a chunk");
    const std::map<uint32_t, std::vector<std::pair<int64_t, uint64_t>>> seen = ReadChunk(chunk);
    CheckIndexData(after, seen, info);
    return true;
  }

  // Without an index: the next chunk in the file, skipping index data and stopping at the end or
  // at a record cut off there (said in Notes()).
  bool LoadSequentialChunk() {
    while (sequential_at_ < file_.size()) {
      uint64_t after = 0;
      Record r;
      try {
        r = file_.ReadRecord(sequential_at_, chunk_record_, after);
      } catch (const BagError& e) {
        notes_ += std::string(e.what()) + ": read up to there. ";
        sequential_at_ = file_.size();
        return false;
      }
      sequential_at_ = after;
      if (r.op() == Op::kConnection) AddConnection(r);
      if (r.op() != Op::kChunk) continue;
      ReadChunk(r);
      return true;
    }
    return false;
  }

  // Decompresses a chunk and lists its messages; returns each connection's (time, offset) list.
  std::map<uint32_t, std::vector<std::pair<int64_t, uint64_t>>> ReadChunk(const Record& chunk) {
    chunk_where_ = chunk.where;
    const std::string codec = CodecName(chunk.Text("compression"), chunk.where);
    const uint32_t size = chunk.U32("size");
    if (size > kMaxChunkBytes)
      throw BagError(chunk.where + ": a chunk of " + std::to_string(size) + " bytes uncompressed, more than " +
                     std::to_string(kMaxChunkBytes >> 20) + " MiB");
    try {
      Decompress(codec, chunk.data, chunk.data_size, size, chunk_bytes_);
    } catch (const CodecError& e) {
      throw BagError(chunk.where + " (chunk): " + e.what());
    }
    std::map<uint32_t, std::vector<std::pair<int64_t, uint64_t>>> seen;
    const std::string inside = chunk.where + ", in the chunk: ";
    for (size_t pos = 0, next = 0; pos < chunk_bytes_.size(); pos = next) {
      const Record r = ros1::RecordAt(chunk_bytes_.data(), chunk_bytes_.size(), pos, next, inside);
      if (r.op() == Op::kConnection) {
        AddConnection(r);
      } else if (r.op() == Op::kMessageData) {
        const uint32_t id = r.U32("conn");
        if (connections_.count(id) == 0)
          throw BagError(r.where + ": a message of connection " + std::to_string(id) + ", which no record defines");
        messages_.push_back({id, r.TimeNs("time"), pos, r.data, r.data_size});
        seen[id].emplace_back(r.TimeNs("time"), pos);
      } else {
        throw BagError(r.where + ": op " + std::to_string(static_cast<int>(r.op())) + " inside a chunk");
      }
    }
    return seen;
  }

  // The index data records after a chunk must list exactly its messages, as its chunk info counts.
  void CheckIndexData(uint64_t pos, const std::map<uint32_t, std::vector<std::pair<int64_t, uint64_t>>>& seen,
                      const ChunkInfo& info) {
    std::map<uint32_t, uint32_t> indexed;
    std::vector<uint8_t> storage;
    while (pos < file_.size()) {
      uint64_t after = 0;
      const Record r = file_.ReadRecord(pos, storage, after);
      if (r.op() != Op::kIndexData) break;
      pos = after;
      const uint32_t id = r.U32("conn");
      const uint32_t count = r.U32("count");
      if (r.U32("ver") != 1)
        throw BagError(r.where + ": index data version " + std::to_string(r.U32("ver")) + ", not 1");
      if (static_cast<uint64_t>(count) * 12 != r.data_size)
        throw BagError(r.where + ": bad index: " + std::to_string(count) + " entries in " +
                       std::to_string(r.data_size) + " bytes");
      const auto it = seen.find(id);
      const size_t in_chunk = it == seen.end() ? 0 : it->second.size();
      if (in_chunk != count)
        throw BagError(r.where + ": bad index: connection " + std::to_string(id) + " has " + std::to_string(count) +
                       " messages indexed, the chunk holds " + std::to_string(in_chunk));
      for (uint32_t i = 0; i < count; ++i) {
        const int64_t time_ns =
            static_cast<int64_t>(ros1::LoadU32(r.data + 12 * i)) * 1000000000 + ros1::LoadU32(r.data + 12 * i + 4);
        const uint64_t offset = ros1::LoadU32(r.data + 12 * i + 8);
        if (std::find(it->second.begin(), it->second.end(), std::make_pair(time_ns, offset)) == it->second.end())
          throw BagError(r.where + ": bad index: entry " + std::to_string(i) + " (offset " + std::to_string(offset) +
                         ") is no message of connection " + std::to_string(id) + " in the chunk");
      }
      indexed[id] = count;
    }
    for (const auto& [id, messages] : seen) {
      if (indexed.count(id) == 0)
        throw BagError(chunk_where_ + ": bad index: no index data for connection " + std::to_string(id) +
                       " after the chunk");
      const auto counted = info.counts.find(id);
      if (counted == info.counts.end() || counted->second != messages.size())
        throw BagError(info.where + ": bad index: the chunk info counts " +
                       std::to_string(counted == info.counts.end() ? 0 : counted->second) + " messages of connection " +
                       std::to_string(id) + ", the chunk holds " + std::to_string(messages.size()));
    }
  }

  BagFile file_;
  BagOptions options_;
  uint64_t first_chunk_at_ = 0;
  bool sequential_ = false;
  uint64_t sequential_at_ = 0;
  std::vector<ChunkInfo> chunk_infos_;
  size_t next_chunk_ = 0;
  std::map<uint32_t, Connection> connections_;
  std::map<std::string, std::unique_ptr<BagTopic>> topics_;
  std::vector<uint8_t> chunk_record_;  // the compressed chunk as read
  std::vector<uint8_t> chunk_bytes_;   // the chunk uncompressed; messages_ point into it
  std::vector<ChunkMessage> messages_;
  size_t next_message_ = 0;
  std::string chunk_where_;
  std::string notes_;
};

}  // namespace

bool IsRos1Bag(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[9] = {};
  return in.read(magic, sizeof magic) && std::memcmp(magic, "#ROSBAG V", 9) == 0;
}

std::unique_ptr<BagReader> OpenRos1Bag(const std::string& path, const BagOptions& options) {
  return std::make_unique<Ros1Bag>(path, options);
}

}  // namespace ddslam::rosbag
