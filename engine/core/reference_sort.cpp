// graspscope: engine/core/reference_sort.cpp — written from the published algorithms (GCC 12's
// <bits/stl_algo.h> introsort and numpy 1.24's npysort/quicksort.cpp aquicksort): the same
// pivots, partitions, depth limits, heap fallbacks and insertion sorts, so that equal keys end
// in the same places.
#include "engine/core/reference_sort.h"

#include <algorithm>
#include <cstdint>
#include <utility>

namespace graspscope {
namespace {

// ---- libstdc++ std::sort --------------------------------------------------------------------
namespace gnu {

constexpr std::ptrdiff_t kThreshold = 16;  // _S_threshold

template <class T, class Less>
void unguardedLinearInsert(T* last, Less less) {
  T val = std::move(*last);
  T* next = last - 1;
  while (less(val, *next)) {
    *last = std::move(*next);
    last = next;
    --next;
  }
  *last = std::move(val);
}

template <class T, class Less>
void insertionSort(T* first, T* last, Less less) {
  if (first == last) return;
  for (T* i = first + 1; i != last; ++i) {
    if (less(*i, *first)) {
      T val = std::move(*i);
      std::move_backward(first, i, i + 1);
      *first = std::move(val);
    } else {
      unguardedLinearInsert(i, less);
    }
  }
}

template <class T, class Less>
void finalInsertionSort(T* first, T* last, Less less) {
  if (last - first > kThreshold) {
    insertionSort(first, first + kThreshold, less);
    for (T* i = first + kThreshold; i != last; ++i)
      unguardedLinearInsert(i, less);
  } else {
    insertionSort(first, last, less);
  }
}

template <class T, class Less>
void pushHeap(T* first, std::ptrdiff_t hole, std::ptrdiff_t top, T value, Less less) {
  std::ptrdiff_t parent = (hole - 1) / 2;
  while (hole > top && less(first[parent], value)) {
    first[hole] = std::move(first[parent]);
    hole = parent;
    parent = (hole - 1) / 2;
  }
  first[hole] = std::move(value);
}

template <class T, class Less>
void adjustHeap(T* first, std::ptrdiff_t hole, std::ptrdiff_t len, T value, Less less) {
  const std::ptrdiff_t top = hole;
  std::ptrdiff_t child = hole;
  while (child < (len - 1) / 2) {
    child = 2 * (child + 1);
    if (less(first[child], first[child - 1])) --child;
    first[hole] = std::move(first[child]);
    hole = child;
  }
  if ((len & 1) == 0 && child == (len - 2) / 2) {
    child = 2 * (child + 1);
    first[hole] = std::move(first[child - 1]);
    hole = child - 1;
  }
  pushHeap(first, hole, top, std::move(value), less);
}

template <class T, class Less>
void popHeap(T* first, T* last, T* result, Less less) {
  T value = std::move(*result);
  *result = std::move(*first);
  adjustHeap(first, 0, last - first, std::move(value), less);
}

// __partial_sort(first, last, last): make_heap, then sort_heap (the heap_select loop is empty).
template <class T, class Less>
void heapSort(T* first, T* last, Less less) {
  const std::ptrdiff_t len = last - first;
  if (len >= 2) {
    for (std::ptrdiff_t parent = (len - 2) / 2;; --parent) {
      T value = std::move(first[parent]);
      adjustHeap(first, parent, len, std::move(value), less);
      if (parent == 0) break;
    }
  }
  while (last - first > 1) {
    --last;
    popHeap(first, last, last, less);
  }
}

template <class T, class Less>
void moveMedianToFirst(T* result, T* a, T* b, T* c, Less less) {
  if (less(*a, *b)) {
    if (less(*b, *c))
      std::iter_swap(result, b);
    else if (less(*a, *c))
      std::iter_swap(result, c);
    else
      std::iter_swap(result, a);
  } else if (less(*a, *c)) {
    std::iter_swap(result, a);
  } else if (less(*b, *c)) {
    std::iter_swap(result, c);
  } else {
    std::iter_swap(result, b);
  }
}

template <class T, class Less>
T* unguardedPartition(T* first, T* last, T* pivot, Less less) {
  while (true) {
    while (less(*first, *pivot))
      ++first;
    --last;
    while (less(*pivot, *last))
      --last;
    if (!(first < last)) return first;
    std::iter_swap(first, last);
    ++first;
  }
}

template <class T, class Less>
void introsortLoop(T* first, T* last, std::ptrdiff_t depth, Less less) {
  while (last - first > kThreshold) {
    if (depth == 0) {
      heapSort(first, last, less);
      return;
    }
    --depth;
    T* mid = first + (last - first) / 2;
    moveMedianToFirst(first, first + 1, mid, last - 1, less);
    T* cut = unguardedPartition(first + 1, last, first, less);
    introsortLoop(cut, last, depth, less);
    last = cut;
  }
}

std::ptrdiff_t floorLog2(std::ptrdiff_t n) {
  std::ptrdiff_t k = 0;
  while (n >>= 1)
    ++k;
  return k;
}

template <class T, class Less>
void sort(T* first, T* last, Less less) {
  if (first == last) return;
  introsortLoop(first, last, floorLog2(last - first) * 2, less);
  finalInsertionSort(first, last, less);
}

}  // namespace gnu

// ---- numpy 1.24 aquicksort -----------------------------------------------------------------
namespace np {

constexpr std::ptrdiff_t kSmallQuicksort = 15;  // SMALL_QUICKSORT
constexpr int kStack = 128;                     // PYA_QS_STACK

// DOUBLE_LT: NaN sorts after every number.
inline bool less(double a, double b) {
  return a < b || (b != b && a == a);
}

void aheapsort(const double* v, std::int64_t* tosort, std::ptrdiff_t n) {
  std::int64_t* a = tosort - 1;  // 1-based heap indexing
  std::ptrdiff_t i, j, l;
  std::int64_t tmp;
  for (l = n >> 1; l > 0; --l) {
    tmp = a[l];
    for (i = l, j = l << 1; j <= n;) {
      if (j < n && less(v[a[j]], v[a[j + 1]])) j += 1;
      if (less(v[tmp], v[a[j]])) {
        a[i] = a[j];
        i = j;
        j += j;
      } else {
        break;
      }
    }
    a[i] = tmp;
  }
  for (; n > 1;) {
    tmp = a[n];
    a[n] = a[1];
    n -= 1;
    for (i = 1, j = 2; j <= n;) {
      if (j < n && less(v[a[j]], v[a[j + 1]])) j++;
      if (less(v[tmp], v[a[j]])) {
        a[i] = a[j];
        i = j;
        j += j;
      } else {
        break;
      }
    }
    a[i] = tmp;
  }
}

void aquicksort(const double* v, std::int64_t* tosort, std::ptrdiff_t num) {
  std::int64_t* pl = tosort;
  std::int64_t* pr = tosort + num - 1;
  std::int64_t* stack[kStack];
  std::int64_t** sptr = stack;
  int depth[kStack];
  int* psdepth = depth;
  int cdepth = static_cast<int>(gnu::floorLog2(num)) * 2;  // npy_get_msb(num) * 2
  for (;;) {
    if (cdepth < 0) {
      aheapsort(v, pl, pr - pl + 1);
    } else {
      while ((pr - pl) > kSmallQuicksort) {
        std::int64_t* pm = pl + ((pr - pl) >> 1);
        if (less(v[*pm], v[*pl])) std::swap(*pm, *pl);
        if (less(v[*pr], v[*pm])) std::swap(*pr, *pm);
        if (less(v[*pm], v[*pl])) std::swap(*pm, *pl);
        const double vp = v[*pm];
        std::int64_t* pi = pl;
        std::int64_t* pj = pr - 1;
        std::swap(*pm, *pj);
        for (;;) {
          do {
            ++pi;
          } while (less(v[*pi], vp));
          do {
            --pj;
          } while (less(vp, v[*pj]));
          if (pi >= pj) break;
          std::swap(*pi, *pj);
        }
        std::swap(*pi, *(pr - 1));
        // Push the larger partition, continue with the smaller one.
        if (pi - pl < pr - pi) {
          *sptr++ = pi + 1;
          *sptr++ = pr;
          pr = pi - 1;
        } else {
          *sptr++ = pl;
          *sptr++ = pi - 1;
          pl = pi + 1;
        }
        *psdepth++ = --cdepth;
      }
      for (std::int64_t* pi = pl + 1; pi <= pr; ++pi) {
        const std::int64_t vi = *pi;
        const double vp = v[vi];
        std::int64_t* pj = pi;
        std::int64_t* pk = pi - 1;
        while (pj > pl && less(vp, v[*pk]))
          *pj-- = *pk--;
        *pj = vi;
      }
    }
    if (sptr == stack) break;
    pr = *(--sptr);
    pl = *(--sptr);
    cdepth = *(--psdepth);
  }
}

}  // namespace np
}  // namespace

std::vector<std::size_t> libstdcxxSortDescending(const std::vector<double>& scores) {
  struct Record {
    std::size_t arg;
    double score;
  };
  std::vector<Record> r(scores.size());
  for (std::size_t i = 0; i < scores.size(); ++i)
    r[i] = {i, scores[i]};
  gnu::sort(r.data(), r.data() + r.size(),
            [](const Record& a, const Record& b) { return a.score > b.score; });
  std::vector<std::size_t> out(r.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    out[i] = r[i].arg;
  return out;
}

std::vector<std::size_t> numpyArgsort(const std::vector<double>& values) {
  std::vector<std::int64_t> idx(values.size());
  for (std::size_t i = 0; i < idx.size(); ++i)
    idx[i] = static_cast<std::int64_t>(i);
  if (values.size() > 1)
    np::aquicksort(values.data(), idx.data(), static_cast<std::ptrdiff_t>(values.size()));
  return std::vector<std::size_t>(idx.begin(), idx.end());
}

std::vector<std::size_t> numpyArgsortReversed(const std::vector<double>& values) {
  std::vector<std::size_t> order = numpyArgsort(values);
  std::reverse(order.begin(), order.end());
  return order;
}

std::vector<std::size_t> numpyArgsortOfNegated(const std::vector<double>& values) {
  std::vector<double> negated(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    negated[i] = -values[i];
  return numpyArgsort(negated);
}

}  // namespace graspscope
