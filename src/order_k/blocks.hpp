// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Memory plumbing of the builds: blocks mapped from the system (Blocks), a worker's results
// (ChunkOut) and pooled lists of pending partners (CandLists). Internal to src/order_k/.
#include <sys/mman.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#include "impl.hpp"

namespace hodt::detail {
namespace {

// A growable array of trivially copyable elements in blocks of 1 MB mapped from the system:
// appending never moves what is stored, and one front-to-back read (take) returns each block
// to the system once read past, so that moving a worker's results into the global arrays never
// holds two copies of them (a block freed to malloc would stay resident).
template <class T>
class Blocks {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  Blocks() = default;
  Blocks(const Blocks&) = delete;
  Blocks& operator=(const Blocks&) = delete;
  ~Blocks() { release(); }

  void push_back(const T& v) {
    if (size_ % kPer == 0) {
      void* m = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (m == MAP_FAILED) throw std::bad_alloc();
      blocks_.push_back(static_cast<T*>(m));
    }
    blocks_.back()[size_ % kPer] = v;
    ++size_;
  }
  std::size_t size() const { return size_; }
  const T& operator[](std::size_t i) const { return blocks_[i / kPer][i % kPer]; }
  // The next unread element.
  T take() {
    T v;
    take(&v, 1);
    return v;
  }
  // Copies the next `count` unread elements to `out`; the blocks read to their end go.
  void take(T* out, std::size_t count) {
    copy(read_, out, count);
    const std::size_t end = read_ + count;
    for (std::size_t b = read_ / kPer; b < end / kPer; ++b) unmap(b);
    read_ = end;
  }
  void release() {
    for (std::size_t b = 0; b < blocks_.size(); ++b) unmap(b);
    blocks_.clear();
    released_.reset();
    size_ = read_ = 0;
  }
  // Reading from several threads instead of take(): after start_reads(), copy() ranges, and
  // done() each range once read; a block is returned to the system when all of it is done.
  void start_reads() { released_ = std::make_unique<std::atomic<std::size_t>[]>(blocks_.size()); }
  void copy(std::size_t i, T* out, std::size_t count) const {
    while (count > 0) {
      const std::size_t b = i / kPer, j = i % kPer, m = std::min(count, kPer - j);
      std::memcpy(out, blocks_[b] + j, m * sizeof(T));
      out += m;
      count -= m;
      i += m;
    }
  }
  void done(std::size_t i, std::size_t count) {
    while (count > 0) {
      const std::size_t b = i / kPer, j = i % kPer, m = std::min(count, kPer - j);
      const std::size_t whole = std::min(kPer, size_ - b * kPer);
      if (released_[b].fetch_add(m, std::memory_order_acq_rel) + m == whole) unmap(b);
      count -= m;
      i += m;
    }
  }

 private:
  static constexpr std::size_t kBytes = std::size_t{1} << 20, kPer = kBytes / sizeof(T);
  void unmap(std::size_t b) {
    if (blocks_[b]) munmap(blocks_[b], kBytes);
    blocks_[b] = nullptr;
  }
  std::vector<T*> blocks_;
  std::size_t size_ = 0, read_ = 0;
  std::unique_ptr<std::atomic<std::size_t>[]> released_;  // per block, elements done()
};

// chunk but the first, which is written to the global arrays directly).
struct ChunkOut {
  int lo = 0, hi = 0;
  std::vector<std::size_t> edge_end;  // edges stored for the points lo..a, at a - lo
  Blocks<int> to;
  Blocks<Order> useful;
  Blocks<std::array<std::uint32_t, 2>> sides;  // numbers of third points left and right
  Blocks<ThirdPoint> third;
  // Partners evaluated and not stored (no use): dropped[dropped_end[a - lo - 1], ...).
  std::vector<std::size_t> dropped_end;
  std::vector<int> dropped;

  void release() {
    std::vector<std::size_t>().swap(edge_end);
    to.release();
    useful.release();
    sides.release();
    third.release();
    std::vector<std::size_t>().swap(dropped_end);
    std::vector<int>().swap(dropped);
  }
};

// The candidate partners of a run of points (j: the run's j-th point; a restricted build's
// sweep, a full build's chunk), in the order they came, repeats included (Evaluator::offer
// and add_partner take each partner once): lists in one pool, so that no point allocates its
// own and no list is searched, and a point's nodes are reused once it is taken.
struct CandLists {
  std::vector<int> head, tail;           // per point: first and last node, -1 when none
  std::vector<std::array<int, 2>> node;  // {partner, next node or -1}
  int free = -1;                         // released nodes, linked
  explicit CandLists(std::size_t points) : head(points, -1), tail(points, -1) {}
  bool empty(std::size_t j) const { return head[j] < 0; }
  // v becomes a candidate of point j.
  void append(std::size_t j, int v) {
    int x = free;
    if (x >= 0) {
      free = node[static_cast<std::size_t>(x)][1];
      node[static_cast<std::size_t>(x)] = {v, -1};
    } else {
      x = static_cast<int>(node.size());
      node.push_back({v, -1});
    }
    if (tail[j] < 0)
      head[j] = x;
    else
      node[static_cast<std::size_t>(tail[j])][1] = x;
    tail[j] = x;
  }
  // Calls f on the candidates of point j, then forgets them.
  template <class F>
  void take(std::size_t j, F&& f) {
    if (head[j] < 0) return;
    for (int x = head[j]; x >= 0; x = node[static_cast<std::size_t>(x)][1])
      f(node[static_cast<std::size_t>(x)][0]);
    node[static_cast<std::size_t>(tail[j])][1] = free;
    free = head[j];
    head[j] = tail[j] = -1;
  }
};

}  // namespace
}  // namespace hodt::detail
