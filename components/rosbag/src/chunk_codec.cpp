// zstd and LZ4-frame chunk codecs, zlib's CRC-32 (see chunk_codec.hpp).
#include "rosbag/chunk_codec.hpp"

#include <bzlib.h>
#include <lz4frame.h>
#include <zlib.h>
#include <zstd.h>

#include <algorithm>
#include <memory>

namespace ddslam::rosbag {
namespace {

// Output grows in steps of at most this much beyond what has been produced.
constexpr size_t kGrowthStepBytes = size_t{4} << 20;

void DecompressZstd(const uint8_t* data, size_t size, uint64_t expected, std::vector<uint8_t>& out) {
  std::unique_ptr<ZSTD_DStream, size_t (*)(ZSTD_DStream*)> stream(ZSTD_createDStream(), ZSTD_freeDStream);
  if (!stream) throw CodecError("zstd: cannot create a decompression stream");
  ZSTD_inBuffer in{data, size, 0};
  size_t produced = 0;
  size_t last = 1;
  while (in.pos < in.size || last != 0) {
    if (produced == out.size()) {  // one byte beyond the declared size shows a false size
      if (produced > expected) break;
      out.resize(std::min<uint64_t>(expected + 1, produced + kGrowthStepBytes));
    }
    ZSTD_outBuffer o{out.data(), out.size(), produced};
    last = ZSTD_decompressStream(stream.get(), &o, &in);
    if (ZSTD_isError(last)) throw CodecError(std::string("zstd: ") + ZSTD_getErrorName(last));
    produced = o.pos;
    if (in.pos == in.size && last != 0 && o.pos < o.size) throw CodecError("zstd: the compressed data ends early");
  }
  out.resize(produced);
}

void DecompressLz4(const uint8_t* data, size_t size, uint64_t expected, std::vector<uint8_t>& out) {
  LZ4F_dctx* raw = nullptr;
  if (LZ4F_isError(LZ4F_createDecompressionContext(&raw, LZ4F_VERSION)))
    throw CodecError("lz4: cannot create a context");
  std::unique_ptr<LZ4F_dctx, size_t (*)(LZ4F_dctx*)> context(raw, LZ4F_freeDecompressionContext);
  size_t consumed = 0, produced = 0, hint = 1;
  while (hint != 0) {
    if (consumed == size) throw CodecError("lz4: the compressed data ends early");
    if (produced == out.size()) {  // one byte beyond the declared size shows a false size
      if (produced > expected) break;
      out.resize(std::min<uint64_t>(expected + 1, produced + kGrowthStepBytes));
    }
    size_t out_bytes = out.size() - produced, in_bytes = size - consumed;
    hint = LZ4F_decompress(context.get(), out.data() + produced, &out_bytes, data + consumed, &in_bytes, nullptr);
    if (LZ4F_isError(hint)) throw CodecError(std::string("lz4: ") + LZ4F_getErrorName(hint));
    consumed += in_bytes;
    produced += out_bytes;
    if (in_bytes == 0 && out_bytes == 0 && produced < out.size()) throw CodecError("lz4: no progress");
  }
  out.resize(produced);
}

// bzip2 (ROS 1 bags' bz2 chunks), the output grown as it is produced up to `expected` bytes.
void DecompressBz2(const uint8_t* data, size_t size, uint64_t expected, std::vector<uint8_t>& out) {
  bz_stream stream{};
  if (BZ2_bzDecompressInit(&stream, 0, 0) != BZ_OK) throw CodecError("bz2: cannot create a decompression stream");
  std::unique_ptr<bz_stream, int (*)(bz_stream*)> guard(&stream, BZ2_bzDecompressEnd);
  stream.next_in = const_cast<char*>(reinterpret_cast<const char*>(data));
  stream.avail_in = static_cast<unsigned int>(std::min<size_t>(size, UINT32_MAX));
  constexpr size_t kStep = 1 << 16;
  for (;;) {
    const size_t produced = out.size();
    const size_t step = static_cast<size_t>(std::min<uint64_t>(kStep, expected - produced + 1));
    out.resize(produced + step);
    stream.next_out = reinterpret_cast<char*>(out.data() + produced);
    stream.avail_out = static_cast<unsigned int>(step);
    const int status = BZ2_bzDecompress(&stream);
    out.resize(produced + step - stream.avail_out);
    if (status == BZ_STREAM_END) return;
    if (status != BZ_OK) throw CodecError("bz2: corrupt data (error " + std::to_string(status) + ")");
    if (out.size() > expected) throw CodecError("bz2: more than the " + std::to_string(expected) + " bytes declared");
    if (stream.avail_in == 0 && stream.avail_out != 0) throw CodecError("bz2: the compressed data ends early");
  }
}

void CompressBz2(const uint8_t* data, size_t size, std::vector<uint8_t>& out) {
  unsigned int length = static_cast<unsigned int>(size + size / 100 + 601);  // bzip2's documented bound
  out.resize(length);
  const int status = BZ2_bzBuffToBuffCompress(reinterpret_cast<char*>(out.data()), &length,
                                              const_cast<char*>(reinterpret_cast<const char*>(data)),
                                              static_cast<unsigned int>(size), 9, 0, 0);
  if (status != BZ_OK) throw CodecError("bz2: cannot compress (error " + std::to_string(status) + ")");
  out.resize(length);
}

}  // namespace

uint32_t Crc32(const uint8_t* data, size_t size, uint32_t crc) {
  while (size > 0) {  // zlib takes uInt lengths
    const uInt step = static_cast<uInt>(std::min<size_t>(size, 1u << 30));
    crc = static_cast<uint32_t>(crc32(crc, data, step));
    data += step;
    size -= step;
  }
  return crc;
}

bool KnownCompression(const std::string& compression) {
  return compression.empty() || compression == "zstd" || compression == "lz4";
}

void Compress(const std::string& compression, const uint8_t* data, size_t size, std::vector<uint8_t>& out) {
  if (compression.empty()) {
    out.assign(data, data + size);
  } else if (compression == "zstd") {
    out.resize(ZSTD_compressBound(size));
    const size_t n = ZSTD_compress(out.data(), out.size(), data, size, 3);
    if (ZSTD_isError(n)) throw CodecError(std::string("zstd: ") + ZSTD_getErrorName(n));
    out.resize(n);
  } else if (compression == "bz2") {
    CompressBz2(data, size, out);
  } else if (compression == "lz4") {
    // Independent blocks and a content checksum: what ROS 1's roslz4 writes and requires to read
    // (it refuses linked blocks); any LZ4 frame reader, MCAP's included, reads it.
    LZ4F_preferences_t preferences{};
    preferences.frameInfo.blockMode = LZ4F_blockIndependent;
    preferences.frameInfo.contentChecksumFlag = LZ4F_contentChecksumEnabled;
    out.resize(LZ4F_compressFrameBound(size, &preferences));
    const size_t n = LZ4F_compressFrame(out.data(), out.size(), data, size, &preferences);
    if (LZ4F_isError(n)) throw CodecError(std::string("lz4: ") + LZ4F_getErrorName(n));
    out.resize(n);
  } else {
    throw CodecError("unknown compression '" + compression + "' (expected none, zstd or lz4)");
  }
}

void Decompress(const std::string& compression, const uint8_t* data, size_t size, uint64_t uncompressed_size,
                std::vector<uint8_t>& out) {
  out.clear();
  if (compression.empty()) {
    if (size != uncompressed_size)
      throw CodecError("an uncompressed chunk of " + std::to_string(size) + " bytes declares " +
                       std::to_string(uncompressed_size));
    out.assign(data, data + size);
    return;
  }
  if (compression == "zstd") {
    DecompressZstd(data, size, uncompressed_size, out);
  } else if (compression == "lz4") {
    DecompressLz4(data, size, uncompressed_size, out);
  } else if (compression == "bz2") {
    DecompressBz2(data, size, uncompressed_size, out);
  } else {
    throw CodecError("unknown compression '" + compression + "' (this build reads zstd, lz4 and bz2)");
  }
  if (out.size() != uncompressed_size)
    throw CodecError(compression + ": " + std::to_string(out.size()) + " bytes, the chunk declares " +
                     std::to_string(uncompressed_size));
}

}  // namespace ddslam::rosbag
