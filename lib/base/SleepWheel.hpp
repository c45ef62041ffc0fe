// A timing wheel of entries that wait for a running sum to reach their own threshold.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace yade {

// The InteractionLoop's sleeping potential pairs: each waits for the scene's approach (a running sum that grows, or
// stays put up to its rounding, SphereKinematics::approach) to reach its `until`. popDue(a) hands out every entry whose
// until <= a (or NaN), each once, and keeps the others; it reads the entries' own copies of their thresholds only, so
// that a step touches the pairs that are due and not the others.
// Buckets of equal width in the sum, from an origin (the sum at the last rebase): bucket b holds the entries with
// (until - origin) / width in [b, b+1) (and those already due in `base`, the first bucket not yet passed); entries
// beyond the last bucket wait in `later`. A rebase (origin at the current sum, a width fitted to the entries and to
// the last step's advance) happens at the first popDue after clear(), when the sum leaves the buckets' range (before
// anything in `later` is due), or when the current bucket is much wider than the steps (many entries looked at and
// kept, and a rebase would narrow it).
class SleepWheel {
public:
	struct Sleeper {
		double until;
		int    ix;
	};
	static constexpr long buckets = 4096;

	SleepWheel() : ring(buckets) { }
	size_t size() const { return n; }
	long   rebases() const { return nRebases; }
	size_t waitingLater() const { return later.size(); }
	// (a: the sum now; the next popDue fits the buckets to what was pushed)
	void clear(double a) {
		for (auto& r : ring)
			r.clear();
		later.clear(), n = 0, base = 0, origin = last = a, fresh = true;
	}
	// clear(a) and push(entries), the buckets fitted to them at once
	void refill(double a, std::vector<Sleeper>& entries) {
		clear(a);
		all.swap(entries);
		fit(a);
		entries.clear();
	}
	// (until need not lie ahead: an entry already due is handed out by the next popDue)
	void push(int ix, double until) {
		n++;
		const double r = (until - origin) / width;  // (NaN for a NaN until: handed out by the next popDue)
		if (r < double(base + 1) || !(r == r)) ring[base].push_back({ until, ix });
		else if (r < double(buckets)) ring[long(r)].push_back({ until, ix });
		else later.push_back({ until, ix });  // (due only once a is past the last bucket: a rebase first)
	}
	// appends to `due` the indices of the entries with until <= a (or NaN) and removes them (a below an earlier a, as
	// the rounding of a running sum can make it, hands out what is due at a)
	void popDue(double a, std::vector<int>& due) {
		if (n == 0) {
			last = a, fresh = false;
			return;
		}
		double     r      = (a - origin) / width;
		const bool coarse = kept > 64 + n / 8 && width > 4 * (a - last) && fitted < width / 2;
		if (fresh || !(r < double(buckets - 1)) || coarse) rebase(a), r = 0;
		const long cur = std::max(base, long(r));
		kept           = 0;
		for (long b = base; b <= cur; b++) {
			auto&  v = ring[b];
			size_t w = 0;
			for (const Sleeper& s : v)
				if (s.until <= a || !(s.until == s.until)) due.push_back(s.ix), n--;
				else if (b == cur) v[w++] = s;
				else ring[cur].push_back(s);  // (not expected: the earlier buckets end before a)
			v.resize(w);
			kept += w;
		}
		base = cur;
		last = a;
	}

private:
	// a bucket: a vector of sleepers whose append is inline (std::vector's stayed a call per push, 3 % of a step)
	class Bucket {
		std::unique_ptr<Sleeper[]> d;
		size_t                     sz = 0, cap = 0;
		__attribute__((noinline)) void grow() {
			cap = std::max<size_t>(16, 2 * cap);
			std::unique_ptr<Sleeper[]> e(new Sleeper[cap]);
			std::copy(d.get(), d.get() + sz, e.get());
			d.swap(e);
		}

	public:
		Bucket() = default;
		Bucket(Bucket&& o) noexcept : d(std::move(o.d)), sz(o.sz), cap(o.cap) { o.sz = o.cap = 0; }
		Bucket& operator=(Bucket&& o) noexcept {
			d = std::move(o.d), sz = o.sz, cap = o.cap, o.sz = o.cap = 0;
			return *this;
		}
		Bucket(const Bucket&)            = delete;
		Bucket& operator=(const Bucket&) = delete;
		void    push_back(const Sleeper& s) {
			if (sz == cap) [[unlikely]]
				grow();
			d[sz++] = s;
		}
		Sleeper*       begin() { return d.get(); }
		Sleeper*       end() { return d.get() + sz; }
		Sleeper&       operator[](size_t i) { return d[i]; }
		void           clear() { sz = 0; }
		void           resize(size_t w) { sz = w; }  // (shrinks only)
	};
	static constexpr double           inf = std::numeric_limits<double>::infinity();
	std::vector<Bucket>               ring;
	std::vector<Sleeper>              later, all;
	std::vector<double>               gaps;
	size_t                            n = 0, kept = 0;
	long                              base = 0, nRebases = 0;
	double                            origin = 0, width = 1, last = 0, fitted = 0;
	bool                              fresh  = true;

	void rebase(double a) {
		all.clear();
		for (long b = base; b < buckets; b++)
			all.insert(all.end(), ring[b].begin(), ring[b].end()), ring[b].clear();
		all.insert(all.end(), later.begin(), later.end());
		later.clear();
		fit(a);
	}
	// the buckets from a, fitted to the entries in `all`, which go into them
	void fit(double a) {
		nRebases++;
		// a width of half the last step's advance, or finer where 9 in 10 entries wait for more than 1,024 widths (the
		// farthest tenth may wait in `later`)
		gaps.clear();
		for (const Sleeper& s : all)
			if (s.until - a > 0 && s.until - a < inf) gaps.push_back(s.until - a);
		fitted = 0;
		if (!gaps.empty()) {
			auto q = gaps.begin() + long(gaps.size() * 9 / 10);
			std::nth_element(gaps.begin(), q, gaps.end());
			fitted = *q / (buckets / 4);
		}
		const double w = std::max((a - last) / 2, fitted);
		if (w > 0 && w < inf && a + w > a) width = w;  // (else keep the old one: nothing waits, or a scale far below a's)
		else if (!(std::abs(a) + width > std::abs(a))) width = std::max(std::abs(a) * 1e-12, 1e-300);
		origin = a, base = 0, n = 0, kept = 0, fresh = false;
		for (const Sleeper& s : all)
			push(s.ix, s.until);
	}
};

}  // namespace yade
