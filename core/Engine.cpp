#include "core/Engine.hpp"
#include "core/Scene.hpp"

namespace yade {

void TimingDeltas::add(const char* label, long long nsec, long long count) {
#pragma omp critical(yadeTimingDeltas)
	{
		Entry* e = nullptr;
		for (auto& d : data)
			if (d.label == label) e = &d;
		if (!e) {
			data.push_back(Entry { label, 0, 0 });
			e = &data.back();
		}
		e->nsec += nsec;
		e->count += count;
	}
}
void PartialEngine::checkIds() const {
	const auto& bodies = scene->bodies->body;
	for (const int id : ids)
		if (id < 0 || size_t(id) >= bodies.size() || !bodies[id])
			throw IndexError(getClassName() + (label.empty() ? std::string() : " '" + label + "'") + ": ids contains " + std::to_string(id) +
			                 ", which is no body of the scene (" + std::to_string(bodies.size()) + " body slots" +
			                 (id >= 0 && size_t(id) < bodies.size() ? "; that one was erased" : "") + ").");
}

Vector3r unitDirection(const Vector3r& a, const Serializable& who, const char* attr) {
	const Real n = a.norm();
	if (!(n > 0) || !math::isfinite(n))
		throw ValueError(who.getClassName() + "." + attr + " must be a non-zero, finite vector (it gives a direction), not (" + std::to_string(double(a[0])) +
		                 ", " + std::to_string(double(a[1])) + ", " + std::to_string(double(a[2])) + ").");
	return a / n;
}

YADE_PLUGIN(TimingDeltas)
YADE_PLUGIN(Engine)
YADE_PLUGIN(GlobalEngine)
YADE_PLUGIN(PartialEngine)
YADE_ABSTRACT(Functor)
}  // namespace yade
