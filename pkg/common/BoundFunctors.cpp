#include "pkg/common/BoundFunctors.hpp"
#include "pkg/common/Shapes.hpp"

namespace yade {

YADE_PLUGIN(Bo1_Sphere_Aabb)
YADE_PLUGIN(Bo1_Facet_Aabb)
YADE_PLUGIN(Bo1_Wall_Aabb)
YADE_PLUGIN(Bo1_Box_Aabb)

static Bound& aabbOf(std::shared_ptr<Bound>& b) {
	if (!b) b = std::make_shared<Aabb>();
	return *b;
}

void Bo1_Sphere_Aabb::go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) {
	Real     r = static_cast<const Sphere&>(shape).radius;
	Vector3r h = Vector3r::Constant((aabbEnlargeFactor > 0 ? aabbEnlargeFactor : Real(1)) * r + sweep);
	Bound&   a = aabbOf(bound);
	a.min      = state.pos - h;
	a.max      = state.pos + h;
}

void Bo1_Facet_Aabb::go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) {
	const Facet& f = static_cast<const Facet&>(shape);
	Bound&       a = aabbOf(bound);
	Matrix3r     R = state.ori.toRotationMatrix();
	a.min = a.max = state.pos + R * f.vertices[0];
	for (int i = 1; i < 3; i++) {
		Vector3r v = state.pos + R * f.vertices[i];
		a.min      = a.min.cwiseMin(v);
		a.max      = a.max.cwiseMax(v);
	}
	a.min -= Vector3r::Constant(sweep);
	a.max += Vector3r::Constant(sweep);
}

void Bo1_Wall_Aabb::go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) {
	const Wall& w   = static_cast<const Wall&>(shape);
	Bound&      a   = aabbOf(bound);
	Real        inf = std::numeric_limits<Real>::infinity();
	a.min           = Vector3r::Constant(-inf);
	a.max           = Vector3r::Constant(inf);
	a.min[w.axis]   = state.pos[w.axis] - sweep;
	a.max[w.axis]   = state.pos[w.axis] + sweep;
}

void Bo1_Box_Aabb::go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) {
	const Box& b = static_cast<const Box&>(shape);
	Bound&     a = aabbOf(bound);
	Matrix3r   R = state.ori.toRotationMatrix();
	Vector3r   h = R.cwiseAbs() * b.extents + Vector3r::Constant(sweep);
	a.min        = state.pos - h;
	a.max        = state.pos + h;
}

}  // namespace yade
