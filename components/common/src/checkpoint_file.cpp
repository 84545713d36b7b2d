// Checkpoint files (see checkpoint_file.hpp).
#include "common/checkpoint_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cmath>
#include <fstream>
#include <iterator>

#include "common/log.hpp"

namespace ddslam {
namespace {

constexpr char kMagic[8] = {'D', 'D', 'S', 'L', 'A', 'M', 'C', 'K'};
constexpr uint32_t kFormatVersion = 2;  // 2: fastslam's particles carry FastSLAM 2.0's motion covariance and
                                        // their landmarks association ml's label and existence
// Nothing a backend writes comes near this; a larger claim is a corrupt file, not an allocation.
constexpr uint64_t kMaxPayloadBytes = uint64_t{8} << 30;

std::string Errno() { return std::strerror(errno); }

void WriteAll(int fd, const uint8_t* data, size_t size, const std::string& path) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw CheckpointError(path + ": write failed: " + Errno());
    data += n;
    size -= static_cast<size_t>(n);
  }
}

std::string DirectoryOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

void MakeDirectories(const std::string& dir) {
  if (dir.empty() || FileExists(dir)) return;
  MakeDirectories(DirectoryOf(dir));
  if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) {
    throw CheckpointError(dir + ": cannot create the checkpoint directory: " + Errno());
  }
}

}  // namespace

void ByteReader::Fail(const char* what, const std::string& problem) const {
  throw CheckpointError(source_ + ": " + what + " at byte " + std::to_string(offset_) + ": " + problem +
                        " (the checkpoint is corrupt)");
}

void PutPose(ByteWriter& w, const grid::Pose2& pose) {
  w.Put(pose.x_m);
  w.Put(pose.y_m);
  w.Put(pose.yaw_rad);
}

grid::Pose2 GetPose(ByteReader& r, const char* what) {
  grid::Pose2 p;
  p.x_m = r.Get<double>(what);
  p.y_m = r.Get<double>(what);
  p.yaw_rad = r.Get<double>(what);
  if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.yaw_rad)) r.Fail(what, "not finite");
  return p;
}

void PutTrajectory(ByteWriter& w, const std::vector<TrajectoryPoint>& trajectory) {
  w.Put<uint64_t>(trajectory.size());
  for (const TrajectoryPoint& p : trajectory) {
    w.Put(p.stamp_s);
    PutPose(w, p.pose);
  }
}

std::vector<TrajectoryPoint> GetTrajectory(ByteReader& r) {
  const uint64_t points = r.Get<uint64_t>("trajectory length");
  if (points > r.remaining() / 32) r.Fail("trajectory", "claims " + std::to_string(points) + " poses");
  std::vector<TrajectoryPoint> trajectory(points);
  for (TrajectoryPoint& p : trajectory) {
    p.stamp_s = r.Get<double>("trajectory stamp");
    p.pose = GetPose(r, "trajectory pose");
  }
  return trajectory;
}

bool FileExists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

void WriteCheckpointFile(const std::string& path, const std::string& kind, const std::vector<uint8_t>& payload,
                         std::vector<uint8_t>* scratch) {
  uLongf compressed_size = compressBound(payload.size());
  std::vector<uint8_t> local;
  std::vector<uint8_t>& compressed = scratch != nullptr ? *scratch : local;
  compressed.resize(compressed_size);
  if (compress2(compressed.data(), &compressed_size, payload.data(), payload.size(), 1) != Z_OK) {
    throw CheckpointError(path + ": compression failed");
  }
  ByteWriter header;
  for (char c : kMagic) header.Put(c);
  header.Put<uint32_t>(kFormatVersion);
  header.Put<uint32_t>(static_cast<uint32_t>(kind.size()));
  for (char c : kind) header.Put(c);
  header.Put<uint64_t>(payload.size());
  header.Put<uint64_t>(compressed_size);
  header.Put<uint32_t>(static_cast<uint32_t>(crc32(0L, payload.data(), static_cast<uInt>(payload.size()))));

  const std::string dir = DirectoryOf(path);
  MakeDirectories(dir);
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw CheckpointError(temp + ": cannot create: " + Errno());
  try {
    WriteAll(fd, header.bytes().data(), header.bytes().size(), temp);
    WriteAll(fd, compressed.data(), compressed_size, temp);
    if (::fsync(fd) != 0) throw CheckpointError(temp + ": fsync failed: " + Errno());
  } catch (...) {
    ::close(fd);
    ::unlink(temp.c_str());
    throw;
  }
  ::close(fd);
  if (::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = Errno();
    ::unlink(temp.c_str());
    throw CheckpointError(path + ": rename failed: " + why);
  }
  // The rename itself reaches the disk with the directory.
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0) {
    ::fsync(dir_fd);
    ::close(dir_fd);
  }
}

std::vector<uint8_t> ReadCheckpointFile(const std::string& path, const std::string& kind) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CheckpointError(path + ": cannot open: " + Errno());
  const std::vector<uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ByteReader r(file, path);
  for (char c : kMagic) {
    if (r.Get<char>("magic") != c) throw CheckpointError(path + ": not a ddslam checkpoint (bad magic)");
  }
  const uint32_t version = r.Get<uint32_t>("format version");
  if (version != kFormatVersion) {
    throw CheckpointError(path + ": checkpoint format version " + std::to_string(version) + ", this build reads " +
                          std::to_string(kFormatVersion));
  }
  const uint32_t kind_size = r.Get<uint32_t>("kind length");
  if (kind_size > 64) r.Fail("kind", "claims " + std::to_string(kind_size) + " bytes");
  std::string file_kind;
  for (uint32_t i = 0; i < kind_size; ++i) file_kind.push_back(r.Get<char>("kind"));
  if (file_kind != kind) throw CheckpointError(path + ": a " + file_kind + " checkpoint, expected " + kind);
  const uint64_t size = r.Get<uint64_t>("payload length");
  const uint64_t compressed_size = r.Get<uint64_t>("compressed length");
  const uint32_t crc = r.Get<uint32_t>("checksum");
  const size_t header_size = 8 + 4 + 4 + kind_size + 8 + 8 + 4;
  if (compressed_size != file.size() - header_size) {
    throw CheckpointError(path + ": truncated or padded: " + std::to_string(file.size() - header_size) +
                          " bytes of data, the header says " + std::to_string(compressed_size));
  }
  if (size > kMaxPayloadBytes) throw CheckpointError(path + ": claims a payload of " + std::to_string(size) + " bytes");
  std::vector<uint8_t> payload(size);
  uLongf out_size = size;
  if (uncompress(payload.data(), &out_size, file.data() + header_size, compressed_size) != Z_OK || out_size != size) {
    throw CheckpointError(path + ": the compressed data is corrupt");
  }
  if (static_cast<uint32_t>(crc32(0L, payload.data(), static_cast<uInt>(size))) != crc) {
    throw CheckpointError(path + ": checksum mismatch (the checkpoint is corrupt)");
  }
  return payload;
}

CheckpointWriter::CheckpointWriter(std::string path, std::string kind)
    : path_(std::move(path)), kind_(std::move(kind)), thread_([this] { Loop(); }) {}

CheckpointWriter::~CheckpointWriter() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void CheckpointWriter::Submit(std::vector<uint8_t> payload, std::function<void()> after_write) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = std::move(payload);
    if (after_write) after_write_.push_back(std::move(after_write));
  }
  cv_.notify_all();
}

void CheckpointWriter::Flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait(lock, [this] { return !pending_ && !busy_; });
}

std::vector<uint8_t> CheckpointWriter::TakeSpare() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::move(spare_);
}

size_t CheckpointWriter::written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

void CheckpointWriter::Loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait(lock, [this] { return pending_ || stop_; });
    if (!pending_) return;  // stopping with nothing left to write
    std::vector<uint8_t> payload = std::move(*pending_);
    pending_.reset();
    std::vector<std::function<void()>> after_write = std::move(after_write_);
    after_write_.clear();
    busy_ = true;
    lock.unlock();
    bool written = false;
    try {
      WriteCheckpointFile(path_, kind_, payload, &compressed_);
      written = true;
    } catch (const CheckpointError& e) {
      LogError("checkpoint not written: ", e.what());
    }
    for (auto& f : after_write) f();
    lock.lock();
    if (written) ++written_;
    payload.clear();
    spare_ = std::move(payload);
    busy_ = false;
    cv_.notify_all();
  }
}

void WarnNoCheckpointYet(const std::string& path) {
  LogWarn("no checkpoint at ", path, " yet: starting a new session");
}

const keys::KeySet<CheckpointConfig>& CheckpointKeys() {
  using C = CheckpointConfig;
  static const auto keys =
      keys::KeySet<C>()
          .Text("checkpoint.dir", &C::dir,
                "Write DIR/<backend>.ckpt (atomically) with every published map, every period_s and at shutdown (\"\": "
                "off).")
          .Number("checkpoint.period_s", &C::period_s, keys::Range::Closed(0.1, 86400.0), "s",
                  "Wall-clock seconds between checkpoints while data comes in.")
          .Text("resume.from", &C::resume_from, "A checkpoint directory to start from (\"\": a new session).")
          .Choice("resume.mode", &C::resume_mode,
                  {{"session", C::ResumeMode::kSession}, {"respawn", C::ResumeMode::kRespawn}},
                  "session: continue a saved session from its last pose; respawn: the same run after a crash "
                  "(docs/robot.md).");
  return keys;
}

}  // namespace ddslam
