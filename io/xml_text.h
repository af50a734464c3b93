// XML text is checked to be UTF-8 without NUL bytes before TinyXML (urdfdom's parser, and the
// SRDF reader's) sees it: TinyXML 2.6.2 steps by a lead byte's sequence length, so a multi-byte
// sequence cut short at the end of the text steps over the terminating NUL and reads past the
// buffer (found by fuzz_wire in a URDF carried by a scenario sample).
#pragma once

#include <string>

namespace mcsp {

// Throws InputError "source:line:col: ..." at the first byte that is not well-formed UTF-8
// (RFC 3629: no overlong forms, surrogates or values past U+10FFFF) or is a NUL.
void CheckXmlText(const std::string& text, const std::string& source);

// Throws InputError "source:line:col: ..." at the first '%' outside an XML comment. urdfdom 3
// (Debian 12) hands the message of a failed number parse, which quotes the attribute's value,
// to console_bridge as a printf format: a value holding "%n" or "%s" wrote through or read a
// wild pointer (found by fuzz_urdf in a box size). No URDF number holds '%', and names and
// paths that do are refused rather than risked. For URDF text; SRDF does not pass through
// urdfdom.
void CheckNoPercentOutsideComments(const std::string& text, const std::string& source);

}  // namespace mcsp
