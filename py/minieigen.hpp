// Python binding of the math types of lib/base/Math.hpp (the module the documentation calls
// `minieigen` / `yade.minieigenHP`): Vector2, Vector2i, Vector3, Vector3i, Vector4, Vector6, Vector6i,
// Matrix3, Matrix6, Quaternion, AlignedBox2, AlignedBox3.
#pragma once

namespace yade {
// Call inside a BOOST_PYTHON_MODULE body: defines the classes in the current boost::python scope and
// registers from-python converters (sequences → vectors/matrices) globally, so that every wrapped C++
// function taking e.g. `const Vector3r&` accepts (0,0,1), [0,0,1] or a numpy array.
void exposeMinieigen();
void exposeMinieigenTestHelpers();  // (yade._minieigenTest: echo* functions for the conversion tests)
}  // namespace yade
