#include "pkg/common/BoundFunctors.hpp"
#include "pkg/common/Shapes.hpp"
#include "core/Scene.hpp"

namespace yade {

YADE_PLUGIN(Bo1_Sphere_Aabb)
YADE_PLUGIN(Bo1_Facet_Aabb)
YADE_PLUGIN(Bo1_Wall_Aabb)
YADE_PLUGIN(Bo1_Box_Aabb)

static Bound& aabbOf(std::shared_ptr<Bound>& b) {
	if (!b) b = std::make_shared<Aabb>();
	return *b;
}
// In a sheared (or rotated) periodic cell the boxes are in the cell's unsheared coordinates (Cell::unshearPt, §2.1.6
// "Approximate collision detection"), where the collider sees the cell as a box; null otherwise (the boxes as always)
static const Cell* shearedCell(const Scene* sc) { return sc && sc->isPeriodic && sc->cell && sc->cell->hasShear ? sc->cell.get() : nullptr; }
// the box of points p (global coordinates) in the unsheared coordinates of c, enlarged by what a sphere of radius
// `sweep` around each becomes there
template <class Points> static void unshearedBox(const Cell& c, const Points& p, int n, Real sweep, Bound& a) {
	a.min = a.max = c.unshearPt(p[0]);
	for (int i = 1; i < n; i++) {
		const Vector3r u = c.unshearPt(p[i]);
		a.min = a.min.cwiseMin(u), a.max = a.max.cwiseMax(u);
	}
	a.min -= sweep * c.unshearRowNorm, a.max += sweep * c.unshearRowNorm;
}

void Bo1_Sphere_Aabb::go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) {
	Real     r = static_cast<const Sphere&>(shape).radius;
	Vector3r h = Vector3r::Constant((aabbEnlargeFactor > 0 ? aabbEnlargeFactor : Real(1)) * r + sweep);
	Bound&   a = aabbOf(bound);
	if (const Cell* c = shearedCell(scene)) {
		// (the sphere is an ellipsoid there: its half-extent along axis i is the radius times the norm of row i of the
		// unshearing transformation)
		const Vector3r x = c->unshearPt(state.pos);
		h                = h.cwiseProduct(c->unshearRowNorm);
		a.min = x - h, a.max = x + h;
		return;
	}
	a.min      = state.pos - h;
	a.max      = state.pos + h;
}

void Bo1_Facet_Aabb::go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) {
	const Facet& f = static_cast<const Facet&>(shape);
	Bound&       a = aabbOf(bound);
	Matrix3r     R = state.ori.toRotationMatrix();
	if (const Cell* c = shearedCell(scene)) {
		const Vector3r v[3] = { state.pos + R * f.vertices[0], state.pos + R * f.vertices[1], state.pos + R * f.vertices[2] };
		unshearedBox(*c, v, 3, sweep, a);
		return;
	}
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
	if (const Cell* c = shearedCell(scene)) {
		// (the wall's plane is a plane of the unsheared coordinates only if their axis mixes in no other axis; else
		// the wall's box is everything)
		const int ax = w.axis;
		if (c->unshearTrsf(ax, (ax + 1) % 3) == 0 && c->unshearTrsf(ax, (ax + 2) % 3) == 0) {
			const Real u = c->unshearTrsf(ax, ax) * state.pos[ax];
			a.min[ax] = u - sweep * c->unshearRowNorm[ax], a.max[ax] = u + sweep * c->unshearRowNorm[ax];
		}
		return;
	}
	a.min[w.axis]   = state.pos[w.axis] - sweep;
	a.max[w.axis]   = state.pos[w.axis] + sweep;
}

void Bo1_Box_Aabb::go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) {
	const Box& b = static_cast<const Box&>(shape);
	Bound&     a = aabbOf(bound);
	Matrix3r   R = state.ori.toRotationMatrix();
	if (const Cell* c = shearedCell(scene)) {
		Vector3r v[8];
		for (int k = 0; k < 8; k++)
			v[k] = state.pos + R * Vector3r((k & 1) ? b.extents[0] : -b.extents[0], (k & 2) ? b.extents[1] : -b.extents[1], (k & 4) ? b.extents[2] : -b.extents[2]);
		unshearedBox(*c, v, 8, sweep, a);
		return;
	}
	Vector3r   h = R.cwiseAbs() * b.extents + Vector3r::Constant(sweep);
	a.min        = state.pos - h;
	a.max        = state.pos + h;
}

}  // namespace yade
