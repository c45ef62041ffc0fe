// Unit tests of the timing wheel of sleeping potential pairs (lib/base/SleepWheel.hpp).
#include "lib/base/SleepWheel.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace yade;

namespace {
struct WheelStats {
	long   rebases = 0;
	size_t mostLater = 0, mostDue = 0;
};
// Runs a wheel through `steps` advances of the sum drawn by `advance`, with entries pushed at random thresholds ahead
// (by `gap`), some already due, and every entry handed out pushed again; checks that each call hands out exactly the
// entries then due, each once (entries pushed already due in the next call), and that a final call far ahead hands out
// every entry left, once.
template <class Advance, class Gap> WheelStats checkWheel(int entries, int steps, Advance advance, Gap gap, unsigned seed) {
	std::mt19937_64                        rng(seed);
	SleepWheel                             w;
	std::vector<double>                    until(entries);
	std::vector<int>                       out;
	double                                 a = 0;
	std::uniform_real_distribution<double> u(0, 1);
	WheelStats                             st;
	bool                                   failed = false;
	w.clear(a);
	for (int i = 0; i < entries; i++)
		w.push(i, until[i] = a + gap(rng));
	auto check = [&](int s) {
		const bool        before = testing::Test::HasFailure();
		std::vector<char> seen(entries, 0);
		for (int ix : out) {
			EXPECT_TRUE(ix >= 0 && ix < entries);
			if (ix < 0 || ix >= entries) return;
			EXPECT_FALSE(seen[ix]) << "entry " << ix << " handed out twice in one call (step " << s << ")";
			seen[ix] = 1;
			EXPECT_LE(until[ix], a) << "handed out before its threshold (step " << s << ")";
		}
		for (int i = 0; i < entries; i++)
			if (!seen[i] && until[i] <= a) ADD_FAILURE() << "entry " << i << " due at " << until[i] << " kept at " << a << " (step " << s << ")";
		failed = failed || (!before && testing::Test::HasFailure());
	};
	for (int s = 0; s < steps; s++) {
		a += advance(rng, s);
		out.clear();
		w.popDue(a, out);
		check(s);
		if (failed) return st;
		st.mostLater = std::max(st.mostLater, w.waitingLater());
		st.mostDue   = std::max(st.mostDue, out.size());
		// what came out goes back: mostly ahead, a few already due (handed out by the next call)
		for (int ix : out)
			w.push(ix, until[ix] = u(rng) < 0.02 ? a - gap(rng) : a + gap(rng));
	}
	// every entry is either handed out once more or still waiting: far ahead, all of them come out
	double farthest = a;
	for (double x : until)
		farthest = std::max(farthest, x);
	a = farthest;
	out.clear();
	w.popDue(a, out);
	check(steps);
	EXPECT_EQ(out.size(), size_t(entries));
	EXPECT_EQ(w.size(), 0u);
	st.rebases = w.rebases();
	return st;
}
auto uniformGap = [](std::mt19937_64& r) { return std::uniform_real_distribution<double>(0, 1e-3)(r); };
}  // namespace

TEST(SleepWheel, EveryEntryComesOutWhenDue) {
	// steady steps, then random ones (steady: the width is fitted once, at the first call)
	EXPECT_EQ(checkWheel(5000, 400, [](std::mt19937_64&, int) { return 1e-5; }, uniformGap, 1).rebases, 1);
	checkWheel(5000, 400, [](std::mt19937_64& r, int) { return std::exponential_distribution<double>(1e5)(r); }, uniformGap, 2);
	// long pauses (zero steps) and jumps past every bucket: rebases
	const auto jumps = checkWheel(3000, 300, [](std::mt19937_64&, int s) { return s % 50 == 0 ? 5e-3 : (s % 7 ? 0 : 1e-6); }, uniformGap, 3);
	EXPECT_GT(jumps.rebases, 4);
	// steps that shrink by orders of magnitude, then grow again (the width follows: rebases)
	const auto shrink = checkWheel(3000, 600, [](std::mt19937_64&, int s) { return s < 300 ? 1e-4 * std::pow(0.97, s) : 1e-8 * std::pow(1.05, s - 300); },
	                     uniformGap, 4);
	EXPECT_GE(shrink.rebases, 2);
}

TEST(SleepWheel, WideAndDegenerateSpreads) {
	// thresholds over ten orders of magnitude
	checkWheel(3000, 300, [](std::mt19937_64& r, int) { return std::exponential_distribution<double>(1e3)(r); },
	           [](std::mt19937_64& r) { return std::pow(10.0, std::uniform_real_distribution<double>(-9, 1)(r)); }, 5);
	// a far tail (one entry in twenty 100 to 10,000 times further): it waits beyond the buckets, then comes back
	auto tail = checkWheel(3000, 600, [](std::mt19937_64& r, int) { return std::exponential_distribution<double>(2e3)(r); },
	                       [](std::mt19937_64& r) {
		                       std::uniform_real_distribution<double> u(0, 1);
		                       return u(r) < 0.05 ? std::pow(10.0, 2 * u(r)) : 1e-2 * u(r);
	                       },
	                       7);
	EXPECT_GT(tail.mostLater, 50u);
	EXPECT_GE(tail.rebases, 2);
	// every entry at the same threshold: all due together
	EXPECT_EQ(checkWheel(2000, 100, [](std::mt19937_64&, int s) { return s % 10 == 9 ? 1e-3 : 0; }, [](std::mt19937_64&) { return 1e-3; }, 6).mostDue,
	          2000u);
	// a sum far from zero, steps near its rounding
	SleepWheel       w;
	std::vector<int> out;
	const double     big = 1e6;
	w.clear(big);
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
	w.clear(0);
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

TEST(SleepWheel, JumpFarPastTheBuckets) {
	// fitted to thresholds within 1e-3 (the buckets reach ~4e-3), one entry far beyond: a sum that jumps past all
	// buckets hands out what is due and keeps the far one, which comes out once the sum reaches it
	SleepWheel       w;
	std::vector<int> out;
	w.clear(0);
	for (int i = 0; i < 100; i++)
		w.push(i, 1e-5 * (i + 1));
	w.push(100, 1.0);
	w.popDue(1e-6, out);
	EXPECT_TRUE(out.empty());
	EXPECT_EQ(w.waitingLater(), 1u);
	w.popDue(0.5, out);
	EXPECT_EQ(out.size(), 100u);
	EXPECT_EQ(w.size(), 1u);
	out.clear();
	w.popDue(1.0, out);
	EXPECT_EQ(out, std::vector<int>({ 100 }));
	EXPECT_EQ(w.rebases(), 2);
}

TEST(SleepWheel, RefillFitsTheBucketsAtOnce) {
	// refill: the entries of a list, the buckets fitted to them without a later rebase; what was in the wheel is gone
	SleepWheel                       w;
	std::vector<int>                 out;
	std::vector<SleepWheel::Sleeper> list;
	w.clear(0);
	w.push(500, 0.25);
	for (int i = 0; i < 100; i++)
		list.push_back({ 1e-5 * (i + 1), i });
	list.push_back({ 1.0, 100 });
	w.refill(0, list);
	EXPECT_TRUE(list.empty());
	EXPECT_EQ(w.size(), 101u);
	EXPECT_EQ(w.rebases(), 1);
	EXPECT_EQ(w.waitingLater(), 1u);
	w.popDue(5e-4, out);
	EXPECT_EQ(out.size(), 50u);
	EXPECT_EQ(w.rebases(), 1);
	out.clear();
	w.popDue(0.5, out);
	EXPECT_EQ(out.size(), 50u);  // (not 500: the wheel's earlier entry went with the refill)
	out.clear();
	w.popDue(1.0, out);
	EXPECT_EQ(out, std::vector<int>({ 100 }));
}
