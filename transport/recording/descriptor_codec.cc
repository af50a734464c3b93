#include "transport/recording/descriptor_codec.h"

#include <stdexcept>

#include "dds/ddsi/ddsi_cdrstream.h"
#include "transport/mcap/bytes.h"

namespace mcsp::transport {
namespace {
constexpr uint32_t kVersion = 1;
}

std::string EncodeDescriptor(const dds_topic_descriptor_t& d) {
  std::string out;
  mcap::ByteWriter w(&out);
  w.U32(kVersion);
  w.String(d.m_typename);
  w.U32(d.m_size);
  w.U32(d.m_align);
  w.U32(d.m_flagset);
  w.U32(d.m_nkeys);
  for (uint32_t i = 0; i < d.m_nkeys; ++i) {
    w.String(d.m_keys[i].m_name);
    w.U32(d.m_keys[i].m_offset);
    w.U32(d.m_keys[i].m_idx);
  }
  // m_nops counts instructions; the array's length in words is what dds_stream_countops says.
  w.U32(d.m_nops);
  const uint32_t words = dds_stream_countops(d.m_ops, d.m_nkeys, d.m_keys);
  w.U32(words);
  for (uint32_t i = 0; i < words; ++i) w.U32(d.m_ops[i]);
  const bool xtypes = (d.m_flagset & DDS_TOPIC_XTYPES_METADATA) != 0;
  w.String(xtypes ? std::string_view(reinterpret_cast<const char*>(d.type_information.data),
                                     d.type_information.sz)
                  : std::string_view());
  w.String(xtypes ? std::string_view(reinterpret_cast<const char*>(d.type_mapping.data),
                                     d.type_mapping.sz)
                  : std::string_view());
  w.U32(d.restrict_data_representation);
  return out;
}

OwnedDescriptor::OwnedDescriptor(std::string_view bytes, const std::string& what) {
  try {
    mcap::ByteReader r(bytes, 0, what);
    if (const uint32_t v = r.U32(); v != kVersion)
      r.Fail("descriptor format version " + std::to_string(v) + " is not " +
             std::to_string(kVersion));
    type_name_ = r.String();
    const uint32_t size = r.U32(), align = r.U32(), flagset = r.U32(), nkeys = r.U32();
    if (nkeys > 1024) r.Fail("implausible key count " + std::to_string(nkeys));
    key_names_.resize(nkeys);
    keys_.resize(nkeys);
    for (uint32_t i = 0; i < nkeys; ++i) {
      key_names_[i] = r.String();
      keys_[i].m_offset = r.U32();
      keys_[i].m_idx = r.U32();
    }
    for (uint32_t i = 0; i < nkeys; ++i) keys_[i].m_name = key_names_[i].c_str();
    const uint32_t nops = r.U32();
    const uint32_t words = r.U32();
    if (words == 0 || words > r.remaining() / 4)
      r.Fail("instruction count " + std::to_string(words) + " does not fit the attachment");
    ops_.resize(words);
    for (uint32_t i = 0; i < words; ++i) ops_[i] = r.U32();
    // The instructions must end where the recorded length says, or they are not sound.
    if (dds_stream_countops(ops_.data(), nkeys, keys_.data()) != words)
      r.Fail("the serialization instructions do not add up to their recorded length");
    type_information_ = r.String();
    type_mapping_ = r.String();
    const uint32_t restrict_rep = r.U32();
    const bool xtypes = (flagset & DDS_TOPIC_XTYPES_METADATA) != 0;
    dds_topic_descriptor_t tmpl = {size,
                                   align,
                                   xtypes && (type_information_.empty() || type_mapping_.empty())
                                       ? flagset & ~DDS_TOPIC_XTYPES_METADATA
                                       : flagset,
                                   nkeys,
                                   type_name_.c_str(),
                                   nkeys ? keys_.data() : nullptr,
                                   nops,
                                   ops_.data(),
                                   "",
                                   {reinterpret_cast<unsigned char*>(type_information_.data()),
                                    static_cast<uint32_t>(type_information_.size())},
                                   {reinterpret_cast<unsigned char*>(type_mapping_.data()),
                                    static_cast<uint32_t>(type_mapping_.size())},
                                   restrict_rep};
    desc_ = std::make_unique<dds_topic_descriptor_t>(tmpl);
  } catch (const mcap::McapError& e) {
    throw std::runtime_error(e.what());
  }
}

}  // namespace mcsp::transport
