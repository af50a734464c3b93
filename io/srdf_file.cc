#include "io/srdf_file.h"

#include <tinyxml.h>

#include "core/error.h"
#include "io/xml_text.h"

namespace mcsp {

std::vector<SrdfDisabledPair> ParseSrdfDisabledCollisions(const std::string& text,
                                                          const std::string& source) {
  CheckXmlText(text, source);
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) {
    throw InputError(source + ":" + std::to_string(doc.ErrorRow()) +
                     ": not an SRDF file: " + doc.ErrorDesc());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || robot->ValueStr() != "robot") {
    throw InputError(source + ":" + std::to_string(robot ? robot->Row() : 1) +
                     ": not an SRDF file: the root element must be <robot>");
  }
  std::vector<SrdfDisabledPair> out;
  for (const TiXmlElement* e = robot->FirstChildElement("disable_collisions"); e != nullptr;
       e = e->NextSiblingElement("disable_collisions")) {
    const char* a = e->Attribute("link1");
    const char* b = e->Attribute("link2");
    if (a == nullptr || b == nullptr || *a == '\0' || *b == '\0') {
      throw InputError(source + ":" + std::to_string(e->Row()) +
                       ": <disable_collisions> needs both link1 and link2");
    }
    out.push_back({a, b, e->Row()});
  }
  return out;
}

}  // namespace mcsp
