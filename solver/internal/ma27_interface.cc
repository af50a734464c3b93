#include "solver/internal/ma27_interface.h"

#include <HSLLoader.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <mutex>

#include "solver/internal/kkt_ldlt.h"

namespace mcsp::internal {
namespace {

// MA27's INFO codes as Ipopt reads them (IpMa27TSolverInterface): 0 success, -3 / -4 integer /
// real workspace too small (INFO(2) the size needed; Ipopt grows it and calls again), 3 rank
// deficient (INFO(2) the rank), INFO(15) the number of negative eigenvalues; any other
// negative value is fatal. Ipopt passes 20 INFO entries.
constexpr int kInfoEntries = 20;
constexpr int kIntsShort = -3;
constexpr int kDoublesShort = -4;
constexpr int kRankDeficient = 3;
constexpr int kFatal = -1;

// KKT systems whose LA or LIW would not fit MA27's 32-bit integers are refused (fatal), like an
// N MA27 cannot hold; the caller uses MUMPS for systems that large anyway.
int ClampedSize(int64_t v) {
  return v > std::numeric_limits<int>::max() ? -1 : static_cast<int>(v);
}

void ClearInfo(int* info) { std::fill(info, info + kInfoEntries, 0); }

// ICNTL and CNTL: nothing of MA27's printing or tuning applies. CNTL(1), the pivot threshold,
// is Ipopt's ma27_pivtol, which Ipopt sets itself before each factorization.
void Ma27Id(int* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  cntl[0] = 1e-8;
}

void Ma27Ad(int* n, int* nz, const int* irn, const int* icn, int* /*iw*/, int* /*liw*/, int* ikeep,
            int* /*iw1*/, int* nsteps, int* iflag, int* /*icntl*/, double* /*cntl*/, int* info,
            double* ops) {
  ClearInfo(info);
  *ops = 0.0;
  *nsteps = 1;
  const KktAnalysis a = AnalyseKkt(KktStructure{*n, *nz, irn, icn}, ikeep);
  const int la = ClampedSize(a.doubles_needed), liw = ClampedSize(a.ints_needed);
  if (!a.ok || la < 0 || liw < 0) {
    info[0] = kFatal;
  } else {
    info[4] = la;
    info[5] = liw;
  }
  *iflag = info[0];
}

void Ma27Bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw,
            int* ikeep, int* nsteps, int* maxfrt, int* iw1, int* /*icntl*/, double* cntl,
            int* info) {
  ClearInfo(info);
  *nsteps = 1;
  *maxfrt = *n;  // ma27cd's W: n doubles, the dense rows' right-hand side
  KktFactorOptions options;
  // Ipopt raises ma27_pivtol when a solve was not accurate enough; the sparse pivots never take
  // a threshold below the default (their L entries stay below 100 in magnitude).
  options.pivot_threshold = std::max(options.pivot_threshold, cntl[0]);
  const KktFactorResult r =
      FactorKkt(KktStructure{*n, *nz, irn, icn}, ikeep, options, a, *la, iw, *liw, iw1);
  switch (r.status) {
    case KktFactorStatus::kOk:
      break;
    case KktFactorStatus::kSingular:
      info[0] = kRankDeficient;
      info[1] = r.rank;
      break;
    case KktFactorStatus::kNeedMoreDoubles:
    case KktFactorStatus::kNeedMoreInts: {
      const int needed = ClampedSize(r.needed);
      info[0] = needed < 0
                    ? kFatal
                    : (r.status == KktFactorStatus::kNeedMoreInts ? kIntsShort : kDoublesShort);
      info[1] = needed;
      break;
    }
    case KktFactorStatus::kBadInput:
      info[0] = kFatal;
      break;
  }
  info[14] = r.negative_eigenvalues;
}

void Ma27Cd(int* n, double* a, int* la, int* iw, int* liw, double* w, int* /*maxfrt*/, double* rhs,
            int* /*iw1*/, int* /*nsteps*/, int* /*icntl*/, double* /*cntl*/) {
  // A false return leaves rhs as it was; Ipopt's residual check then rejects the step.
  SolveKkt(*n, a, *la, iw, *liw, rhs, w);
}

}  // namespace

void RegisterOwnMa27() {
  static std::once_flag once;
  std::call_once(once, [] { LSL_setMA27(&Ma27Ad, &Ma27Bd, &Ma27Cd, &Ma27Id); });
}

}  // namespace mcsp::internal
