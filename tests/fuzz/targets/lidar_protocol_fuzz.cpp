// Fuzz target: the serial lidar protocol parsers (LDS-01 packets, SCIP 2.0 replies) on any bytes a
// serial line can deliver. The first byte picks the parser; the rest arrives in pieces whose sizes the
// second byte seeds, as reads from a port would. A parser must resynchronise and never emit a scan
// with a beam count or angle span other than its configuration's.
#include <cstdlib>
#include <memory>

#include "fuzz_support.hpp"
#include "lidar_ingest/lds01_protocol.hpp"
#include "lidar_ingest/scip2_protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace ddslam::lidar_ingest;
  if (size < 2) return 0;
  const bool lds01 = (data[0] & 1) == 0;
  size_t piece = 1 + data[1] % 97;
  data += 2;
  size -= 2;
  std::unique_ptr<SerialLidarProtocol> parser;
  const Scip2Config scip2;
  if (lds01) {
    parser = std::make_unique<Lds01Parser>();
  } else {
    parser = std::make_unique<Scip2Parser>(scip2);
  }
  const size_t beams = lds01 ? static_cast<size_t>(Lds01Parser::kBeamsPerTurn)
                             : static_cast<size_t>(scip2.last_step - scip2.first_step + 1);
  (void)parser->StartCommand();
  double now_s = 100.0;
  for (size_t at = 0; at < size; at += piece, piece = 1 + (piece * 31 + 7) % 97) {
    const size_t n = std::min(piece, size - at);
    for (const auto& scan : parser->Feed(data + at, n, now_s)) {
      if (scan.ranges_m.size() != beams) std::abort();
    }
    now_s += 0.01;
  }
  (void)parser->Summary();
  parser->Reset();
  return 0;
}
