// Encoding of mcsp's private MCAP records (records.h: PrivateOp). Like MCAP's own records they
// may gain fields at the end; decoders read the fields they know and ignore the rest.
#pragma once

#include <string>
#include <string_view>

#include "transport/mcap/records.h"

namespace mcsp::mcap {

std::string EncodeSampleInfo(const SampleInfo& info);
std::string EncodeKeySample(const KeySample& sample);
std::string EncodeLoss(const Loss& loss);

// `file_offset` is where the record's body starts, for error messages.
SampleInfo DecodeSampleInfo(std::string_view body, uint64_t file_offset);
KeySample DecodeKeySample(std::string_view body, uint64_t file_offset);
Loss DecodeLoss(std::string_view body, uint64_t file_offset);

}  // namespace mcsp::mcap
