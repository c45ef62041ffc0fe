#include "lib/base/Math.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace yade {

const char* realTypeName() {
#if defined(YADE_REAL_LONG_DOUBLE)
	return "long double";
#elif defined(YADE_REAL_FLOAT128)
	return "float128";
#else
	return "double";
#endif
}

bool useAvx2() {
#if defined(YADE_AVX2_CLONES)
	static const bool on = [] {
		const char* off = std::getenv("YADE_NO_AVX2");  // (set, not empty and not "0": the baseline code)
		return __builtin_cpu_supports("avx2") && !(off && *off && std::string(off) != "0");
	}();
	return on;
#else
	return false;
#endif
}

std::string realToString(const Real& x) {
	std::ostringstream o;
	o.precision(std::numeric_limits<Real>::max_digits10);
	o << x;
	return o.str();
}

}  // namespace yade
