// How the per-step loops split their work between the threads of an OpenMP team.
#pragma once

#include <omp.h>
#include <utility>

namespace yade {

// The part [first, second) of 0..n-1 that the calling thread takes: contiguous, in thread order, split by the team
// actually started (which may be smaller than asked). The engines split bodies and interactions the same way in every
// step, so that a thread finds in its cache what it wrote last.
inline std::pair<long, long> threadPart(long n) {
	const long t = omp_get_thread_num(), k = omp_get_num_threads();
	return { n * t / k, n * (t + 1) / k };
}

}  // namespace yade
