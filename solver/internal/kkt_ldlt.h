// Private: the LDL^T factorization of the symmetric indefinite KKT matrices Ipopt solves each
// iteration, written for systems of a few hundred rows. Ipopt's MA27 interface reaches it
// through internal/ma27_interface.h; nothing else uses it.
//
// Why not MUMPS: at this size MUMPS's fixed cost per call (its bookkeeping, not its arithmetic)
// was most of a posture solve. Here:
//  1. analysis (once per structure): a minimum-degree order of the rows whose degree stays small
//     (in a KKT matrix: the slacks, then most inequality rows);
//  2. factorization: those rows are eliminated in that order with 1x1 or 2x2 pivots under a
//     threshold test (Duff and Reid's), a row that fails it is deferred; what remains, the
//     deferred rows and the dense core (primal variables, equality rows, active inequalities),
//     is factored dense by LAPACK's Bunch-Kaufman dsytrf;
//  3. the inertia (negative eigenvalues) comes from the signs of the 1x1 pivots and of each 2x2
//     block's eigenvalues, which is what Ipopt's inertia correction needs.
// Every byte of state lives in the caller's arrays (a: doubles, iw: ints), so factorizations of
// different matrices can run on different threads at once.
#pragma once

#include <cstdint>

namespace mcsp::internal {

// The coordinates of one triangle of an N x N symmetric matrix, 1-based as MA27 takes them.
// Entries may repeat (their values add) and out-of-range ones are ignored, as in MA27.
struct KktStructure {
  int n = 0;
  int64_t nz = 0;
  const int* irn = nullptr;
  const int* icn = nullptr;
};

// Written by the analysis into `order` (3 n ints the caller keeps for the factorization).
struct KktAnalysis {
  bool ok = false;             // false: n or nz out of range (nothing written)
  int64_t doubles_needed = 0;  // for `a`, the values included
  int64_t ints_needed = 0;     // for `iw`
};

KktAnalysis AnalyseKkt(const KktStructure& s, int* order);

enum class KktFactorStatus {
  kOk,
  kSingular,         // a zero pivot: `rank` says how many are not
  kNeedMoreDoubles,  // a is too short: `needed` doubles
  kNeedMoreInts,     // iw is too short: `needed` ints
  kBadInput,         // order was not written by AnalyseKkt for this structure
};

struct KktFactorResult {
  KktFactorStatus status = KktFactorStatus::kBadInput;
  int rank = 0;
  int negative_eigenvalues = 0;
  int64_t needed = 0;
  int sparse_pivots = 0;  // rows eliminated before the dense part (diagnostics, tests)
  int dense_rows = 0;     // size of the dense part
};

struct KktFactorOptions {
  // Threshold of the sparse pivots' test: a pivot's L entries are at most 1 / threshold.
  double pivot_threshold = 1e-2;
};

// a[0, nz) holds the values of the structure's entries; the factor is written into a and iw.
// scratch: 2 n ints, used only during the call.
KktFactorResult FactorKkt(const KktStructure& s, const int* order, const KktFactorOptions& options,
                          double* a, int64_t la, int* iw, int64_t liw, int* scratch);

// Solves K x = rhs in place with the factor FactorKkt left in a and iw; work: n doubles.
// Returns false (rhs untouched) when iw holds no factor of an n x n matrix.
bool SolveKkt(int n, const double* a, int64_t la, const int* iw, int64_t liw, double* rhs,
              double* work);

}  // namespace mcsp::internal
