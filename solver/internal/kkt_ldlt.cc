#include "solver/internal/kkt_ldlt.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

extern "C" {
void dsytrf_(const char* uplo, const int* n, double* a, const int* lda, int* ipiv, double* work,
             const int* lwork, int* info);
void dsytrs_(const char* uplo, const int* n, const int* nrhs, const double* a, const int* lda,
             const int* ipiv, double* b, const int* ldb, int* info);
}

namespace mcsp::internal {
namespace {

// Dense work, and the analysis's clique updates, grow as n^3: past this a sparse solver (MUMPS)
// is the right tool, and the caller (internal/ipopt_adapter.cc, 500 rows) picks it long before.
// The bound keeps a call with a larger matrix from running for minutes or allocating gigabytes.
constexpr int kMaxDimension = 1500;
constexpr int64_t kMaxEntries = int64_t{1} << 28;
constexpr int kLapackBlock = 64;  // dsytrf's work per row

// iw: a header, then per-block pivot indices, list pointers, the dense rows, their pivots and
// the sparse rows' L index lists. Fixed offsets from n keep the solve free of searching.
constexpr int kMagic = 0x6d637370;  // "mcsp"
constexpr int kHeader = 10;
enum Header { kMagicAt, kN, kBlocks, kDense, kFactorLo, kFactorHi, kListLength };
int64_t BlocksAt() { return kHeader; }                          // 2 per block: k, l (or -1)
int64_t PointersAt(int n) { return kHeader + 2 * int64_t{n}; }  // blocks + 1
int64_t DenseRowsAt(int n) { return kHeader + 3 * int64_t{n} + 1; }
int64_t DensePivotsAt(int n) { return kHeader + 4 * int64_t{n} + 1; }
int64_t ListsAt(int n) { return kHeader + 5 * int64_t{n} + 1; }

// a: the values [0, nz), then the full n x n matrix (column major) whose columns of eliminated
// rows keep L and whose pivots keep D, then the dense part's factor and dsytrf's work.
int64_t FactorOffset(int64_t nz) { return nz; }

int64_t DoublesNeeded(int n, int64_t nz, int dense) {
  const int64_t r = dense;
  // K, R, dsytrf's work, R's row scales.
  return FactorOffset(nz) + int64_t{n} * n + r * r + kLapackBlock * std::max<int64_t>(r, 1) + r;
}

bool StructureInRange(const KktStructure& s) {
  return s.n >= 1 && s.n <= kMaxDimension && s.nz >= 0 && s.nz <= kMaxEntries &&
         (s.nz == 0 || (s.irn != nullptr && s.icn != nullptr));
}

// Symmetric adjacency as bit rows, for the analysis only.
class BitGraph {
 public:
  explicit BitGraph(int n) : words_((n + 63) / 64), bits_(static_cast<size_t>(n) * words_, 0) {}
  void Set(int i, int j) { bits_[Index(i, j)] |= Bit(j); }
  void Clear(int i, int j) { bits_[Index(i, j)] &= ~Bit(j); }
  bool Test(int i, int j) const { return (bits_[Index(i, j)] & Bit(j)) != 0; }
  int Degree(int i) const {
    int d = 0;
    for (int w = 0; w < words_; ++w)
      d += __builtin_popcountll(bits_[static_cast<size_t>(i) * words_ + w]);
    return d;
  }
  template <class F>
  void ForEachNeighbour(int i, F f) const {
    for (int w = 0; w < words_; ++w) {
      uint64_t word = bits_[static_cast<size_t>(i) * words_ + w];
      while (word != 0) {
        const int b = __builtin_ctzll(word);
        f(w * 64 + b);
        word &= word - 1;
      }
    }
  }

 private:
  size_t Index(int i, int j) const {
    return static_cast<size_t>(i) * words_ + static_cast<size_t>(j) / 64;
  }
  static uint64_t Bit(int j) { return uint64_t{1} << (j % 64); }
  int words_;
  std::vector<uint64_t> bits_;
};

// A row goes to the sparse phase while its degree is at most this: eliminating it costs about
// degree^2, keeping it in the dense part about remaining^2.
int DegreeCap(int remaining) { return std::max(8, (remaining - 1) / 2); }

}  // namespace

KktAnalysis AnalyseKkt(const KktStructure& s, int* order) {
  KktAnalysis out;
  if (!StructureInRange(s) || order == nullptr) return out;
  const int n = s.n;
  BitGraph g(n);
  for (int64_t e = 0; e < s.nz; ++e) {
    const int i = s.irn[e] - 1, j = s.icn[e] - 1;
    if (i < 0 || i >= n || j < 0 || j >= n || i == j) continue;
    g.Set(i, j);
    g.Set(j, i);
  }
  std::vector<int> degree(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) degree[static_cast<size_t>(i)] = g.Degree(i);
  std::vector<char> alive(static_cast<size_t>(n), 1);
  std::vector<int> neighbours;
  int remaining = n, chosen = 0;
  while (remaining > 0) {
    int best = -1;
    for (int i = 0; i < n; ++i) {
      if (alive[static_cast<size_t>(i)] &&
          (best < 0 || degree[static_cast<size_t>(i)] < degree[static_cast<size_t>(best)]))
        best = i;
    }
    if (degree[static_cast<size_t>(best)] > DegreeCap(remaining)) break;
    neighbours.clear();
    g.ForEachNeighbour(best, [&](int j) { neighbours.push_back(j); });
    for (int u : neighbours) {
      g.Clear(u, best);
      for (int v : neighbours) {
        if (u != v) g.Set(u, v);
      }
    }
    for (int u : neighbours) degree[static_cast<size_t>(u)] = g.Degree(u);
    alive[static_cast<size_t>(best)] = 0;
    order[chosen++] = best;
    --remaining;
  }
  for (int i = chosen; i < n; ++i) order[i] = -1;
  order[2 * n] = chosen;
  out.ok = true;
  out.doubles_needed = DoublesNeeded(n, s.nz, n);
  // Deferred rows change the lists, so ask for their bound (each list is shorter than the rows
  // remaining): a factorization never comes back short of room (Ipopt's reallocation after a
  // short MA27 call was seen to leave the matrix values behind).
  out.ints_needed = ListsAt(n) + int64_t{n} * (n + 1) / 2;
  return out;
}

KktFactorResult FactorKkt(const KktStructure& s, const int* order, const KktFactorOptions& options,
                          double* a, int64_t la, int* iw, int64_t liw, int* scratch) {
  KktFactorResult out;
  if (!StructureInRange(s) || order == nullptr || a == nullptr || iw == nullptr ||
      scratch == nullptr) {
    return out;
  }
  const int n = s.n;
  const int chosen = order[2 * n];
  if (chosen < 0 || chosen > n) return out;
  for (int t = 0; t < chosen; ++t) {
    if (order[t] < 0 || order[t] >= n) return out;
  }
  const int64_t least = DoublesNeeded(n, s.nz, 0);
  if (la < least) {
    out.status = KktFactorStatus::kNeedMoreDoubles;
    out.needed = DoublesNeeded(n, s.nz, n);
    return out;
  }
  if (liw < ListsAt(n)) {
    out.status = KktFactorStatus::kNeedMoreInts;
    out.needed = ListsAt(n) + n;
    return out;
  }

  // Assemble the full symmetric matrix.
  double* K = a + FactorOffset(s.nz);
  auto at = [&](int i, int j) -> double& { return K[int64_t{j} * n + i]; };
  std::fill(K, K + int64_t{n} * n, 0.0);
  for (int64_t e = 0; e < s.nz; ++e) {
    const int i = s.irn[e] - 1, j = s.icn[e] - 1;
    if (i < 0 || i >= n || j < 0 || j >= n) continue;
    at(i, j) += a[e];
    if (i != j) at(j, i) += a[e];
  }
  for (int64_t e = 0; e < int64_t{n} * n; ++e) {
    if (!std::isfinite(K[e])) return out;
  }
  constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
  const double u = std::clamp(options.pivot_threshold, 1e-12, 0.5);

  int* eliminated = scratch;  // 1 once a row is pivoted
  int* list = scratch + n;
  std::fill(eliminated, eliminated + n, 0);
  int remaining = n, blocks = 0, negative = 0;
  int64_t list_length = 0;
  bool short_of_ints = false;
  int* block_at = iw + BlocksAt();
  int* pointer_at = iw + PointersAt(n);
  int* lists = iw + ListsAt(n);
  const int64_t list_room = liw - ListsAt(n);

  // The remaining rows with a nonzero in column c (c and `skip` excepted), and their largest.
  // Rows already eliminated are zero in every remaining column (each pivot clears its row), so
  // the scan needs no test of them.
  auto gather = [&](int c, int skip, int* into, int count, double* largest_entry) {
    double m = 0.0;
    for (int j = 0; j < n; ++j) {
      const double v = at(j, c);
      if (v == 0.0 || j == c || j == skip) continue;
      m = std::max(m, std::abs(v));
      if (into != nullptr) into[count] = j;
      ++count;
    }
    *largest_entry = m;
    return count;
  };

  for (int t = 0; t < chosen; ++t) {
    const int k = order[t];
    if (eliminated[k]) continue;
    double col_max = 0.0;
    int len = gather(k, -1, list, 0, &col_max);
    const double d = at(k, k);
    int l = -1;
    double p = 0.0, q = 0.0, r = 0.0, det = 0.0;  // a 2x2 pivot [p q; q r] with k and l
    // Each sparse pivot is judged against its own rows: a barrier's slack weights span 1e-12
    // to 1e12 in one matrix, so no tolerance relative to the whole matrix fits them all.
    if (!(d != 0.0 && col_max * u <= std::abs(d))) {
      // No 1x1 pivot: try k with the row of its largest entry (Duff-Reid test).
      for (int i = 0; i < len; ++i) {
        if (l < 0 || std::abs(at(list[i], k)) > std::abs(at(l, k))) l = list[i];
      }
      if (l < 0) continue;
      double k_max = 0.0, l_max = 0.0;
      gather(k, l, nullptr, 0, &k_max);
      const int l_len = gather(l, k, nullptr, 0, &l_max);
      if (l_len > DegreeCap(remaining)) continue;
      p = at(k, k);
      q = at(l, k);
      r = at(l, l);
      det = p * r - q * q;
      const double half_trace = 0.5 * (p + r);
      const double spread = std::hypot(0.5 * (p - r), q);
      const double small_eigen =
          std::min(std::abs(half_trace - spread), std::abs(half_trace + spread));
      const double large_eigen = std::abs(half_trace) + spread;
      if (!(small_eigen > kEpsilon * large_eigen) || det == 0.0) continue;
      // |P^-1| (k_max, l_max) <= 1/u elementwise bounds the L entries.
      if ((std::abs(r) * k_max + std::abs(q) * l_max) * u > std::abs(det) ||
          (std::abs(q) * k_max + std::abs(p) * l_max) * u > std::abs(det)) {
        continue;
      }
      // The union of both columns' rows.
      len = 0;
      for (int j = 0; j < n; ++j) {
        if ((at(j, k) != 0.0 || at(j, l) != 0.0) && j != k && j != l) list[len++] = j;
      }
    }
    if (list_length + len > list_room) short_of_ints = true;
    if (l < 0) {
      // Column by column: K(j, c) -= K(j, k) L(c, k), L(c, k) = K(c, k) / d.
      for (int y = 0; y < len; ++y) {
        const int c = list[y];
        const double lck = at(c, k) / d;
        for (int x = 0; x < len; ++x) at(list[x], c) -= at(list[x], k) * lck;
      }
      for (int x = 0; x < len; ++x) {
        at(list[x], k) /= d;
        at(k, list[x]) = 0.0;
      }
      if (d < 0.0) ++negative;
      eliminated[k] = 1;
      --remaining;
    } else {
      // K(j, c) -= (K(j, k), K(j, l)) (L(c, k), L(c, l)), L(c, .) = P^-1 (K(c, k), K(c, l)).
      for (int y = 0; y < len; ++y) {
        const int c = list[y];
        const double lck = (at(c, k) * r - at(c, l) * q) / det;
        const double lcl = (at(c, l) * p - at(c, k) * q) / det;
        for (int x = 0; x < len; ++x) {
          const int j = list[x];
          at(j, c) -= at(j, k) * lck + at(j, l) * lcl;
        }
      }
      for (int x = 0; x < len; ++x) {
        const int j = list[x];
        const double ljk = (at(j, k) * r - at(j, l) * q) / det;
        const double ljl = (at(j, l) * p - at(j, k) * q) / det;
        at(j, k) = ljk;
        at(j, l) = ljl;
        at(k, j) = at(l, j) = 0.0;
      }
      negative += det < 0.0 ? 1 : (p + r < 0.0 ? 2 : 0);
      eliminated[k] = eliminated[l] = 1;
      remaining -= 2;
    }
    block_at[2 * blocks] = k;
    block_at[2 * blocks + 1] = l;
    pointer_at[blocks] = static_cast<int>(std::min<int64_t>(list_length, INT32_MAX));
    if (!short_of_ints) std::copy(list, list + len, lists + list_length);
    list_length += len;
    ++blocks;
  }
  pointer_at[blocks] = static_cast<int>(std::min<int64_t>(list_length, INT32_MAX));
  out.sparse_pivots = n - remaining;
  out.dense_rows = remaining;
  if (short_of_ints) {
    out.status = KktFactorStatus::kNeedMoreInts;
    out.needed = ListsAt(n) + list_length + n;
    return out;
  }
  if (la < DoublesNeeded(n, s.nz, remaining)) {
    out.status = KktFactorStatus::kNeedMoreDoubles;
    out.needed = DoublesNeeded(n, s.nz, n);
    return out;
  }

  // The dense part: the rows left, in index order, by Bunch-Kaufman.
  const int r = remaining;
  int* dense_rows = iw + DenseRowsAt(n);
  int* pivots = iw + DensePivotsAt(n);
  for (int j = 0, c = 0; j < n; ++j) {
    if (!eliminated[j]) dense_rows[c++] = j;
  }
  double* R = K + int64_t{n} * n;
  double* work = R + int64_t{r} * r;
  int zeros = 0;
  if (r > 0) {
    for (int c = 0; c < r; ++c) {
      for (int i = c; i < r; ++i) R[int64_t{c} * r + i] = at(dense_rows[i], dense_rows[c]);
    }
    // A dense pivot counts as zero (singular) when it is rounding noise of its own rows: the
    // rows' scales differ by many decades (bound multipliers, Ipopt's regularization), so a
    // tolerance relative to the whole matrix would call well-posed rows singular.
    const int lwork = kLapackBlock * r;
    double* scale = work + lwork;
    std::fill(scale, scale + r, 0.0);
    for (int c = 0; c < r; ++c) {
      for (int i = c; i < r; ++i) {
        const double v = std::abs(R[int64_t{c} * r + i]);
        scale[i] = std::max(scale[i], v);
        scale[c] = std::max(scale[c], v);
      }
    }
    int info = 0;
    dsytrf_("L", &r, R, &r, pivots, work, &lwork, &info);
    if (info < 0) return out;
    // Which original dense row sits at each pivot position after Bunch-Kaufman's interchanges.
    int* origin = list;
    for (int i = 0; i < r; ++i) origin[i] = i;
    for (int i = 0; i < r;) {
      if (pivots[i] > 0) {
        std::swap(origin[i], origin[pivots[i] - 1]);
        ++i;
      } else {
        std::swap(origin[i + 1], origin[-pivots[i] - 1]);
        i += 2;
      }
    }
    auto zero_at = [&](int i) {
      return std::max(scale[origin[i]], std::numeric_limits<double>::min()) * r * kEpsilon;
    };
    for (int i = 0; i < r;) {
      if (pivots[i] > 0) {
        const double d = R[int64_t{i} * r + i];
        if (!(std::abs(d) > zero_at(i))) {
          ++zeros;
        } else if (d < 0.0) {
          ++negative;
        }
        ++i;
      } else {
        const double p = R[int64_t{i} * r + i], q = R[int64_t{i} * r + i + 1],
                     w = R[int64_t{i + 1} * r + i + 1];
        const double half_trace = 0.5 * (p + w), spread = std::hypot(0.5 * (p - w), q);
        const double zero = std::max(zero_at(i), zero_at(i + 1));
        for (const double e : {half_trace - spread, half_trace + spread}) {
          if (!(std::abs(e) > zero)) {
            ++zeros;
          } else if (e < 0.0) {
            ++negative;
          }
        }
        i += 2;
      }
    }
  }
  iw[kMagicAt] = kMagic;
  iw[kN] = n;
  iw[kBlocks] = blocks;
  iw[kDense] = r;
  const int64_t f = FactorOffset(s.nz);
  iw[kFactorLo] = static_cast<int>(f & 0x7fffffff);
  iw[kFactorHi] = static_cast<int>(f >> 31);
  iw[kListLength] = static_cast<int>(list_length);
  out.negative_eigenvalues = negative;
  out.rank = n - zeros;
  out.status = zeros > 0 ? KktFactorStatus::kSingular : KktFactorStatus::kOk;
  return out;
}

bool SolveKkt(int n, const double* a, int64_t la, const int* iw, int64_t liw, double* rhs,
              double* work) {
  if (n < 1 || n > kMaxDimension || a == nullptr || iw == nullptr || rhs == nullptr ||
      work == nullptr || liw < ListsAt(n) || iw[kMagicAt] != kMagic || iw[kN] != n) {
    return false;
  }
  const int blocks = iw[kBlocks], r = iw[kDense];
  const int64_t f = (int64_t{iw[kFactorHi]} << 31) | iw[kFactorLo];
  const int64_t list_length = iw[kListLength];
  if (blocks < 0 || blocks > n || r < 0 || r > n || f < 0 || list_length < 0 ||
      ListsAt(n) + list_length > liw || f + int64_t{n} * n + int64_t{r} * r > la) {
    return false;
  }
  const double* K = a + f;
  auto at = [&](int i, int j) { return K[int64_t{j} * n + i]; };
  const int* block_at = iw + BlocksAt();
  const int* pointer_at = iw + PointersAt(n);
  const int* lists = iw + ListsAt(n);

  // The arrays are Ipopt's and only this file writes them; a cheap check keeps a stray write
  // from turning into an out-of-range access.
  for (int b = 0; b < blocks; ++b) {
    const int k = block_at[2 * b], l = block_at[2 * b + 1];
    if (k < 0 || k >= n || l < -1 || l >= n || pointer_at[b] < 0 ||
        pointer_at[b] > pointer_at[b + 1] || pointer_at[b + 1] > list_length) {
      return false;
    }
  }
  for (int b = 0; b < blocks; ++b) {
    const int k = block_at[2 * b], l = block_at[2 * b + 1];
    for (int x = pointer_at[b]; x < pointer_at[b + 1]; ++x) {
      const int j = lists[x];
      rhs[j] -= at(j, k) * rhs[k] + (l >= 0 ? at(j, l) * rhs[l] : 0.0);
    }
  }
  for (int b = 0; b < blocks; ++b) {
    const int k = block_at[2 * b], l = block_at[2 * b + 1];
    if (l < 0) {
      rhs[k] /= at(k, k);
    } else {
      const double p = at(k, k), q = at(l, k), s = at(l, l);
      const double det = p * s - q * q;
      const double xk = (s * rhs[k] - q * rhs[l]) / det;
      const double xl = (p * rhs[l] - q * rhs[k]) / det;
      rhs[k] = xk;
      rhs[l] = xl;
    }
  }
  if (r > 0) {
    const int* dense_rows = iw + DenseRowsAt(n);
    const int* pivots = iw + DensePivotsAt(n);
    const double* R = K + int64_t{n} * n;
    for (int i = 0; i < r; ++i) work[i] = rhs[dense_rows[i]];
    const int one = 1;
    int info = 0;
    dsytrs_("L", &r, &one, R, &r, pivots, work, &r, &info);
    for (int i = 0; i < r; ++i) rhs[dense_rows[i]] = work[i];
  }
  for (int b = blocks - 1; b >= 0; --b) {
    const int k = block_at[2 * b], l = block_at[2 * b + 1];
    double sk = 0.0, sl = 0.0;
    for (int x = pointer_at[b]; x < pointer_at[b + 1]; ++x) {
      const int j = lists[x];
      sk += at(j, k) * rhs[j];
      if (l >= 0) sl += at(j, l) * rhs[j];
    }
    rhs[k] -= sk;
    if (l >= 0) rhs[l] -= sl;
  }
  return true;
}

}  // namespace mcsp::internal
