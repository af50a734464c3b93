// Where scenario and plan files become protobuf messages: the one place that parses them, so
// every such file gets the same checks before any field is read. A parse error names
// file:line:col; every floating-point field anywhere in the message must be a finite number
// (text format reads "nan", "inf" and 1e309 as doubles, and a NaN passes every range check
// written as a comparison, so it would reach FCL's asserts or come out as a plan that
// "validates"), and the error names file:line:col (text) and the field's path.
#pragma once

#include <google/protobuf/message.h>
#include <google/protobuf/text_format.h>

#include <string>

namespace mcsp {

// Throws InputError "source:line:col: message" on a syntax error or an unknown field, and
// "source:line:col: surface[2].frame.position.x: nan is not a finite number" on a non-finite
// number. `tree` (optional) receives the field locations for the caller's own errors.
void ParseTextInput(const std::string& text, const std::string& source,
                    google::protobuf::Message* msg,
                    google::protobuf::TextFormat::ParseInfoTree* tree = nullptr);

// The same for the binary wire format (no line numbers: the error names the field's path).
void ParseBinaryInput(const std::string& bytes, const std::string& source,
                      google::protobuf::Message* msg);

// The finite-number check alone, for a message from elsewhere (JSON, a DDS sample's payload).
void CheckFiniteNumbers(const google::protobuf::Message& msg, const std::string& source,
                        const google::protobuf::TextFormat::ParseInfoTree* tree = nullptr);

}  // namespace mcsp
