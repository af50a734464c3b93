// MoveIt's Semantic Robot Description Format: only the <disable_collisions link1 link2 reason/>
// elements are read, the pairs MoveIt's set-up assistant found never to need checking.
#pragma once

#include <string>
#include <vector>

namespace mcsp {

struct SrdfDisabledPair {
  std::string link1, link2;
  int line = 0;  // of the element in the file, for messages
};

// Throws InputError "source:line: ..." for text that is not XML, a root other than <robot>, or an
// element without both links. Other elements are skipped.
std::vector<SrdfDisabledPair> ParseSrdfDisabledCollisions(const std::string& text,
                                                          const std::string& source);

}  // namespace mcsp
