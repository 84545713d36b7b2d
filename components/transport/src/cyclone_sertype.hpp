#pragma once
// A Cyclone DDS sertype whose serdata is just the CDR bytes (encapsulation header included), so
// Cyclone moves the bytes the typed layer produced, for any message type, without idlc types.
#include <dds/dds.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace ddslam::transport::cyclone {

// A new sertype named `dds_type` (keyless). Ownership passes to dds_create_topic_sertype.
ddsi_sertype* NewCdrSertype(const std::string& dds_type);

// A serdata of `type` holding a copy of `size` CDR bytes, ready for dds_writecdr (refcount 1).
ddsi_serdata* NewCdrSerdata(const ddsi_sertype* type, const uint8_t* cdr, size_t size);

}  // namespace ddslam::transport::cyclone
