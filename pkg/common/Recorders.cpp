#include "pkg/common/Recorders.hpp"
#include "pkg/common/Shapes.hpp"

namespace yade {

YADE_PLUGIN(Recorder)
YADE_PLUGIN(ForceRecorder)
YADE_PLUGIN(TorqueRecorder)
YADE_PLUGIN(DomainLimiter)

bool Recorder::openFile() {
	if (file.empty()) throw std::runtime_error(getClassName() + ".file is empty: the name of the file to write to must be given.");
	const std::string name = addIterNum ? file + "-" + std::to_string(scene->iter) : file;
	if (!out.is_open() || name != openedName) {
		if (out.is_open()) out.close();
		out.clear();
		out.open(name, (truncate || addIterNum) ? std::ios::out | std::ios::trunc : std::ios::out | std::ios::app);
		if (!out) throw std::runtime_error(getClassName() + ": cannot open the file '" + name + "' for writing.");
		openedName = name;
		out.precision(12);
	}
	return out.tellp() == std::streampos(0);
}

Vector3r sumForcesOf(Scene& scene, const std::vector<int>& ids, const std::string& who) {
	scene.forces.sync();
	Vector3r f = Vector3r::Zero();
	for (int id : ids) {
		if (!scene.bodies->exists(id)) throw IndexError(who + ".ids: body #" + std::to_string(id) + " does not exist.");
		f += scene.forces.getForce(id);
	}
	return f;
}

bool eraseBody(Scene& scene, Body::id_t id) {
	auto& bodies = *scene.bodies;
	if (!bodies.exists(id)) return false;
	if (bodies[id]->isClump()) {
		for (size_t j = 0; j < bodies.size(); j++)
			if (bodies.exists(Body::id_t(j)) && Body::id_t(j) != id && bodies[j]->clumpId == id) eraseBody(scene, Body::id_t(j));
	}
	for (auto& I : scene.interactions->withBody(id))
		scene.interactions->erase(I->id1, I->id2);
	return bodies.erase(id);
}

void ForceRecorder::action() {
	totalForce = sumForcesOf(*scene, ids, "ForceRecorder");
	openFile();
	out << scene->iter << " " << totalForce[0] << " " << totalForce[1] << " " << totalForce[2] << " " << totalForce.norm() << "\n";
	out.flush();
}

void TorqueRecorder::action() {
	if (!(rotationAxis.norm() > 0) || !math::isfinite(rotationAxis.norm())) throw ValueError("TorqueRecorder.rotationAxis must be a non-zero vector.");
	const Vector3r axis = rotationAxis.normalized();
	sumForcesOf(*scene, ids, "TorqueRecorder");  // (checks the ids, syncs)
	Real t = 0;
	for (int id : ids) {
		const Vector3r& x = (*scene->bodies)[id]->state->pos;
		t += (scene->forces.getTorque(id) + (x - zeroPoint).cross(scene->forces.getForce(id))).dot(axis);
	}
	totalTorque = t;
	openFile();
	out << scene->iter << " " << totalTorque << "\n";
	out.flush();
}

void DomainLimiter::action() {
	auto& bodies = *scene->bodies;
	for (size_t i = 0; i < bodies.size(); i++) {
		const auto& b = bodies[i];
		// particles: dynamic bodies (walls, facets and other boundaries stay); a clump goes as a whole
		if (!b || b->isClumpMember() || !b->isDynamic() || !b->maskOk(mask)) continue;
		const Vector3r& p = b->state->pos;
		bool            inside = true;
		for (int k = 0; k < 3; k++)
			if (!(p[k] >= lo[k] && p[k] <= hi[k])) inside = false;  // (NaN is outside)
		if (inside) continue;
		const Real m = b->state->mass;
		Real       v = 0;
		if (auto* s = dynamic_cast<const Sphere*>(b->shape.get())) v = Real(4) / 3 * math::pi * math::pow3(s->radius);
		if (eraseBody(*scene, Body::id_t(i))) {
			nDeleted++;
			mDeleted += m;
			vDeleted += v;
		}
	}
}

}  // namespace yade
