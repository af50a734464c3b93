#include "transport/recording/raw_serdata.h"

#include <cstring>
#include <new>
#include <type_traits>

#include "dds/ddsi/ddsi_serdata.h"
#include "dds/ddsi/ddsi_sertype.h"

namespace mcsp::transport {
namespace {

// A sample that is nothing but its serialized bytes. dds_forwardcdr sees that its sertype is
// not the writer's and converts it with ddsi_serdata_ref_as_type, which asks only for the size
// and the bytes (to_ser_ref/to_ser_unref), then builds the writer type's own serdata from them.
// So this sertype is never registered with a domain and needs no sample operations.
// Standard layout, so that a pointer to it and to its first member convert into each other.
struct RawSerdata {
  ddsi_serdata c;  // first: Cyclone passes &c around as the serdata
  uint32_t size;
  char* bytes;  // `size` bytes, padded with zeros to a multiple of 4 (the protocol may read them)
};

static_assert(std::is_standard_layout_v<RawSerdata>);

RawSerdata* Raw(const ddsi_serdata* d) {
  return reinterpret_cast<RawSerdata*>(const_cast<ddsi_serdata*>(d));
}

bool RawEqKey(const ddsi_serdata* a, const ddsi_serdata* b) {
  return Raw(a)->size == Raw(b)->size &&
         std::memcmp(Raw(a)->bytes, Raw(b)->bytes, Raw(a)->size) == 0;
}
uint32_t RawSize(const ddsi_serdata* d) { return Raw(d)->size; }
void RawFree(ddsi_serdata* d) {
  delete[] Raw(d)->bytes;
  delete Raw(d);
}
void RawToSer(const ddsi_serdata* d, size_t off, size_t sz, void* buf) {
  std::memcpy(buf, Raw(d)->bytes + off, sz);
}
ddsi_serdata* RawToSerRef(const ddsi_serdata* d, size_t off, size_t sz, ddsrt_iovec_t* ref) {
  ref->iov_base = Raw(d)->bytes + off;
  ref->iov_len = static_cast<ddsrt_iov_len_t>(sz);
  return ddsi_serdata_ref(d);
}
void RawToSerUnref(ddsi_serdata* d, const ddsrt_iovec_t*) { ddsi_serdata_unref(d); }
size_t RawPrint(const ddsi_sertype*, const ddsi_serdata*, char* buf, size_t size) {
  if (size > 0) buf[0] = '\0';
  return 0;
}
void RawKeyhash(const ddsi_serdata*, ddsi_keyhash* buf, bool) { std::memset(buf, 0, sizeof *buf); }

const ddsi_serdata_ops kRawSerdataOps = [] {
  ddsi_serdata_ops ops{};
  ops.eqkey = RawEqKey;
  ops.get_size = RawSize;
  ops.to_ser = RawToSer;
  ops.to_ser_ref = RawToSerRef;
  ops.to_ser_unref = RawToSerUnref;
  ops.free = RawFree;
  ops.print = RawPrint;
  ops.get_keyhash = RawKeyhash;
  return ops;
}();

void RawTypeFree(ddsi_sertype* tp) { ddsi_sertype_fini(tp); }
void RawZeroSamples(const ddsi_sertype*, void*, size_t) {}
void RawReallocSamples(void** ptrs, const ddsi_sertype*, void*, size_t, size_t count) {
  for (size_t i = 0; i < count; ++i) ptrs[i] = nullptr;
}
void RawFreeSamples(const ddsi_sertype*, void**, size_t, dds_free_op_t) {}
bool RawTypeEqual(const ddsi_sertype* a, const ddsi_sertype* b) { return a == b; }
uint32_t RawTypeHash(const ddsi_sertype*) { return 0; }

const ddsi_sertype_ops kRawSertypeOps = [] {
  ddsi_sertype_ops ops{};
  ops.version = ddsi_sertype_v0;  // what dds_writecdr_impl tests before converting
  ops.free = RawTypeFree;
  ops.zero_samples = RawZeroSamples;
  ops.realloc_samples = RawReallocSamples;
  ops.free_samples = RawFreeSamples;
  ops.equal = RawTypeEqual;
  ops.hash = RawTypeHash;
  return ops;
}();

// One sertype for every raw sample of the process, made on first use and kept.
const ddsi_sertype* RawType() {
  static ddsi_sertype* type = [] {
    auto* t = new ddsi_sertype{};
    ddsi_sertype_init(t, "mcsp::raw_bytes", &kRawSertypeOps, &kRawSerdataOps, false);
    return t;
  }();
  return type;
}

}  // namespace

std::string SerializedBytes(const ddsi_serdata* sample) {
  const uint32_t size = ddsi_serdata_size(sample);
  std::string out(size, '\0');
  ddsi_serdata_to_ser(sample, 0, size, out.data());
  return out;
}

bool IsKeyOnly(const ddsi_serdata* sample) { return sample->kind == SDK_KEY; }

std::string KeyBytes(const ddsi_serdata* sample) {
  if (sample->kind == SDK_KEY) return SerializedBytes(sample);
  // The untyped key serdata is what Cyclone keeps per instance and hands out for key-only
  // samples; its bytes are the key-only sample's payload.
  ddsi_serdata* key = ddsi_serdata_to_untyped(sample);
  if (!key) return {};
  std::string out = SerializedBytes(key);
  ddsi_serdata_unref(key);
  return out;
}

void ReleaseSample(ddsi_serdata* sample) { ddsi_serdata_unref(sample); }

dds_return_t ForwardSerialized(dds_entity_t writer, std::string_view bytes, ForwardKind kind,
                               int64_t source_time_ns) {
  if (bytes.size() < 4) return DDS_RETCODE_BAD_PARAMETER;
  auto* d = new (std::nothrow) RawSerdata{};
  if (!d) return DDS_RETCODE_OUT_OF_RESOURCES;
  const size_t padded = (bytes.size() + 3) / 4 * 4;
  d->bytes = new (std::nothrow) char[padded]();
  if (!d->bytes) {
    delete d;
    return DDS_RETCODE_OUT_OF_RESOURCES;
  }
  std::memcpy(d->bytes, bytes.data(), bytes.size());
  d->size = static_cast<uint32_t>(bytes.size());
  const bool key_only = kind == ForwardKind::kDispose || kind == ForwardKind::kUnregister;
  ddsi_serdata_init(&d->c, RawType(), key_only ? SDK_KEY : SDK_DATA);
  d->c.timestamp.v = source_time_ns;
  // RTPS status info: bit 1 disposed, bit 2 unregistered (dds_forwardcdr keeps what it is given).
  switch (kind) {
    case ForwardKind::kWrite:
      d->c.statusinfo = 0;
      break;
    case ForwardKind::kWriteDispose:
      d->c.statusinfo = 1;
      break;
    case ForwardKind::kDispose:
      d->c.statusinfo = 1 | 2;
      break;
    case ForwardKind::kUnregister:
      d->c.statusinfo = 2;
      break;
  }
  return dds_forwardcdr(writer, &d->c);  // consumes the reference in all cases
}

}  // namespace mcsp::transport
