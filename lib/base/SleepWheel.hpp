// A timing wheel of entries that wait for a running sum to reach their own threshold.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace yade {

// The InteractionLoop's sleeping potential pairs: each waits for the scene's approach (a non-decreasing running sum,
// SphereKinematics::approach) to reach its `until`. popDue(a) hands out every entry whose until <= a, each once, and
// keeps the others; it reads the entries' own copies of their thresholds only, so that a step touches the pairs that
// are due and not the others.
// Buckets of equal width in the sum, from an origin (the sum at the last rebase): bucket b holds the entries with
// (until - origin) / width in [b, b+1) (those already due in the first bucket not yet passed); entries beyond the last
// bucket wait in `later`. A rebase (origin at the current sum, a width fitted to the entries and to the last step's
// advance) happens when the sum leaves the buckets' range (before anything in `later` is due), or when the current
// bucket is much wider than the steps (many entries looked at and kept).
class SleepWheel {
public:
	struct Sleeper {
		double until;
		int    ix;
	};
	static constexpr long buckets = 4096;

	SleepWheel() : ring(buckets) { }
	size_t size() const { return n; }
	// (a: the sum now, the buckets' origin)
	void clear(double a) {
		for (auto& r : ring)
			r.clear();
		later.clear(), n = 0, base = 0, origin = last = a;
	}
	// (until need not lie ahead: an entry already due is handed out by the next popDue)
	void push(int ix, double until) {
		n++;
		const double r = (until - origin) / width;  // (NaN for a NaN until: handed out by the next popDue)
		if (r < double(base + 1) || !(r == r)) ring[base].push_back({ until, ix });
		else if (r < double(buckets)) ring[long(r)].push_back({ until, ix });
		else later.push_back({ until, ix });  // (due only once a is past the last bucket: a rebase first)
	}
	// appends to `due` the indices of the entries with until <= a (or NaN), removes them; a >= every earlier a
	void popDue(double a, std::vector<int>& due) {
		if (n == 0) {
			last = a;
			return;
		}
		double r = (a - origin) / width;
		// (many entries looked at and kept: the width came from a larger step than this one, and would shrink)
		const bool coarse = kept > 4096 + n / 8 && width > 4 * (a - last) && spread / (buckets / 2) < width / 2;
		if (!(r < double(buckets - 1)) || coarse) rebase(a), r = 0;
		const long cur = std::max(base, long(r));
		kept           = 0;
		for (long b = base; b <= cur; b++) {
			auto&  v = ring[b];
			size_t w = 0;
			for (const Sleeper& s : v)
				if (s.until <= a || !(s.until == s.until)) due.push_back(s.ix), n--;
				else v[w++] = s;  // (only in bucket cur: the earlier ones end before a)
			v.resize(w);
			kept += w;
		}
		base = cur;
		last = a;
	}

private:
	static constexpr double inf = std::numeric_limits<double>::infinity();
	std::vector<std::vector<Sleeper>> ring;
	std::vector<Sleeper>              later, all;
	size_t                            n = 0, kept = 0;
	long                              base = 0;
	double                            origin = 0, width = 1, last = 0, spread = 0;

	void rebase(double a) {
		all.clear();
		for (long b = base; b < buckets; b++)
			all.insert(all.end(), ring[b].begin(), ring[b].end()), ring[b].clear();
		all.insert(all.end(), later.begin(), later.end());
		later.clear();
		// a width of half the last step's advance, or finer where the entries spread further than the buckets reach
		spread = 0;
		for (const Sleeper& s : all)
			if (s.until - a > spread && s.until - a < inf) spread = s.until - a;
		const double step = a - last, w = std::max(step / 2, spread / (buckets / 2));
		if (w > 0 && w < inf && a + w > a) width = w;  // (else keep the old one: nothing waits, or a scale far below a's)
		else if (!(std::abs(a) + width > std::abs(a))) width = std::max(std::abs(a) * 1e-12, 1e-300);
		origin = a, base = 0, n = 0, kept = 0;
		for (const Sleeper& s : all)
			push(s.ix, s.until);
	}
};

}  // namespace yade
