#include "transport/recording/idl_from_types.h"

#include <cstring>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "dds/ddsi/ddsi_sertype.h"  // first: the XTypes headers need its QoS types
#include "dds/ddsi/ddsi_typelib.h"
#include "dds/ddsi/ddsi_xt_impl.h"
#include "dds/ddsi/ddsi_xt_typeinfo.h"

namespace mcsp::transport {
namespace {

using Hash = std::string;  // the 14-byte equivalence hash of a complete type

class Unsupported : public std::runtime_error {
 public:
  explicit Unsupported(const std::string& what) : std::runtime_error(what) {}
};

std::vector<std::string> SplitScope(const std::string& qualified) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t i; (i = qualified.find("::", start)) != std::string::npos; start = i + 2)
    parts.push_back(qualified.substr(start, i - start));
  parts.push_back(qualified.substr(start));
  if (!parts.empty() && parts.front().empty()) parts.erase(parts.begin());  // "::a::B"
  return parts;
}

std::string Qualified(const std::string& name) {
  std::string out;
  for (const std::string& p : SplitScope(name)) out += (out.empty() ? "" : "::") + p;
  return out;
}

// Writes definitions into `out` in dependency order.
class IdlWriter {
 public:
  IdlWriter(dds_entity_t participant, dds_duration_t timeout)
      : participant_(participant), timeout_(timeout) {}
  ~IdlWriter() {
    for (auto& [h, obj] : objects_) dds_free_typeobj(obj);
  }

  std::string Top(const DDS_XTypes_TypeIdentifier& ti) {
    if (ti._d != DDS_XTypes_EK_COMPLETE)
      throw Unsupported("the type information has no complete type identifier");
    const auto& obj = Resolve(ti);
    if (obj._d != DDS_XTypes_TK_STRUCTURE && obj._d != DDS_XTypes_TK_UNION)
      throw Unsupported("the top-level type is not a struct or union");
    Define(ti);
    return out_;
  }

 private:
  const DDS_XTypes_CompleteTypeObject& Resolve(const DDS_XTypes_TypeIdentifier& ti) {
    const Hash h(reinterpret_cast<const char*>(ti._u.equivalence_hash), 14);
    auto it = objects_.find(h);
    if (it == objects_.end()) {
      dds_typeobj_t* obj = nullptr;
      // A dds_typeid_t is a struct whose only member is the TypeIdentifier.
      const dds_return_t rc =
          dds_get_typeobj(participant_, reinterpret_cast<const dds_typeid_t*>(&ti), timeout_, &obj);
      if (rc != DDS_RETCODE_OK || !obj)
        throw Unsupported(std::string("type object not available: ") + dds_strretcode(rc));
      it = objects_.emplace(h, obj).first;
    }
    const auto* x = reinterpret_cast<const DDS_XTypes_TypeObject*>(it->second);
    if (x->_d != DDS_XTypes_EK_COMPLETE) throw Unsupported("got a minimal type object");
    return x->_u.complete;
  }

  static const char* Primitive(uint8_t d) {
    switch (d) {
      case DDS_XTypes_TK_BOOLEAN:
        return "boolean";
      case DDS_XTypes_TK_BYTE:
        return "octet";
      case DDS_XTypes_TK_INT16:
        return "short";
      case DDS_XTypes_TK_INT32:
        return "long";
      case DDS_XTypes_TK_INT64:
        return "long long";
      case DDS_XTypes_TK_UINT16:
        return "unsigned short";
      case DDS_XTypes_TK_UINT32:
        return "unsigned long";
      case DDS_XTypes_TK_UINT64:
        return "unsigned long long";
      case DDS_XTypes_TK_FLOAT32:
        return "float";
      case DDS_XTypes_TK_FLOAT64:
        return "double";
      case DDS_XTypes_TK_FLOAT128:
        return "long double";
      case DDS_XTypes_TK_CHAR8:
        return "char";
      default:
        return nullptr;
    }
  }

  static std::string Dims(const uint32_t* b, uint32_t n) {
    std::string s;
    for (uint32_t i = 0; i < n; ++i) s += "[" + std::to_string(b[i]) + "]";
    return s;
  }

  // The spelling of a type in a declaration: the type itself, plus array dimensions that go
  // after the declarator's name.
  std::string Ref(const DDS_XTypes_TypeIdentifier& ti, std::string* dims) {
    if (const char* p = Primitive(ti._d)) return p;
    switch (ti._d) {
      case DDS_XTypes_TI_STRING8_SMALL:
        return ti._u.string_sdefn.bound ? "string<" + std::to_string(ti._u.string_sdefn.bound) + ">"
                                        : "string";
      case DDS_XTypes_TI_STRING8_LARGE:
        return ti._u.string_ldefn.bound ? "string<" + std::to_string(ti._u.string_ldefn.bound) + ">"
                                        : "string";
      case DDS_XTypes_TI_PLAIN_SEQUENCE_SMALL:
        return Sequence(*ti._u.seq_sdefn.element_identifier, ti._u.seq_sdefn.bound);
      case DDS_XTypes_TI_PLAIN_SEQUENCE_LARGE:
        return Sequence(*ti._u.seq_ldefn.element_identifier, ti._u.seq_ldefn.bound);
      case DDS_XTypes_TI_PLAIN_ARRAY_SMALL: {
        std::vector<uint32_t> b(
            ti._u.array_sdefn.array_bound_seq._buffer,
            ti._u.array_sdefn.array_bound_seq._buffer + ti._u.array_sdefn.array_bound_seq._length);
        return Array(*ti._u.array_sdefn.element_identifier, b, dims);
      }
      case DDS_XTypes_TI_PLAIN_ARRAY_LARGE: {
        std::vector<uint32_t> b(
            ti._u.array_ldefn.array_bound_seq._buffer,
            ti._u.array_ldefn.array_bound_seq._buffer + ti._u.array_ldefn.array_bound_seq._length);
        return Array(*ti._u.array_ldefn.element_identifier, b, dims);
      }
      case DDS_XTypes_EK_COMPLETE: {
        const auto& obj = Resolve(ti);
        switch (obj._d) {
          case DDS_XTypes_TK_SEQUENCE:
            return Sequence(obj._u.sequence_type.element.common.type,
                            obj._u.sequence_type.header.common.bound);
          case DDS_XTypes_TK_ARRAY: {
            const auto& bs = obj._u.array_type.header.common.bound_seq;
            return Array(obj._u.array_type.element.common.type,
                         std::vector<uint32_t>(bs._buffer, bs._buffer + bs._length), dims);
          }
          default:
            Define(ti);
            return Qualified(NameOf(obj));
        }
      }
      case DDS_XTypes_TK_CHAR16:
      case DDS_XTypes_TI_STRING16_SMALL:
      case DDS_XTypes_TI_STRING16_LARGE:
        throw Unsupported("wide characters and strings");
      case DDS_XTypes_TI_PLAIN_MAP_SMALL:
      case DDS_XTypes_TI_PLAIN_MAP_LARGE:
        throw Unsupported("maps");
      case DDS_XTypes_EK_MINIMAL:
        throw Unsupported("a minimal type identifier (no member names)");
      default:
        throw Unsupported("type identifier kind " + std::to_string(ti._d));
    }
  }

  std::string Sequence(const DDS_XTypes_TypeIdentifier& elem, uint32_t bound) {
    std::string dims;
    const std::string e = Ref(elem, &dims);
    if (!dims.empty()) throw Unsupported("a sequence of arrays without a typedef");
    return "sequence<" + e + (bound ? ", " + std::to_string(bound) : "") + ">";
  }

  std::string Array(const DDS_XTypes_TypeIdentifier& elem, const std::vector<uint32_t>& bounds,
                    std::string* dims) {
    std::string inner;
    const std::string e = Ref(elem, &inner);
    if (!dims) throw Unsupported("an array where only a type name can stand");
    *dims = Dims(bounds.data(), static_cast<uint32_t>(bounds.size())) + inner;
    return e;
  }

  static std::string NameOf(const DDS_XTypes_CompleteTypeObject& obj) {
    switch (obj._d) {
      case DDS_XTypes_TK_STRUCTURE:
        return obj._u.struct_type.header.detail.type_name;
      case DDS_XTypes_TK_UNION:
        return obj._u.union_type.header.detail.type_name;
      case DDS_XTypes_TK_ENUM:
        return obj._u.enumerated_type.header.detail.type_name;
      case DDS_XTypes_TK_ALIAS:
        return obj._u.alias_type.header.detail.type_name;
      case DDS_XTypes_TK_BITMASK:
        throw Unsupported("bitmasks");
      case DDS_XTypes_TK_BITSET:
        throw Unsupported("bitsets");
      case DDS_XTypes_TK_MAP:
        throw Unsupported("maps");
      default:
        throw Unsupported("type kind " + std::to_string(obj._d));
    }
  }

  static std::string Extensibility(uint16_t flags) {
    if (flags & DDS_XTypes_IS_MUTABLE) return "@mutable ";
    if (flags & DDS_XTypes_IS_APPENDABLE) return "@appendable ";
    return "@final ";
  }

  // Appends the definition of a named type, after the definitions it depends on.
  void Define(const DDS_XTypes_TypeIdentifier& ti) {
    const Hash h(reinterpret_cast<const char*>(ti._u.equivalence_hash), 14);
    if (done_.count(h)) return;
    if (!open_.insert(h).second) throw Unsupported("recursive types");
    const auto& obj = Resolve(ti);
    const std::vector<std::string> scope = SplitScope(NameOf(obj));
    std::string body;
    switch (obj._d) {
      case DDS_XTypes_TK_STRUCTURE:
        body = Struct(obj._u.struct_type, scope.back());
        break;
      case DDS_XTypes_TK_UNION:
        body = Union(obj._u.union_type, scope.back());
        break;
      case DDS_XTypes_TK_ENUM:
        body = Enum(obj._u.enumerated_type, scope.back());
        break;
      case DDS_XTypes_TK_ALIAS: {
        std::string dims;
        const std::string t = Ref(obj._u.alias_type.body.common.related_type, &dims);
        body = "typedef " + t + " " + scope.back() + dims + ";";
        break;
      }
    }
    // Each definition reopens its modules: IDL allows that, and it keeps the order simple.
    std::string text;
    for (size_t i = 0; i + 1 < scope.size(); ++i) text += "module " + scope[i] + " { ";
    text += body;
    for (size_t i = 0; i + 1 < scope.size(); ++i) text += " };";
    out_ += text + "\n";
    open_.erase(h);
    done_.insert(h);
  }

  std::string Struct(const DDS_XTypes_CompleteStructType& s, const std::string& name) {
    std::string members;
    Members(s, &members);
    return Extensibility(s.struct_flags) + "struct " + name + " {" + members + " };";
  }

  // The members of a struct, those of its base types first: the omgidl parser has no
  // inheritance, and a derived struct serializes as its base's members followed by its own,
  // in one struct of the same extensibility, so the flattened struct decodes the same bytes.
  void Members(const DDS_XTypes_CompleteStructType& s, std::string* out) {
    if (s.header.base_type._d != DDS_XTypes_TK_NONE) {
      if (s.header.base_type._d != DDS_XTypes_EK_COMPLETE)
        throw Unsupported("a base type without a complete type identifier");
      const auto& base = Resolve(s.header.base_type);
      if (base._d != DDS_XTypes_TK_STRUCTURE) throw Unsupported("a base type that is not a struct");
      Members(base._u.struct_type, out);
    }
    const bool mutable_type = (s.struct_flags & DDS_XTypes_IS_MUTABLE) != 0;
    for (uint32_t i = 0; i < s.member_seq._length; ++i) {
      const auto& m = s.member_seq._buffer[i];
      std::string dims;
      const std::string t = Ref(m.common.member_type_id, &dims);
      *out += " ";
      if (m.common.member_flags & DDS_XTypes_IS_KEY) *out += "@key ";
      if (m.common.member_flags & DDS_XTypes_IS_OPTIONAL) *out += "@optional ";
      if (mutable_type) *out += "@id(" + std::to_string(m.common.member_id) + ") ";
      *out += t + " " + m.detail.name + dims + ";";
    }
  }

  std::string Enum(const DDS_XTypes_CompleteEnumeratedType& e, const std::string& name) {
    std::string body = "enum " + name + " {";
    for (uint32_t i = 0; i < e.literal_seq._length; ++i) {
      const auto& l = e.literal_seq._buffer[i];
      body += std::string(i ? "," : "") + " ";
      if (l.common.value != static_cast<int32_t>(i))
        body += "@value(" + std::to_string(l.common.value) + ") ";
      body += l.detail.name;
    }
    return body + " };";
  }

  std::string Union(const DDS_XTypes_CompleteUnionType& u, const std::string& name) {
    const auto& dti = u.discriminator.common.type_id;
    std::string disc;
    std::map<int32_t, std::string> enum_labels;  // for an enum discriminator
    if (const char* p = Primitive(dti._d)) {
      disc = p;
    } else if (dti._d == DDS_XTypes_EK_COMPLETE && Resolve(dti)._d == DDS_XTypes_TK_ENUM) {
      Define(dti);
      const auto& e = Resolve(dti)._u.enumerated_type;
      disc = Qualified(e.header.detail.type_name);
      // Labels are the bare enumerator names: the omgidl parser looks them up in the enum's own
      // scope and refuses "module::LITERAL" (standard IDL's spelling when scopes differ).
      for (uint32_t i = 0; i < e.literal_seq._length; ++i)
        enum_labels[e.literal_seq._buffer[i].common.value] = e.literal_seq._buffer[i].detail.name;
    } else {
      throw Unsupported("a union discriminator that is not an integer, char, boolean or enum");
    }
    std::string body = Extensibility(u.union_flags) + "union " + name + " switch (" + disc + ") {";
    for (uint32_t i = 0; i < u.member_seq._length; ++i) {
      const auto& m = u.member_seq._buffer[i];
      for (uint32_t k = 0; k < m.common.label_seq._length; ++k) {
        const int32_t label = m.common.label_seq._buffer[k];
        body += " case " + (enum_labels.count(label) ? enum_labels[label] : std::to_string(label)) +
                ":";
      }
      if (m.common.member_flags & DDS_XTypes_IS_DEFAULT) body += " default:";
      std::string dims;
      const std::string t = Ref(m.common.type_id, &dims);
      body += " " + t + " " + m.detail.name + dims + ";";
    }
    return body + " };";
  }

  dds_entity_t participant_;
  dds_duration_t timeout_;
  std::map<Hash, dds_typeobj_t*> objects_;
  std::set<Hash> done_, open_;
  std::string out_;
};

}  // namespace

std::optional<std::string> IdlFromTypeInformation(dds_entity_t participant,
                                                  const dds_typeinfo_t* type_info,
                                                  dds_duration_t timeout, std::string* why) {
  const ddsi_typeid_t* complete = ddsi_typeinfo_complete_typeid(type_info);
  if (!complete) {
    *why = "the type information has no complete type";
    return std::nullopt;
  }
  try {
    IdlWriter w(participant, timeout);
    return w.Top(complete->x);
  } catch (const Unsupported& e) {
    *why = std::string("IDL text cannot express it for the omgidl readers: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace mcsp::transport
