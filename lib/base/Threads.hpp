// How the per-step loops split their work between the threads of an OpenMP team.
#pragma once

#include <omp.h>
#include <utility>
#include <vector>

namespace yade {

// The part [first, second) of 0..n-1 that the calling thread takes: contiguous, in thread order, split by the team
// actually started (which may be smaller than asked). ForceContainer::reset splits the bodies as sync() does, so that
// a thread clears what it wrote last; the collider splits its pairs so, joining the parts in thread order (the order of
// a serial loop).
inline std::pair<long, long> threadPart(long n) {
	const long t = omp_get_thread_num(), k = omp_get_num_threads();
	return { n * t / k, n * (t + 1) / k };
}

// The per-thread lists of a parallel loop on a team of up to nt threads, kept from call to call: at least nt of them,
// all emptied (their storage kept); joined in thread order afterwards, they give the order of a serial loop.
template <class T> void emptyLists(std::vector<std::vector<T>>& lists, int nt) {
	if (lists.size() < size_t(nt)) lists.resize(nt);
	for (auto& l : lists)
		l.clear();
}

}  // namespace yade
