// Scratch: a memory resource for the temporaries of one call on the
// translator's hot paths (subset constructions, simulations, SCC analyses
// of small automata), which allocate many small vectors and free them all
// together. Allocation bumps a pointer, deallocation costs nothing, and the
// memory is released when the Scratch goes out of scope. glibc's malloc and
// free were about a third of the instructions of a small translation.
#pragma once

#include <cstddef>
#include <memory_resource>
#include <optional>

namespace vrpc {

/// A monotonic memory resource over a thread-local buffer of kBufferSize
/// bytes, then over blocks from the heap. Scratches nest: one created while
/// another is alive on the same thread takes the heap blocks only (the
/// buffer belongs to the outermost). Use it for std::pmr containers that
/// die with it:
///
///     Scratch scratch;
///     std::pmr::vector<std::pmr::vector<int>> adj(n, scratch.get());
class Scratch {
 public:
  static constexpr std::size_t kBufferSize = std::size_t{1} << 16;

  Scratch() : owns_buffer_(!pool().in_use) {
    if (owns_buffer_) {
      pool().in_use = true;
      resource_.emplace(pool().buffer, kBufferSize, std::pmr::new_delete_resource());
    } else {
      resource_.emplace(std::size_t{4096}, std::pmr::new_delete_resource());
    }
  }
  ~Scratch() {
    resource_.reset();
    if (owns_buffer_) pool().in_use = false;
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  /// The resource to give to std::pmr containers.
  std::pmr::memory_resource* get() { return &*resource_; }

 private:
  struct Pool {
    alignas(std::max_align_t) std::byte buffer[kBufferSize];
    bool in_use = false;
  };
  static Pool& pool() {
    thread_local Pool p;
    return p;
  }

  bool owns_buffer_;
  std::optional<std::pmr::monotonic_buffer_resource> resource_;
};

}  // namespace vrpc
