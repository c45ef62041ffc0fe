// Exceptions that the Python binding turns into the Python exception of the same name.
#pragma once
#include <stdexcept>
#include <string>

namespace yade {
struct TypeError : std::runtime_error { using std::runtime_error::runtime_error; };
struct KeyError : std::runtime_error { using std::runtime_error::runtime_error; };
struct AttributeError : std::runtime_error { using std::runtime_error::runtime_error; };
struct IndexError : std::out_of_range { using std::out_of_range::out_of_range; };
struct ValueError : std::invalid_argument { using std::invalid_argument::invalid_argument; };
struct IOError : std::runtime_error { using std::runtime_error::runtime_error; };
}  // namespace yade
