#include "io/protobuf_input.h"

#include <google/protobuf/io/tokenizer.h>

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace mcsp {
namespace {

namespace pb = google::protobuf;
using Tree = pb::TextFormat::ParseInfoTree;

class FirstError : public pb::io::ErrorCollector {
 public:
  explicit FirstError(const std::string& source) : source_(source) {}
  void AddError(int line, pb::io::ColumnNumber column, const std::string& message) override {
    if (first_.empty()) {
      // Protobuf reports 0-based positions.
      first_ = source_ + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " +
               message;
    }
  }
  void AddWarning(int, pb::io::ColumnNumber, const std::string&) override {}
  const std::string& first() const { return first_; }

 private:
  const std::string& source_;
  std::string first_;
};

std::string Number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << v;
  return s.str();
}

void Walk(const pb::Message& msg, const std::string& source, const Tree* tree,
          const std::string& path) {
  const pb::Reflection* r = msg.GetReflection();
  std::vector<const pb::FieldDescriptor*> fields;
  r->ListFields(msg, &fields);
  for (const pb::FieldDescriptor* f : fields) {
    const int count = f->is_repeated() ? r->FieldSize(msg, f) : 1;
    for (int i = 0; i < count; ++i) {
      const int index = f->is_repeated() ? i : -1;
      // Built only where needed: a plan or scenario holds many numbers and few messages.
      auto name = [&] {
        return (path.empty() ? "" : path + ".") + f->name() +
               (index >= 0 ? "[" + std::to_string(i) + "]" : "");
      };
      double value = 0.0;
      switch (f->cpp_type()) {
        case pb::FieldDescriptor::CPPTYPE_DOUBLE:
          value = f->is_repeated() ? r->GetRepeatedDouble(msg, f, i) : r->GetDouble(msg, f);
          break;
        case pb::FieldDescriptor::CPPTYPE_FLOAT:
          value = f->is_repeated() ? r->GetRepeatedFloat(msg, f, i) : r->GetFloat(msg, f);
          break;
        case pb::FieldDescriptor::CPPTYPE_MESSAGE: {
          const pb::Message& sub =
              f->is_repeated() ? r->GetRepeatedMessage(msg, f, i) : r->GetMessage(msg, f);
          Walk(sub, source, tree ? tree->GetTreeForNested(f, index) : nullptr, name());
          continue;
        }
        default:
          continue;
      }
      if (std::isfinite(value)) continue;
      std::string at = source;
      if (tree) {
        const pb::TextFormat::ParseLocation loc = tree->GetLocation(f, index);
        if (loc.line >= 0)
          at += ":" + std::to_string(loc.line + 1) + ":" + std::to_string(loc.column + 1);
      }
      throw InputError(at + ": " + name() + ": " + Number(value) + " is not a finite number");
    }
  }
}

}  // namespace

void ParseTextInput(const std::string& text, const std::string& source, pb::Message* msg,
                    Tree* tree) {
  FirstError errors(source);
  Tree own;
  Tree* locations = tree ? tree : &own;
  pb::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  parser.WriteLocationsTo(locations);
  if (!parser.ParseFromString(text, msg)) {
    throw InputError(errors.first().empty()
                         ? source + ": cannot parse as text format " + msg->GetTypeName()
                         : errors.first());
  }
  CheckFiniteNumbers(*msg, source, locations);
}

void ParseBinaryInput(const std::string& bytes, const std::string& source, pb::Message* msg) {
  MCSP_THROW_UNLESS(msg->ParseFromString(bytes),
                    source + ": not a binary " + msg->GetTypeName() + " (protobuf wire format)");
  CheckFiniteNumbers(*msg, source);
}

void CheckFiniteNumbers(const pb::Message& msg, const std::string& source, const Tree* tree) {
  Walk(msg, source, tree, "");
}

}  // namespace mcsp
