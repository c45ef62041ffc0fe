#include "lib/base/Math.hpp"

#include <cstdio>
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

std::string realToString(const Real& x) {
	std::ostringstream o;
	o.precision(std::numeric_limits<Real>::max_digits10);
	o << x;
	return o.str();
}

}  // namespace yade
