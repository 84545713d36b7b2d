// The CDR-bytes sertype and serdata for Cyclone DDS 0.10 (see cyclone_sertype.hpp).
#include "cyclone_sertype.hpp"

#include <dds/ddsi/ddsi_serdata.h>
#include <dds/ddsi/ddsi_sertype.h>
#include <dds/ddsi/q_radmin.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <string_view>
#include <vector>

namespace ddslam::transport::cyclone {
namespace {

// Samples of this sertype (what dds_read/dds_take without "cdr" would fill) are byte vectors.
using Sample = std::vector<uint8_t>;

// The sertype adds nothing to Cyclone's base: the type name is all that identifies it.
struct CdrSertype : ddsi_sertype {};

// A serialized sample: the CDR bytes exactly as they travel on the wire.
struct CdrSerdata : ddsi_serdata {
  std::vector<uint8_t> bytes;
};

CdrSerdata* Allocate(const ddsi_sertype* type, ddsi_serdata_kind kind, size_t size) {
  auto* sd = new CdrSerdata();
  ddsi_serdata_init(sd, type, kind);
  sd->hash = type->serdata_basehash;  // keyless: one instance, one hash
  sd->bytes.resize(size);
  return sd;
}

const CdrSerdata* AsCdr(const ddsi_serdata* d) { return static_cast<const CdrSerdata*>(d); }

// --- serdata operations -------------------------------------------------------------------------

bool EqKey(const ddsi_serdata*, const ddsi_serdata*) { return true; }  // keyless topic

uint32_t GetSize(const ddsi_serdata* d) { return static_cast<uint32_t>(AsCdr(d)->bytes.size()); }

// Received fragments may overlap; each carries bytes [min, maxp1) of the sample.
ddsi_serdata* FromSer(const ddsi_sertype* type, ddsi_serdata_kind kind, const nn_rdata* fragchain, size_t size) {
  CdrSerdata* sd = Allocate(type, kind, size);
  uint32_t filled = 0;
  for (const nn_rdata* frag = fragchain; frag != nullptr; frag = frag->nextfrag) {
    if (frag->maxp1 <= filled) continue;
    const unsigned char* payload = NN_RMSG_PAYLOADOFF(frag->rmsg, NN_RDATA_PAYLOAD_OFF(frag));
    const uint32_t end = std::min<uint32_t>(frag->maxp1, static_cast<uint32_t>(size));
    if (end > filled) std::memcpy(sd->bytes.data() + filled, payload + (filled - frag->min), end - filled);
    filled = end;
  }
  return sd;
}

ddsi_serdata* FromSerIov(const ddsi_sertype* type, ddsi_serdata_kind kind, ddsrt_msg_iovlen_t niov,
                         const ddsrt_iovec_t* iov, size_t size) {
  CdrSerdata* sd = Allocate(type, kind, size);
  size_t offset = 0;
  for (ddsrt_msg_iovlen_t i = 0; i < niov && offset < size; ++i) {
    const size_t n = std::min<size_t>(iov[i].iov_len, size - offset);
    std::memcpy(sd->bytes.data() + offset, iov[i].iov_base, n);
    offset += n;
  }
  return sd;
}

ddsi_serdata* FromKeyhash(const ddsi_sertype* type, const ddsi_keyhash*) { return Allocate(type, SDK_KEY, 0); }

// A sample handed to dds_write is a Sample (byte vector) of CDR bytes.
ddsi_serdata* FromSample(const ddsi_sertype* type, ddsi_serdata_kind kind, const void* sample) {
  const auto* bytes = static_cast<const Sample*>(sample);
  CdrSerdata* sd = Allocate(type, kind, kind == SDK_DATA ? bytes->size() : 0);
  if (kind == SDK_DATA && !bytes->empty()) std::memcpy(sd->bytes.data(), bytes->data(), bytes->size());
  return sd;
}

void ToSer(const ddsi_serdata* d, size_t off, size_t sz, void* buf) {
  std::memcpy(buf, AsCdr(d)->bytes.data() + off, sz);
}

ddsi_serdata* ToSerRef(const ddsi_serdata* d, size_t off, size_t sz, ddsrt_iovec_t* ref) {
  ref->iov_base = const_cast<uint8_t*>(AsCdr(d)->bytes.data() + off);
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(d);
}

void ToSerUnref(ddsi_serdata* d, const ddsrt_iovec_t*) { ddsi_serdata_unref(d); }

bool ToSample(const ddsi_serdata* d, void* sample, void**, void*) {
  *static_cast<Sample*>(sample) = AsCdr(d)->bytes;
  return true;
}

// Untyped serdata carry only the key: for a keyless type, nothing.
ddsi_serdata* ToUntyped(const ddsi_serdata* d) {
  CdrSerdata* sd = Allocate(d->type, SDK_KEY, 0);
  sd->type = nullptr;
  return sd;
}

bool UntypedToSample(const ddsi_sertype*, const ddsi_serdata*, void* sample, void**, void*) {
  if (sample != nullptr) static_cast<Sample*>(sample)->clear();
  return true;
}

void Free(ddsi_serdata* d) { delete static_cast<CdrSerdata*>(d); }

size_t Print(const ddsi_sertype*, const ddsi_serdata* d, char* buf, size_t size) {
  return static_cast<size_t>(std::snprintf(buf, size, "cdr[%zu bytes]", AsCdr(d)->bytes.size()));
}

void GetKeyhash(const ddsi_serdata*, ddsi_keyhash* buf, bool) { std::memset(buf->value, 0, sizeof buf->value); }

const ddsi_serdata_ops kSerdataOps = {
    EqKey,      GetSize,  FromSer,   FromSerIov,      FromKeyhash, FromSample, ToSer,      ToSerRef,
    ToSerUnref, ToSample, ToUntyped, UntypedToSample, Free,        Print,      GetKeyhash,
#ifdef DDS_HAS_SHM
    nullptr,  // get_sample_size: Cyclone's shared-memory transport is not used (ddslam uses UDP)
    nullptr,  // from_iox_buffer
#endif
};

// --- sertype operations -------------------------------------------------------------------------

void FreeSertype(ddsi_sertype* tp) {
  ddsi_sertype_fini(tp);
  delete static_cast<CdrSertype*>(tp);
}

void ZeroSamples(const ddsi_sertype*, void* samples, size_t count) {
  auto* array = static_cast<Sample*>(samples);
  for (size_t i = 0; i < count; ++i) array[i].clear();
}

void ReallocSamples(void** ptrs, const ddsi_sertype*, void* old, size_t oldcount, size_t count) {
  auto* fresh = new Sample[count];
  auto* previous = static_cast<Sample*>(old);
  for (size_t i = 0; i < std::min(oldcount, count); ++i) fresh[i] = std::move(previous[i]);
  delete[] previous;
  for (size_t i = 0; i < count; ++i) ptrs[i] = &fresh[i];
}

void FreeSamples(const ddsi_sertype*, void** ptrs, size_t count, dds_free_op_t op) {
  if (count == 0 || ptrs == nullptr || ptrs[0] == nullptr) return;
  if (op & DDS_FREE_ALL_BIT) {
    delete[] static_cast<Sample*>(ptrs[0]);
  } else if (op & DDS_FREE_CONTENTS_BIT) {
    for (size_t i = 0; i < count; ++i) static_cast<Sample*>(ptrs[i])->clear();
  }
}

bool Equal(const ddsi_sertype* a, const ddsi_sertype* b) { return std::strcmp(a->type_name, b->type_name) == 0; }

uint32_t Hash(const ddsi_sertype* tp) {
  return static_cast<uint32_t>(std::hash<std::string_view>{}(std::string_view(tp->type_name)));
}

size_t SerializedSize(const ddsi_sertype*, const void* sample) { return static_cast<const Sample*>(sample)->size(); }

bool SerializeInto(const ddsi_sertype*, const void* sample, void* dst, size_t dst_size) {
  const auto* bytes = static_cast<const Sample*>(sample);
  if (bytes->size() > dst_size) return false;
  std::memcpy(dst, bytes->data(), bytes->size());
  return true;
}

// No XTypes type information, as with `idlc -t`: peers match on the type name alone.
const ddsi_sertype_ops kSertypeOps = {
    ddsi_sertype_v0, nullptr, FreeSertype, ZeroSamples, ReallocSamples, FreeSamples,   Equal, Hash,
    nullptr,         nullptr, nullptr,     nullptr,     SerializedSize, SerializeInto,
};

}  // namespace

ddsi_sertype* NewCdrSertype(const std::string& dds_type) {
  auto* st = new CdrSertype();
  ddsi_sertype_init(st, dds_type.c_str(), &kSertypeOps, &kSerdataOps, true);
  return st;
}

ddsi_serdata* NewCdrSerdata(const ddsi_sertype* type, const uint8_t* cdr, size_t size) {
  // Cyclone sends serialized payloads in multiples of 4 bytes (it reads up to the next multiple
  // from the serdata), so the sample is padded with zeros and, as XCDR prescribes, the pad count
  // goes into the low two bits of the encapsulation options.
  const size_t padded = (size + 3) & ~size_t{3};
  CdrSerdata* sd = Allocate(type, SDK_DATA, padded);
  std::memcpy(sd->bytes.data(), cdr, size);
  if (padded > size && size >= 4) {
    sd->bytes[3] = static_cast<uint8_t>((sd->bytes[3] & ~3u) | (padded - size));
  }
  return sd;
}

}  // namespace ddslam::transport::cyclone
