// How the per-step loops split their work between the threads of an OpenMP team.
#pragma once

#include <omp.h>
#include <utility>

namespace yade {

// The part [first, second) of 0..n-1 that the calling thread takes: contiguous, in thread order, split by the team
// actually started (which may be smaller than asked). ForceContainer::reset splits the bodies as sync() does, so that
// a thread clears what it wrote last; the collider splits its pairs so, joining the parts in thread order (the order of
// a serial loop).
inline std::pair<long, long> threadPart(long n) {
	const long t = omp_get_thread_num(), k = omp_get_num_threads();
	return { n * t / k, n * (t + 1) / k };
}

}  // namespace yade
