// The basic shapes: Sphere, Facet, Wall, Box; and the axis-aligned bounding box.
#pragma once

#include "core/Body.hpp"

namespace yade {

class Sphere : public Shape {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Sphere, Shape, "Geometry of spherical particle.",
	        ((Real, radius, math::NaN(), Attr::triggerPostLoad, "Radius [m]")));
	Sphere() = default;
	explicit Sphere(Real r) : radius(r) { }
	// a radius set from Python must be positive, as utils.sphere requires (ValueError; the default NaN means unset)
	void postLoad(const std::string& attr) override;
};

class Facet : public Shape {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Facet, Shape, "Facet (triangular particle) geometry.",
	        ((std::vector<Vector3r>, vertices, (std::vector<Vector3r>(3, Vector3r::Constant(math::NaN()))), Attr::triggerPostLoad, "Vertex positions in local coordinates."))
	        ((Vector3r, normal, (Vector3r::Constant(math::NaN())), Attr::readonly | Attr::noSave, "Facet's normal (in local coordinates)"))
	        ((Real, area, math::NaN(), Attr::readonly | Attr::noSave, "Facet's area")));
	// derived geometry, updated by postLoad
	Vector3r ne[3];                     // edge normals
	Real     icr = 0;                   // radius of the inscribed circle
	Vector3r vu[3];                     // normalized vectors from the centroid (origin) to the vertices
	void     postLoad(const std::string&) override;
	void     setVertices(const Vector3r& a, const Vector3r& b, const Vector3r& c) {
                vertices = { a, b, c };
                postLoad("vertices");
	}
};

class Wall : public Shape {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Wall, Shape, "Object representing infinite plane aligned with the coordinate system (axis-aligned wall).",
	        ((int, sense, 0, 0, "Which side of the wall interacts: -1 for negative only, 0 for both, +1 for positive only."))
	        ((int, axis, 0, 0, "Axis of the normal; can be 0,1,2 for +x, +y, +z respectively (Body's orientation is disregarded for walls)")));
};

class Box : public Shape {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Box, Shape, "Box (cuboid) particle geometry. (Avoid using in new code, prefer :yref:`Facet` instead.",
	        ((Vector3r, extents, (Vector3r::Constant(math::NaN())), 0, "Half-size of the cuboid")));
};

class Aabb : public Bound {
public:
	YADE_CLASS_BASE_DOC(Aabb, Bound, "Axis-aligned bounding box, for use with :yref:`InsertionSortCollider`. (This class is quasi-redundant since min,max are already contained in :yref:`Bound` itself. That might change at some point, though.)");
};

}  // namespace yade
