// The bulk box cut into spatial domains for processing events region by region
// (Engine::advance_to with EngineTuning::domains_x/z; docs/MODEL.md, "Region by region").
//
// The grid's columns are cut into domains_x equal ranges and its rows into domains_z: a
// domain is a block of cells. Each cell has a depth: how many cells lie between it and the
// nearest cell of another domain (0: it touches one; a box of one domain has no depth limit).
// An event on disks in cells of depth >= kPrivateDepth (2), before and after it, is private to
// its domain: it reads cells of depth >= 1 and writes cells of depth >= 2, while an event of
// another domain reads this one's cells only to depth 1 and writes them only at depth 0 (a
// partner, a disk crossing in). Private events of different domains therefore commute with
// each other and with every event of another domain; the rest are near a boundary.
#pragma once

#include <cstdint>
#include <vector>

namespace vp {

constexpr int kPrivateDepth = 2;

class DomainMap {
 public:
  // Throws std::invalid_argument (naming the key and the allowed range) unless every domain is
  // at least kMinCells cells across in each direction that is cut.
  static constexpr int kMinCells = 2 * kPrivateDepth + 2;
  DomainMap() = default;
  DomainMap(int columns, int rows, int domains_x, int domains_z);

  int domains() const { return domains_x_ * domains_z_; }
  int domain_of(int cell) const { return domain_[static_cast<std::size_t>(cell)]; }
  int depth_of(int cell) const { return depth_[static_cast<std::size_t>(cell)]; }
  bool private_cell(int cell) const { return flags_[static_cast<std::size_t>(cell)] & kPrivate; }
  // Whether a crossing out of `cell` through `side` (core/engine/event.hpp) is private: both
  // cells private (read per event: one byte, no column and row arithmetic).
  bool private_crossing(int cell, int side) const {
    return (flags_[static_cast<std::size_t>(cell)] & (kPrivate | kPrivateAcross << side)) ==
           (kPrivate | kPrivateAcross << side);
  }
  int domains_x() const { return domains_x_; }
  int domains_z() const { return domains_z_; }

 private:
  int domains_x_ = 1, domains_z_ = 1;
  std::vector<std::uint16_t> domain_;                              // per cell
  std::vector<std::uint8_t> depth_;                                // per cell, capped at 255
  static constexpr std::uint8_t kPrivate = 1, kPrivateAcross = 2;  // bits: the cell, then the neighbour across side s
  std::vector<std::uint8_t> flags_;                                // per cell
};

}  // namespace vp
