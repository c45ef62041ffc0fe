#include "core/Dispatching.hpp"
#include "core/Scene.hpp"

#include <atomic>

namespace yade {

YADE_ABSTRACT(BoundFunctor)
YADE_ABSTRACT(IGeomFunctor)
YADE_ABSTRACT(IPhysFunctor)
YADE_ABSTRACT(LawFunctor)
YADE_ABSTRACT(Dispatcher)
YADE_PLUGIN(BoundDispatcher)
YADE_PLUGIN(IGeomDispatcher)
YADE_PLUGIN(IPhysDispatcher)
YADE_PLUGIN(LawDispatcher)

static std::vector<FusedKernel*>& fusedKernelRows() {
	static std::vector<FusedKernel*> rows;
	return rows;
}
std::string                             FusedKernel::name() const { return ig2->name + "+" + law->name; }
void                                    FusedKernel::add(FusedKernel* row) { fusedKernelRows().push_back(row); }
const std::vector<FusedKernel*>&        FusedKernel::rows() { return fusedKernelRows(); }
const FusedKernel* FusedKernel::find(const IGeomFunctor& ig2, const IGeom& g, const IPhys& p, const LawFunctor& law) {
	// (the physics by the nearest base: the law the dispatcher chose reads a derived class's physics as its own, e.g.
	// Cundall-Strack on a CohFrictPhys, and its kernel does what its go() does)
	const ClassInfo *a = &ig2.classInfo(), *b = &g.classInfo(), *d = &law.classInfo();
	for (const ClassInfo* c = &p.classInfo(); c; c = c->base)
		for (const FusedKernel* r : fusedKernelRows())
			if (r->ig2 == a && r->geom == b && r->phys == c && r->law == d) return r;
	return nullptr;
}

long DispatcherBase::newGeneration() {
	static std::atomic<long> g { 0 };
	return ++g;
}

std::string functorTypesString(const std::vector<std::string>& t) {
	std::string r;
	for (size_t i = 0; i < t.size(); i++)
		r += (i ? "+" : "") + t[i];
	return r;
}

namespace {
	// how many levels up from c to the class named `base`; -1 if c does not derive from it
	int distanceTo(const ClassInfo& c, const std::string& base) {
		int d = 0;
		for (const ClassInfo* a = &c; a; a = a->base, d++)
			if (a->name == base) return d;
		return -1;
	}
	size_t familySize(const ClassInfo& c) {
		size_t n = 0;
		for (const ClassInfo* x : ClassRegistry::all())
			if (x->indexRoot == c.indexRoot) n++;
		return n;
	}
}

const DispatchEntry& DispatcherBase::resolve1(const ClassInfo& c) {
	if (c.classIndex >= 0)
		if (const DispatchEntry* k = size_t(c.classIndex) < nClasses ? knownEntry(c.classIndex) : nullptr) return *k;
	std::lock_guard<std::mutex> l(fill);
	if (!ready.load(std::memory_order_relaxed)) {
		ClassRegistry::finalize();
		nClasses = familySize(c);
		matrix.assign(nClasses, DispatchEntry());
		ready.store(true, std::memory_order_release);
	}
	if (c.classIndex < 0 || size_t(c.classIndex) >= nClasses) throw std::runtime_error("Class " + c.name + " is not dispatchable.");
	DispatchEntry& e = matrix[c.classIndex];
	if (e.known) return e;
	int      best = 1 << 30;
	Functor* f    = nullptr;
	for (auto& ft : functorTypes()) {
		if (ft.second.size() != 1) continue;
		int d = distanceTo(c, ft.second[0]);
		if (d >= 0 && d < best) {
			best = d;
			f    = ft.first;
		}
	}
	e.f = f;
	__atomic_store_n(&e.known, true, __ATOMIC_RELEASE);
	return e;
}

const DispatchEntry& DispatcherBase::resolve2(const ClassInfo& c1, const ClassInfo& c2) {
	if (c1.classIndex >= 0 && c2.classIndex >= 0 && size_t(c1.classIndex) < nClasses && size_t(c2.classIndex) < nClasses)
		if (const DispatchEntry* k = knownEntry(size_t(c1.classIndex) * nClasses + size_t(c2.classIndex))) return *k;
	std::lock_guard<std::mutex> l(fill);
	if (!ready.load(std::memory_order_relaxed)) {
		ClassRegistry::finalize();
		nClasses = std::max(familySize(c1), familySize(c2));
		matrix.assign(nClasses * nClasses, DispatchEntry());
		ready.store(true, std::memory_order_release);
	}
	if (c1.classIndex < 0 || c2.classIndex < 0) throw std::runtime_error("Classes " + c1.name + ", " + c2.name + " are not dispatchable.");
	DispatchEntry& e = matrix[size_t(c1.classIndex) * nClasses + size_t(c2.classIndex)];
	if (e.known) return e;
	int      best = 1 << 30;
	Functor* f    = nullptr;
	bool     swap = false;
	for (auto& ft : functorTypes()) {
		if (ft.second.size() != 2) continue;
		int d1 = distanceTo(c1, ft.second[0]), d2 = distanceTo(c2, ft.second[1]);
		if (d1 >= 0 && d2 >= 0 && d1 + d2 < best) {
			best = d1 + d2;
			f    = ft.first;
			swap = false;
		}
		if (!symmetric()) continue;
		int r1 = distanceTo(c1, ft.second[1]), r2 = distanceTo(c2, ft.second[0]);
		if (r1 >= 0 && r2 >= 0 && r1 + r2 < best) {
			best = r1 + r2;
			f    = ft.first;
			swap = true;
		}
	}
	e.f = f, e.swap = swap;
	__atomic_store_n(&e.known, true, __ATOMIC_RELEASE);
	return e;
}

template <class F> static std::vector<std::pair<Functor*, std::vector<std::string>>> typesOf(const std::vector<std::shared_ptr<F>>& fs) {
	std::vector<std::pair<Functor*, std::vector<std::string>>> r;
	for (auto& f : fs)
		if (f) r.emplace_back(f.get(), f->argTypes());
	return r;
}
std::vector<std::pair<Functor*, std::vector<std::string>>> BoundDispatcher::functorTypes() const { return typesOf(functors); }
std::vector<std::pair<Functor*, std::vector<std::string>>> IGeomDispatcher::functorTypes() const { return typesOf(functors); }
std::vector<std::pair<Functor*, std::vector<std::string>>> IPhysDispatcher::functorTypes() const { return typesOf(functors); }
std::vector<std::pair<Functor*, std::vector<std::string>>> LawDispatcher::functorTypes() const { return typesOf(functors); }

void BoundDispatcher::processBody(Body& b, Real sweep) {
	if (!b.shape || !b.isBounded()) {
		b.bound.reset();
		return;
	}
	const DispatchEntry& e = resolve1(b.shape->classInfo());
	if (!e.f) {
		b.bound.reset();
		return;
	}
	static_cast<BoundFunctor*>(e.f)->go(*b.shape, b.bound, *b.state, sweep);
	if (b.bound) {
		b.bound->refPos         = b.state->pos;
		b.bound->sweepLength    = sweep;
		b.bound->lastUpdateIter = int(scene ? scene->iter : 0);
	}
}

void BoundDispatcher::action() {
	for (auto& f : functors)
		f->scene = scene;
	for (auto& b : *scene->bodies)
		if (b) processBody(*b, sweepDist);
}

bool IGeomDispatcher::explicitAction(Scene& sc, const std::shared_ptr<Body>& b1, const std::shared_ptr<Body>& b2, Interaction& I, bool force) {
	if (!b1->shape || !b2->shape) throw std::runtime_error("Both bodies need a shape to create an interaction.");
	const DispatchEntry& e = get(*b1->shape, *b2->shape);
	if (!e.f)
		throw std::runtime_error("No IGeomFunctor for " + b1->shape->getClassName() + "+" + b2->shape->getClassName() +
		                         " (add one to the InteractionLoop).");
	e.f->scene = &sc;
	if (e.swap) std::swap(I.id1, I.id2), I.cellDist = -I.cellDist;
	const Body&    B1     = e.swap ? *b2 : *b1;
	const Body&    B2     = e.swap ? *b1 : *b2;
	const Vector3r shift2 = sc.isPeriodic && sc.cell && I.cellDist != Vector3i::Zero() ? sc.cell->intrShiftPos(I.cellDist) : Vector3r::Zero();
	return static_cast<IGeomFunctor*>(e.f)->go(*B1.shape, *B2.shape, *B1.state, *B2.state, shift2, force, I);
}

void IPhysDispatcher::explicitAction(const std::shared_ptr<Material>& m1, const std::shared_ptr<Material>& m2, Interaction& I) {
	if (!m1 || !m2) throw std::runtime_error("Both bodies need a material to create interaction physics.");
	const DispatchEntry& e = get(*m1, *m2);
	if (!e.f)
		throw std::runtime_error("IPhysDispatcher: no IPhysFunctor accepts the materials " + m1->getClassName() + "+" + m2->getClassName() +
		                         " of interaction #" + std::to_string(I.id1) + "+#" + std::to_string(I.id2) + ".");
	if (e.swap) static_cast<IPhysFunctor*>(e.f)->go(m2, m1, I);
	else static_cast<IPhysFunctor*>(e.f)->go(m1, m2, I);
}

}  // namespace yade
