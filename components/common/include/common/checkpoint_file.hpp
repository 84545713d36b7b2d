#pragma once
// Checkpoint files of the SLAM backends: a versioned, checksummed, compressed binary envelope,
// written atomically (temporary file, fsync, rename, fsync of the directory), so a crash or power
// loss mid-write leaves the previous checkpoint whole. Readers check every size against the bytes
// that are there before allocating, and name the file in every error.
//
// Envelope (little-endian): "DDSLAMCK" | u32 format version | u32 kind length | kind bytes |
//   u64 payload length | u64 compressed length | u32 CRC-32 of the payload | zlib(payload).
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "common/config.hpp"
#include "grid/geometry.hpp"
#include "keys/key_set.hpp"

namespace ddslam {

// A checkpoint that cannot be written or read; the message names the file.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Appends plain values, strings and vectors of plain values to a byte buffer.
class ByteWriter {
 public:
  ByteWriter() = default;
  // Writes into `buffer` (emptied, its capacity kept): a recycled buffer is not faulted in again.
  explicit ByteWriter(std::vector<uint8_t> buffer) : bytes_(std::move(buffer)) { bytes_.clear(); }
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const uint8_t*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void PutString(const std::string& s) {
    Put<uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  template <typename T>
  void PutVector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    Put<uint64_t>(v.size());
    const auto* p = reinterpret_cast<const uint8_t*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(T));
  }
  // Room for `more` bytes, so a large payload is copied once, not regrown.
  void Reserve(size_t more) { bytes_.reserve(bytes_.size() + more); }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

// Reads what a ByteWriter wrote; a read past the end throws CheckpointError naming `source`.
class ByteReader {
 public:
  ByteReader(const std::vector<uint8_t>& bytes, std::string source) : bytes_(bytes), source_(std::move(source)) {}

  template <typename T>
  T Get(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    Need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  std::string GetString(const char* what) {
    const uint64_t n = Get<uint64_t>(what);
    Need(n, what);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + offset_), n);
    offset_ += n;
    return s;
  }
  // A vector of `T`; its element count is checked against the bytes left before any allocation.
  template <typename T>
  std::vector<T> GetVector(const char* what) {
    static_assert(std::is_trivially_copyable_v<T>);
    const uint64_t n = Get<uint64_t>(what);
    if (n > (bytes_.size() - offset_) / sizeof(T)) Fail(what, "claims " + std::to_string(n) + " elements");
    std::vector<T> v(n);
    std::memcpy(v.data(), bytes_.data() + offset_, n * sizeof(T));
    offset_ += n * sizeof(T);
    return v;
  }
  bool AtEnd() const { return offset_ == bytes_.size(); }
  size_t remaining() const { return bytes_.size() - offset_; }
  [[noreturn]] void Fail(const char* what, const std::string& problem) const;

 private:
  void Need(uint64_t n, const char* what) const {
    if (n > bytes_.size() - offset_) Fail(what, "truncated");
  }

  const std::vector<uint8_t>& bytes_;
  std::string source_;
  size_t offset_ = 0;
};

// One pose of a published trajectory.
struct TrajectoryPoint {
  double stamp_s = 0;
  grid::Pose2 pose;
};

// Poses and trajectories in a payload; GetPose fails on a value that is not finite.
void PutPose(ByteWriter& w, const grid::Pose2& pose);
grid::Pose2 GetPose(ByteReader& r, const char* what);
void PutTrajectory(ByteWriter& w, const std::vector<TrajectoryPoint>& trajectory);
std::vector<TrajectoryPoint> GetTrajectory(ByteReader& r);

// Writes `payload` as a checkpoint of `kind` to `path` atomically (throws CheckpointError);
// `scratch` (optional) holds the compressed bytes and keeps its capacity for the next write.
void WriteCheckpointFile(const std::string& path, const std::string& kind, const std::vector<uint8_t>& payload,
                         std::vector<uint8_t>* scratch = nullptr);
// The payload of the checkpoint at `path`; throws CheckpointError when it is missing, of another
// kind or format version, truncated, or its checksum does not match.
std::vector<uint8_t> ReadCheckpointFile(const std::string& path, const std::string& kind);
bool FileExists(const std::string& path);

// Writes checkpoints on a thread of its own so the caller (a 40 Hz callback) never waits for the
// disk. Submit hands over a payload (the newest replaces one not yet written) and optionally what to
// do once it is on disk (publish the map it holds, so no one ever has a map newer than the
// checkpoint); Flush writes what is pending and waits.
class CheckpointWriter {
 public:
  CheckpointWriter(std::string path, std::string kind);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  // `after_write` runs on the writer's thread once this payload (or a newer one) is written, or
  // its write failed (logged).
  void Submit(std::vector<uint8_t> payload, std::function<void()> after_write = {});
  void Flush();
  // The buffer of the last payload written (emptied, capacity kept; empty at first): encode the next
  // checkpoint into it, so a 100 MB map costs a copy, not fresh pages (measured: 7 ms instead of
  // 350 ms for 96 MB here).
  std::vector<uint8_t> TakeSpare();
  const std::string& path() const { return path_; }
  size_t written() const;

 private:
  void Loop();

  std::string path_, kind_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::optional<std::vector<uint8_t>> pending_;
  std::vector<std::function<void()>> after_write_;
  std::vector<uint8_t> spare_, compressed_;
  bool busy_ = false, stop_ = false;
  size_t written_ = 0;
  std::thread thread_;
};

// How a backend checkpoints and resumes (the `<backend>.checkpoint.*` and `<backend>.resume.*` keys).
struct CheckpointConfig {
  std::string dir;          // checkpoints are written to DIR/<backend>.ckpt ("": off)
  double period_s = 5.0;    // wall-clock seconds between checkpoints (when something changed)
  std::string resume_from;  // DIR of a checkpoint to start from ("": a new session)
  // session: continue a saved session: the robot starts at the session's last pose, odometry is
  //   anchored anew, a missing checkpoint is an error.
  // respawn: the same run goes on after a crash: odometry kept running, so the pose continues by the
  //   odometry moved since the checkpoint; no checkpoint yet means a new session (with a warning).
  enum class ResumeMode { kSession, kRespawn } resume_mode = ResumeMode::kSession;

  std::string CheckpointPath(const std::string& backend) const { return dir + "/" + backend + ".ckpt"; }
  std::string ResumePath(const std::string& backend) const { return resume_from + "/" + backend + ".ckpt"; }
};

// Logs that a respawned backend found no checkpoint yet and starts a new session.
void WarnNoCheckpointYet(const std::string& path);

// The checkpoint `backend` resumes from per `config`, decoded by `decode(payload, path)`: nullopt
// when there is none to resume (no resume.from; respawn mode before the first checkpoint, with a
// warning). Throws CheckpointError naming `<backend>.resume.from` and the file when a session's
// checkpoint is missing or a checkpoint is damaged, and when the session's map frame is not
// `map_frame` (Checkpoint has a `map_frame` member).
template <typename Checkpoint, typename Decode>
std::optional<Checkpoint> ReadResumeCheckpoint(const CheckpointConfig& config, const std::string& backend,
                                               const std::string& map_frame, Decode decode) {
  if (config.resume_from.empty()) return std::nullopt;
  const std::string path = config.ResumePath(backend);
  const std::string key = backend + ".resume.from: ";
  if (!FileExists(path)) {
    if (config.resume_mode == CheckpointConfig::ResumeMode::kRespawn) {
      WarnNoCheckpointYet(path);
      return std::nullopt;
    }
    throw CheckpointError(key + "no checkpoint at " + path);
  }
  Checkpoint state;
  try {
    state = decode(ReadCheckpointFile(path, backend), path);
  } catch (const CheckpointError& e) {
    throw CheckpointError(key + e.what());
  }
  if (state.map_frame != map_frame) {
    throw CheckpointError(path + ": the session's map frame is '" + state.map_frame + "', " + backend +
                          ".map_frame is '" + map_frame + "'");
  }
  return state;
}
// `checkpoint.dir`, `checkpoint.period_s`, `resume.from` and `resume.mode`, declared once for both backends.
const keys::KeySet<CheckpointConfig>& CheckpointKeys();

}  // namespace ddslam
