#include "pkg/common/Shapes.hpp"

namespace yade {

YADE_PLUGIN(Sphere)
YADE_PLUGIN(Facet)
YADE_PLUGIN(Wall)
YADE_PLUGIN(Box)
YADE_PLUGIN(Aabb)

void Sphere::postLoad(const std::string& attr) {
	if (attr == "radius" && !(radius > 0)) throw ValueError("Sphere.radius must be positive (got " + std::to_string(static_cast<double>(radius)) + ").");
}

void Facet::postLoad(const std::string&) {
	if (vertices.size() != 3) throw ValueError("Facet must have exactly 3 vertices (not " + std::to_string(vertices.size()) + ").");
	if (!vertices[0].allFinite() || !vertices[1].allFinite() || !vertices[2].allFinite()) return;  // not set yet
	Vector3r e[3] = { vertices[1] - vertices[0], vertices[2] - vertices[1], vertices[0] - vertices[2] };
	Vector3r n    = e[0].cross(e[1]);
	area          = .5 * n.norm();
	normal        = n.normalized();
	for (int i = 0; i < 3; i++) {
		ne[i] = e[i].cross(normal).normalized();
		vu[i] = vertices[i].normalized();
	}
	Real p = e[0].norm() + e[1].norm() + e[2].norm();
	icr    = p > 0 ? 2 * area / p : 0;
}

}  // namespace yade
