// The bulk box cut into spatial domains for processing events region by region
// (Engine::advance_to with EngineTuning::domains_x/z; docs/MODEL.md, "Region by region").
//
// The grid's columns are cut into domains_x equal ranges and its rows into domains_z: a
// domain is a block of cells. Each cell has a depth: how many cells lie between it and the
// nearest cell of another domain (0: it touches one; a box of one domain has no depth limit).
// An event on disks in cells of depth >= kPrivateDepth, before and after it, is private to its
// domain: it reads cells of depth >= kPrivateDepth - 1 and writes cells of depth >=
// kPrivateDepth, which no event of another domain ever reads or writes (their reach into a
// domain ends at depth 1). Private events of different domains therefore commute; every other
// event is near the boundary and is processed in the global order.
#pragma once

#include <cstdint>
#include <vector>

namespace vp {

constexpr int kPrivateDepth = 3;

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
  bool private_cell(int cell) const { return depth_[static_cast<std::size_t>(cell)] >= kPrivateDepth; }
  int domains_x() const { return domains_x_; }
  int domains_z() const { return domains_z_; }

 private:
  int domains_x_ = 1, domains_z_ = 1;
  std::vector<std::uint16_t> domain_;  // per cell
  std::vector<std::uint8_t> depth_;    // per cell, capped at 255
};

}  // namespace vp
