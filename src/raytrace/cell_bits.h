// Visibility images as bits: one 64-bit word per row of light cells (bit x = cell x; C <= 64).
#pragma once
#include <bit>
#include <cstdint>

namespace penumbra::raytrace {

using CellRow = uint64_t;

// The low `cells` bits set.
inline CellRow rowMask(int cells) { return cells >= 64 ? ~CellRow(0) : (CellRow(1) << cells) - 1; }

inline bool cellBit(const CellRow* rows, int cells, int c) { return (rows[c / cells] >> (c % cells)) & 1u; }

// Cells of row y having a 4-neighbour of the other value in `rows` (C rows of C cells).
inline CellRow boundaryRow(const CellRow* rows, int cells, int y) {
  const CellRow mask = rowMask(cells), p = rows[y];
  CellRow h = (p ^ (p >> 1)) & (mask >> 1);  // bit x: cells x and x + 1 differ
  CellRow out = h | (h << 1);
  if (y > 0) out |= p ^ rows[y - 1];
  if (y + 1 < cells) out |= p ^ rows[y + 1];
  return out & mask;
}

// Cells of row y having an 8-neighbour set in `rows` (C rows of C cells); the cells themselves
// are included only where a neighbour of theirs is set.
inline CellRow neighbourRow8(const CellRow* rows, int cells, int y) {
  CellRow column = 0;  // bit x: cell x of row y - 1, y or y + 1 set
  if (y > 0) column |= rows[y - 1];
  if (y + 1 < cells) column |= rows[y + 1];
  const CellRow beside = rows[y];
  return ((column | beside) << 1 | (column | beside) >> 1 | column) & rowMask(cells);
}

// The number of set bits (std::popcount without a library call on builds lacking POPCNT).
inline int cellCount(CellRow r) {
#if defined(__POPCNT__)
  return std::popcount(r);
#else
  r = r - ((r >> 1) & 0x5555555555555555ull);
  r = (r & 0x3333333333333333ull) + ((r >> 2) & 0x3333333333333333ull);
  r = (r + (r >> 4)) & 0x0f0f0f0f0f0f0f0full;
  return static_cast<int>((r * 0x0101010101010101ull) >> 56);
#endif
}

// Calls f(x) for every set bit x of r, lowest first.
template <typename F>
inline void forEachBit(CellRow r, const F& f) {
  while (r) {
    f(std::countr_zero(r));
    r &= r - 1;
  }
}

}  // namespace penumbra::raytrace
