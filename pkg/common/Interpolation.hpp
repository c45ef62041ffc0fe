// Piecewise-linear interpolation in a time table, as the interpolating engines use it.
#pragma once

#include "core/Serializable.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace yade { namespace interpolation {

	// value at t of the table (times, values): the first value before the first time, the last after the last; with
	// `wrap`, t past the last time becomes t - N (t_n - t_0), N the whole number of periods that puts it in [t_0, t_n).
	// ValueError naming who.attr for tables that are empty, of different lengths or not increasing.
	inline Real at(Real t, const std::vector<Real>& times, const std::vector<Real>& values, bool wrap, const Serializable& who, const char* attr) {
		const std::string name = who.getClassName();
		if (times.empty()) throw ValueError(name + ".times is empty: no value to interpolate.");
		if (times.size() != values.size())
			throw ValueError(name + ".times and " + name + "." + attr + " must have the same length (" + std::to_string(times.size()) + " and " +
			                 std::to_string(values.size()) + ").");
		for (size_t i = 1; i < times.size(); i++)
			if (!(times[i] >= times[i - 1])) throw ValueError(name + ".times must be increasing (times[" + std::to_string(i) + "] is smaller than the one before).");
		const Real t0 = times.front(), tn = times.back();
		if (wrap && tn > t0 && t > tn) t -= math::floor((t - t0) / (tn - t0)) * (tn - t0);
		if (!(t > t0)) return values.front();
		if (!(t < tn)) return values.back();
		const size_t i = size_t(std::upper_bound(times.begin(), times.end(), t) - times.begin());  // times[i-1] <= t < times[i]
		const Real   a = times[i - 1], b = times[i];
		return b > a ? values[i - 1] + (values[i] - values[i - 1]) * (t - a) / (b - a) : values[i];
	}

}}  // namespace yade::interpolation
