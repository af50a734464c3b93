// An exact identity for a query: every field, doubles by their bits. Two queries with equal
// fingerprints get equal results (a solve is a pure function of its query), so an answer
// computed ahead of time can stand in for a solve.
#pragma once

#include <string>

#include "core/inverse_stance_query.h"

namespace mcsp {

std::string QueryFingerprint(const InverseStanceQuery& query);

}  // namespace mcsp
