#pragma once

#include <cstddef>

namespace serl {

// Writes back and invalidates, in every core's caches, the cache lines that hold
// [data, data + bytes). The memory keeps its contents; the next access of any core fetches it.
//
// Why (measured on the 2-core AMD EPYC VM at moments when the hypervisor placed its two cores
// where they share no cache): a core that writes 300 KB which the other core has read (lines
// shared by both) takes 50 µs, against 3 µs when only it holds them and 7 µs after the lines
// were evicted — each shared line's upgrade to "modified" waits for the other core's
// invalidation, and those waits do not overlap the way misses to memory do. A TD3 update
// writes, after every actor step, parameters that both lanes have just read; evicting them
// first costs 10 µs per 300 KB on the lane that does it. Where the cores share a cache the
// upgrade costs 11 µs and evicting does not pay (LanePool measures which case it runs in).
void EvictFromCaches(const void* data, std::size_t bytes);

}  // namespace serl
