// Unit tests of the timing wheel of sleeping potential pairs (lib/base/SleepWheel.hpp).
#include "lib/base/SleepWheel.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace yade;

namespace {
// Runs a wheel through `steps` advances of the sum drawn by `advance`, with entries pushed at random thresholds ahead
// (by `gap`), some already due, and every entry handed out pushed again; checks that each entry comes out exactly once,
// in the first call whose sum reaches its threshold (entries pushed already due in the next call; never later, never before).
template <class Advance, class Gap> void checkWheel(int entries, int steps, Advance advance, Gap gap, unsigned seed) {
	std::mt19937_64                        rng(seed);
	SleepWheel                             w;
	std::vector<double>                    until(entries);
	std::vector<int>                       out;
	double                                 a = 0;
	std::uniform_real_distribution<double> u(0, 1);
	for (int i = 0; i < entries; i++)
		w.push(i, until[i] = a + gap(rng));
	long handed = 0;
	for (int s = 0; s < steps; s++) {
		a += advance(rng, s);
		out.clear();
		w.popDue(a, out);
		std::vector<char> seen(entries, 0);
		for (int ix : out) {
			ASSERT_GE(ix, 0);
			ASSERT_LT(ix, entries);
			ASSERT_FALSE(seen[ix]) << "entry handed out twice in one call";
			seen[ix] = 1;
			ASSERT_LE(until[ix], a) << "handed out before its threshold";
		}
		for (int i = 0; i < entries; i++)
			if (!seen[i] && until[i] <= a) FAIL() << "entry " << i << " due at " << until[i] << " kept at " << a << " (step " << s << ")";
		ASSERT_EQ(w.size() + out.size(), size_t(entries));
		handed += long(out.size());
		// what came out goes back: mostly ahead, a few already due (handed out by the next call)
		for (int ix : out)
			w.push(ix, until[ix] = u(rng) < 0.02 ? a - gap(rng) : a + gap(rng));
	}
	EXPECT_GT(handed, 0);
}
}  // namespace

TEST(SleepWheel, EveryEntryComesOutWhenDue) {
	auto gap = [](std::mt19937_64& r) { return std::uniform_real_distribution<double>(0, 1e-3)(r); };
	checkWheel(5000, 400, [](std::mt19937_64&, int) { return 1e-5; }, gap, 1);  // steady steps
	checkWheel(5000, 400, [](std::mt19937_64& r, int) { return std::exponential_distribution<double>(1e5)(r); }, gap, 2);
	// long pauses (zero steps) and jumps past every bucket
	checkWheel(3000, 300, [](std::mt19937_64&, int s) { return s % 50 == 0 ? 5e-3 : (s % 7 ? 0 : 1e-6); }, gap, 3);
	// steps that shrink by orders of magnitude (the width must follow), then grow again
	checkWheel(3000, 600, [](std::mt19937_64&, int s) { return s < 300 ? 1e-4 * std::pow(0.97, s) : 1e-8 * std::pow(1.05, s - 300); }, gap, 4);
}

TEST(SleepWheel, WideAndDegenerateSpreads) {
	// thresholds over ten orders of magnitude (most entries in `later` at first)
	checkWheel(3000, 300, [](std::mt19937_64& r, int) { return std::exponential_distribution<double>(1e3)(r); },
	           [](std::mt19937_64& r) { return std::pow(10.0, std::uniform_real_distribution<double>(-9, 1)(r)); }, 5);
	// every entry at the same threshold
	checkWheel(2000, 100, [](std::mt19937_64&, int s) { return s % 10 == 9 ? 1e-3 : 0; }, [](std::mt19937_64&) { return 1e-3; }, 6);
	// a sum far from zero, steps near its rounding
	SleepWheel       w;
	std::vector<int> out;
	const double     big = 1e6;
	w.popDue(big, out);
	w.push(7, big + 1e-9);
	w.push(8, big);
	w.popDue(big, out);
	ASSERT_EQ(out, std::vector<int>({ 8 }));
	w.popDue(big + 2e-9, out);
	ASSERT_EQ(out, std::vector<int>({ 8, 7 }));
	EXPECT_EQ(w.size(), 0u);
}

TEST(SleepWheel, NanThresholdIsHandedOutAtOnce) {
	SleepWheel       w;
	std::vector<int> out;
	w.push(1, std::nan(""));
	w.push(2, 1.0);
	w.popDue(0.5, out);
	EXPECT_EQ(out, std::vector<int>({ 1 }));
	w.clear(0);
	EXPECT_EQ(w.size(), 0u);
	out.clear();
	w.popDue(2, out);
	EXPECT_TRUE(out.empty());
}
