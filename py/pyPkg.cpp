// Python side of the engines, functors and scene measures: dispatcher introspection, functor methods and the
// C++ part of yade.utils (module yade._utils).
#include "core/Omega.hpp"
#include "pkg/common/BoundFunctors.hpp"
#include "pkg/common/Collider.hpp"
#include "pkg/common/Engines.hpp"
#include "pkg/common/OpenGLRenderer.hpp"
#include "pkg/common/Shapes.hpp"
#include "pkg/dem/CohFrict.hpp"
#include "pkg/dem/FrictPhys.hpp"
#include "pkg/dem/HertzMindlin.hpp"
#include "pkg/dem/HydroForceEngine.hpp"
#include "pkg/dem/Integrator.hpp"
#include "pkg/dem/NewtonIntegrator.hpp"
#include "pkg/dem/ScGeom.hpp"
#include "pkg/dem/TimeStepper.hpp"
#include "py/pySerializable.hpp"

namespace yade { namespace py {

std::string fetchPythonError();
void        runPythonCommand(const std::string& command, const std::string& who);

namespace {
	Scene& scene() { return accessedScene(); }

	// ---- dispatchers ----
	template <class D> bp::dict dispMatrix(D& d, bool names) {
		bp::dict r;
		ClassRegistry::finalize();
		std::vector<const ClassInfo*> roots;
		for (auto& f : d.functors) {
			if (!f) continue;
			auto types = f->argTypes();
			// every pair of concrete classes below the functor's argument types
			std::vector<std::vector<const ClassInfo*>> cands(types.size());
			for (size_t k = 0; k < types.size(); k++)
				if (const ClassInfo* base = ClassRegistry::find(types[k]))  // (a renderer's functor may name a shape not in this version)
					for (const ClassInfo* c : ClassRegistry::all())
						if (c->isA(*base)) cands[k].push_back(c);
			if (types.size() == 1) {
				for (auto* c : cands[0]) {
					const DispatchEntry& e = d.resolve1(*c);
					if (e.f) r[names ? bp::object(c->name) : bp::object(c->classIndex)] = e.f->getClassName();
				}
			} else if (types.size() == 2) {
				for (auto* a : cands[0])
					for (auto* b : cands[1]) {
						const DispatchEntry& e = d.resolve2(*a, *b);
						if (!e.f) continue;
						bp::tuple k = names ? bp::make_tuple(a->name, b->name) : bp::make_tuple(a->classIndex, b->classIndex);
						r[k]        = e.f->getClassName();
					}
			}
		}
		return r;
	}
	bp::dict boundDispMatrix(BoundDispatcher& d, bool names) { return dispMatrix(d, names); }
	bp::dict geomDispMatrix(IGeomDispatcher& d, bool names) { return dispMatrix(d, names); }
	bp::dict physDispMatrix(IPhysDispatcher& d, bool names) { return dispMatrix(d, names); }
	bp::dict lawDispMatrix(LawDispatcher& d, bool names) { return dispMatrix(d, names); }

	SerPtr entryFunctor(const DispatchEntry& e) { return e.f ? e.f->shared_from_this() : SerPtr(); }
	SerPtr boundDispFunctor(BoundDispatcher& d, const std::shared_ptr<Shape>& s) {
		if (!s) throw TypeError("dispFunctor needs a Shape.");
		return entryFunctor(d.resolve1(s->classInfo()));
	}
	SerPtr geomDispFunctor(IGeomDispatcher& d, const std::shared_ptr<Shape>& a, const std::shared_ptr<Shape>& b) {
		if (!a || !b) throw TypeError("dispFunctor needs two Shapes.");
		return entryFunctor(d.get(*a, *b));
	}
	SerPtr physDispFunctor(IPhysDispatcher& d, const std::shared_ptr<Material>& a, const std::shared_ptr<Material>& b) {
		if (!a || !b) throw TypeError("dispFunctor needs two Materials.");
		return entryFunctor(d.get(*a, *b));
	}
	SerPtr lawDispFunctor(LawDispatcher& d, const std::shared_ptr<IGeom>& a, const std::shared_ptr<IPhys>& b) {
		if (!a || !b) throw TypeError("dispFunctor needs an IGeom and an IPhys.");
		return entryFunctor(d.get(*a, *b));
	}
	// the renderer's dispatchers (one argument each)
	template <class D> bp::dict glDispMatrix(D& d, bool names) { return dispMatrix(d, names); }
	template <class D, class A> SerPtr glDispFunctor(D& d, const std::shared_ptr<A>& a) {
		if (!a) throw TypeError("dispFunctor needs a " + A::staticClassInfo().name + ".");
		return entryFunctor(d.resolve1(a->classInfo()));
	}
	void rendererHideBody(OpenGLRenderer& r, int id) { r.hideBody(id); }
	void rendererShowBody(OpenGLRenderer& r, int id) { r.showBody(id); }
	void rendererRender(OpenGLRenderer&) { throw std::runtime_error("OpenGLRenderer.render: the 3D view is not available in this version (nothing draws)."); }
	void rendererSetRefSe3(OpenGLRenderer&) {
		for (const auto& b : *scene().bodies)
			if (b && b->state) {
				b->state->refPos = b->state->pos;
				b->state->refOri = b->state->ori;
			}
		if (scene().isPeriodic && scene().cell) scene().cell->refHSize = scene().cell->hSize, scene().cell->update();
	}

	bp::list functorBases(const Functor& f) {
		bp::list l;
		std::vector<std::string> t;
		if (auto* x = dynamic_cast<const BoundFunctor*>(&f)) t = x->argTypes();
		else if (auto* x = dynamic_cast<const IGeomFunctor*>(&f)) t = x->argTypes();
		else if (auto* x = dynamic_cast<const IPhysFunctor*>(&f)) t = x->argTypes();
		else if (auto* x = dynamic_cast<const LawFunctor*>(&f)) t = x->argTypes();
		else if (auto* x = dynamic_cast<const GlFunctorTypes*>(&f)) t = x->argTypes();
		for (auto& s : t)
			l.append(s);
		return l;
	}

	// ---- ScGeom, laws, MatchMaker ----
	const State& stateOf(long id) {
		const auto& b = scene().bodies->at(id);
		if (!b) throw IndexError("Body id out of range.");
		return *b->state;
	}
	Vector3r incidentVel(const ScGeom& g, const std::shared_ptr<Interaction>& I, bool avoidGranularRatcheting) {
		return g.getIncidentVel(KinRef(stateOf(I->id1)), KinRef(stateOf(I->id2)), Vector3r::Zero(), avoidGranularRatcheting);
	}
	Vector3r relAngVel(const ScGeom& g, const std::shared_ptr<Interaction>& I) { return g.getRelAngVel(stateOf(I->id1), stateOf(I->id2)); }
	double   csElasticEnergy(Law2_ScGeom_FrictPhys_CundallStrack& l) {
                l.scene = &scene();
                return static_cast<double>(l.elasticEnergy());
	}
	double csPlasticDissipation(const Law2_ScGeom_FrictPhys_CundallStrack& l) { return static_cast<double>(l.plasticDissipationValue); }
	void   csInitPlasticDissipation(Law2_ScGeom_FrictPhys_CundallStrack& l, double v) { l.plasticDissipationValue = v; }
	// Law2_ScGeom6D_CohFrictPhys_CohesionMoment's sums over the contacts
	template <Real (Law2_ScGeom6D_CohFrictPhys_CohesionMoment::*f)() const> double cohEnergy(Law2_ScGeom6D_CohFrictPhys_CohesionMoment& l) {
		l.scene = &scene();
		return static_cast<double>((l.*f)());
	}
	double cohPlasticDissipation(const Law2_ScGeom6D_CohFrictPhys_CohesionMoment& l) { return static_cast<double>(l.plasticDissipationValue); }
	void   cohInitPlasticDissipation(Law2_ScGeom6D_CohFrictPhys_CohesionMoment& l, double v) { l.plasticDissipationValue = v; }
	// (Law2_ScGeom_MindlinPhys_Mindlin's sums over the scene's contacts)
	template <Real (Law2_ScGeom_MindlinPhys_Mindlin::*f)() const> double mindlinSum(Law2_ScGeom_MindlinPhys_Mindlin& l) {
		l.scene = &scene();
		return static_cast<double>((l.*f)());
	}
	double mmCall(const MatchMaker& m, int id1, int id2, double v1, double v2) { return static_cast<double>(m(id1, id2, v1, v2)); }
	double mmFallback(const MatchMaker& m, double v1, double v2) { return static_cast<double>(m.computeFallback(v1, v2)); }
	bool   colliderIsActivated(InsertionSortCollider& c) {
                c.scene = &scene();
                return c.isActivated();
	}
	// HydroForceEngine's helper methods (on the current scene)
	template <void (HydroForceEngine::*f)()> void hydro(HydroForceEngine& e) {
		e.scene = &scene();
		(e.*f)();
	}
	void hydroResolution(HydroForceEngine& e, double tfin, double dt) {
		e.scene = &scene();
		e.fluidResolution(tfin, dt);
	}
	// Integrator.slaves: a list of groups (lists) of engines, kept as one list and the groups' sizes
	bp::list integratorSlaves(const Integrator& I) {
		bp::list r;
		size_t   at = 0;
		for (const int n : I.slaveGroups) {
			bp::list g;
			for (int j = 0; j < n && at < I.slaveEngines.size(); j++, at++)
				g.append(toObject(I.slaveEngines[at]));
			r.append(g);
		}
		return r;
	}
	void integratorSetSlaves(Integrator& I, bp::object l) {
		std::vector<std::shared_ptr<Engine>> es;
		std::vector<int>                     groups;
		auto one = [&](PyObject* o) {
			auto e = std::dynamic_pointer_cast<Engine>(fromPython(o, &Engine::staticClassInfo(), I.getClassName() + ".slaves item"));
			if (!e) throw TypeError(I.getClassName() + ".slaves: an item is None, not an Engine.");
			es.push_back(e);
		};
		const long n = bp::len(l);
		for (long i = 0; i < n; i++) {
			bp::object item = l[i];
			if (PySequence_Check(item.ptr()) && !PyUnicode_Check(item.ptr())) {
				const long m = bp::len(item);
				for (long j = 0; j < m; j++)
					one(bp::object(item[j]).ptr());
				groups.push_back(int(m));
			} else {
				one(item.ptr());
				groups.push_back(1);
			}
		}
		I.slaveEngines = es;
		I.slaveGroups  = groups;
	}
	bp::tuple dumpBounds(InsertionSortCollider&) {
		bp::list ax[3];
		for (auto& b : *scene().bodies)
			if (b && b->bound)
				for (int a = 0; a < 3; a++) {
					ax[a].append(bp::make_tuple(static_cast<double>(b->bound->min[a]), -b->id));
					ax[a].append(bp::make_tuple(static_cast<double>(b->bound->max[a]), b->id));
				}
		for (auto& l : ax)
			l.sort();
		return bp::make_tuple(ax[0], ax[1], ax[2]);
	}

	// ---- yade._utils ----
	double PWaveTimeStep() { return static_cast<double>(shop::PWaveTimeStep(scene())); }
	double unbalancedForce(bool useMaxForce) { return static_cast<double>(shop::unbalancedForce(scene(), useMaxForce)); }
	bp::object kineticEnergy(bool findMaxId) {
		int  id = -1;
		Real e  = shop::kineticEnergy(scene(), findMaxId ? &id : nullptr);
		if (findMaxId) return bp::make_tuple(static_cast<double>(e), id);
		return bp::object(static_cast<double>(e));
	}
	Matrix3r flipCell(const Matrix3r& flip) { return shop::flipCell(scene(), flip); }
	std::shared_ptr<Interaction> createInteraction(long id1, long id2, bool virtualI) {
		Scene& s  = scene();
		auto&  b1 = s.bodies->at(id1);
		auto&  b2 = s.bodies->at(id2);
		if (!b1 || !b2) throw IndexError("Body id out of range.");
		if (s.interactions->find(Body::id_t(id1), Body::id_t(id2))) throw std::runtime_error("Interaction #" + std::to_string(id1) + "+#" + std::to_string(id2) + " already exists.");
		if (b1->isClump() || b2->isClump()) throw ValueError("createInteraction: body #" + std::to_string(b1->isClump() ? id1 : id2) + " is a clump (its members interact, not the clump).");
		if (b1->isClumpMember() && b2->isClumpMember() && b1->clumpId == b2->clumpId)
			throw ValueError("createInteraction: #" + std::to_string(id1) + " and #" + std::to_string(id2) + " are members of one clump (they never interact).");
		InteractionLoop* il = nullptr;
		for (auto& e : s.engines)
			if ((il = dynamic_cast<InteractionLoop*>(e.get()))) break;
		if (!il) throw std::runtime_error("createInteraction needs an InteractionLoop in O.engines (its functors make the interaction).");
		auto I      = std::make_shared<Interaction>(Body::id_t(id1), Body::id_t(id2));
		I->iterBorn = s.iter;
		if (s.isPeriodic && s.cell) {
			// (the image of #2 nearest to #1: its cell in the unsheared coordinates, where the cells are boxes)
			const Vector3r d = s.cell->unshearPt(b1->state->pos - b2->state->pos);
			for (int k = 0; k < 3; k++)
				I->cellDist[k] = int(math::floor(d[k] / s.cell->size[k] + Real(0.5)));
		}
		for (auto& f : il->geomDispatcher->functors)
			f->scene = &s;
		for (auto& f : il->physDispatcher->functors)
			f->scene = &s;
		il->geomDispatcher->explicitAction(s, b1, b2, *I, true);
		if (!virtualI) {
			const auto& m1 = s.bodies->at(I->id1)->material;
			const auto& m2 = s.bodies->at(I->id2)->material;
			il->physDispatcher->explicitAction(m1, m2, *I);
			I->iterMadeReal = s.iter;
		}
		s.interactions->insert(I);
		return I;
	}
	double getSpheresVolume(int mask) {
		Real v = 0;
		for (auto& b : *scene().bodies)
			if (b && b->shape && b->maskOk(mask))
				if (auto* s = dynamic_cast<const Sphere*>(b->shape.get())) v += Real(4) / 3 * math::pi * math::pow3(s->radius);
		return static_cast<double>(v);
	}
	double getSpheresMass(int mask) {
		Real m = 0;
		for (auto& b : *scene().bodies)
			if (b && b->shape && b->maskOk(mask) && dynamic_cast<const Sphere*>(b->shape.get())) m += b->state->mass;
		return static_cast<double>(m);
	}
	Vector3r momentum() {
		Vector3r r = Vector3r::Zero();
		for (auto& b : *scene().bodies)
			if (b && b->isDynamic() && !b->isClumpMember()) r += b->state->mass * b->state->vel;  // (a clump counts once)
		return r;
	}
	void calm(int mask) {
		for (auto& b : *scene().bodies)
			if (b && b->maskOk(mask)) {
				b->state->vel = b->state->angVel = b->state->angMom = Vector3r::Zero();
			}
		SphereKinematics::bump();
	}
	Vector3r scalarOnColorScale(double x, double xmin, double xmax) {
		// blue at xmin, through cyan, green and yellow, to red at xmax
		double t = xmax > xmin ? (x - xmin) / (xmax - xmin) : 0.5;
		t        = std::min(1.0, std::max(0.0, t));
		if (t < .25) return Vector3r(0, 4 * t, 1);
		if (t < .5) return Vector3r(0, 1, 1 - 4 * (t - .25));
		if (t < .75) return Vector3r(4 * (t - .5), 1, 0);
		return Vector3r(1, 1 - 4 * (t - .75), 0);
	}
	bp::list timingDeltasData(const TimingDeltas& t) {
		bp::list l;
		for (auto& d : t.data)
			l.append(bp::make_tuple(d.label, d.nsec, d.count));
		return l;
	}
	void     timingDeltasReset(TimingDeltas& t) { t.reset(); }
	bp::list timingEngines() {
		bp::list l;
		for (auto& e : scene().engines)
			l.append(bp::make_tuple(toObject(e), e->execTime, e->execCount));
		return l;
	}
}  // namespace

// O.engines of a new scene (at start-up, after O.reset()): the original's default list (doc/decisions.md)
std::vector<std::shared_ptr<Engine>> defaultEngines() {
	auto coll = std::make_shared<InsertionSortCollider>();
	coll->boundDispatcher->functors = { std::make_shared<Bo1_Sphere_Aabb>(), std::make_shared<Bo1_Facet_Aabb>(), std::make_shared<Bo1_Box_Aabb>() };
	coll->boundDispatcher->postLoad("functors");
	coll->label = "collider";
	auto loop   = std::make_shared<InteractionLoop>();
	loop->geomDispatcher->functors = { std::make_shared<Ig2_Sphere_Sphere_ScGeom>(), std::make_shared<Ig2_Facet_Sphere_ScGeom>(), std::make_shared<Ig2_Box_Sphere_ScGeom>() };
	loop->physDispatcher->functors = { std::make_shared<Ip2_FrictMat_FrictMat_FrictPhys>() };
	loop->lawDispatcher->functors  = { std::make_shared<Law2_ScGeom_FrictPhys_CundallStrack>() };
	loop->geomDispatcher->postLoad("functors");
	loop->physDispatcher->postLoad("functors");
	loop->lawDispatcher->postLoad("functors");
	loop->label                    = "interactionLoop";
	auto ts                        = std::make_shared<GlobalStiffnessTimeStepper>();
	ts->timeStepUpdateInterval     = 10;
	ts->label                      = "timeStepper";
	auto newton                    = std::make_shared<NewtonIntegrator>();
	newton->label                  = "newton";
	return { std::make_shared<ForceResetter>(), coll, loop, ts, newton };
}

void exposeControllers();  // (py/pyControllers.cpp)
void exposePkg() {
	exposeControllers();
	SerConverters<BoundDispatcher>::reg();
	SerConverters<IGeomDispatcher>::reg();
	SerConverters<IPhysDispatcher>::reg();
	SerConverters<LawDispatcher>::reg();
	SerConverters<ScGeom>::reg();
	SerConverters<Law2_ScGeom_FrictPhys_CundallStrack>::reg();
	SerConverters<Law2_ScGeom_MindlinPhys_Mindlin>::reg();
	SerConverters<MatchMaker>::reg();
	SerConverters<InsertionSortCollider>::reg();
	SerConverters<TimingDeltas>::reg();
	addProperty("TimingDeltas", "data", bp::make_function(YADE_ACCESS(&timingDeltasData)), bp::object(), "Get timing data as list of tuples (label, execTime[nsec], execCount) (one tuple per checkpoint)");
	addMethod("TimingDeltas", "reset", bp::make_function(YADE_ACCESS(&timingDeltasReset)));
	using bp::arg;
	using bp::make_function;
	addMethod("BoundDispatcher", "dispMatrix", make_function(YADE_ACCESS(&boundDispMatrix), bp::default_call_policies(), (arg("self"), arg("names") = true)));
	addMethod("IGeomDispatcher", "dispMatrix", make_function(YADE_ACCESS(&geomDispMatrix), bp::default_call_policies(), (arg("self"), arg("names") = true)));
	addMethod("IPhysDispatcher", "dispMatrix", make_function(YADE_ACCESS(&physDispMatrix), bp::default_call_policies(), (arg("self"), arg("names") = true)));
	addMethod("LawDispatcher", "dispMatrix", make_function(YADE_ACCESS(&lawDispMatrix), bp::default_call_policies(), (arg("self"), arg("names") = true)));
	addMethod("BoundDispatcher", "dispFunctor", make_function(YADE_ACCESS(&boundDispFunctor)));
	addMethod("IGeomDispatcher", "dispFunctor", make_function(YADE_ACCESS(&geomDispFunctor)));
	addMethod("IPhysDispatcher", "dispFunctor", make_function(YADE_ACCESS(&physDispFunctor)));
	addMethod("LawDispatcher", "dispFunctor", make_function(YADE_ACCESS(&lawDispFunctor)));
#define YADE_GL_DISPATCHER_PY_(D, A)                                                                                                           \
	SerConverters<D>::reg();                                                                                                           \
	addMethod(#D, "dispMatrix", make_function(YADE_ACCESS(&glDispMatrix<D>), bp::default_call_policies(), (arg("self"), arg("names") = true))); \
	addMethod(#D, "dispFunctor", make_function(YADE_ACCESS((&glDispFunctor<D, A>))));
	YADE_GL_DISPATCHER_PY_(GlShapeDispatcher, Shape)
	YADE_GL_DISPATCHER_PY_(GlStateDispatcher, State)
	YADE_GL_DISPATCHER_PY_(GlBoundDispatcher, Bound)
	YADE_GL_DISPATCHER_PY_(GlIGeomDispatcher, IGeom)
	YADE_GL_DISPATCHER_PY_(GlIPhysDispatcher, IPhys)
#undef YADE_GL_DISPATCHER_PY_
	SerConverters<OpenGLRenderer>::reg();
	addMethod("OpenGLRenderer", "hideBody", make_function(YADE_ACCESS(&rendererHideBody), bp::default_call_policies(), (arg("self"), arg("id"))));
	addMethod("OpenGLRenderer", "showBody", make_function(YADE_ACCESS(&rendererShowBody), bp::default_call_policies(), (arg("self"), arg("id"))));
	addMethod("OpenGLRenderer", "render", make_function(YADE_ACCESS(&rendererRender)));
	addMethod("OpenGLRenderer", "setRefSe3", make_function(YADE_ACCESS(&rendererSetRefSe3)));
	addProperty("Functor", "bases", make_function(YADE_ACCESS(&functorBases)), bp::object(), "Ordered list of types (as strings) this functor accepts.");
	addMethod("ScGeom", "incidentVel", make_function(YADE_ACCESS(&incidentVel), bp::default_call_policies(), (arg("self"), arg("i"), arg("avoidGranularRatcheting") = true)));
	addMethod("ScGeom", "relAngVel", make_function(YADE_ACCESS(&relAngVel), bp::default_call_policies(), (arg("self"), arg("i"))));
	addMethod("Law2_ScGeom_FrictPhys_CundallStrack", "elasticEnergy", make_function(YADE_ACCESS(&csElasticEnergy)));
	addMethod("Law2_ScGeom_FrictPhys_CundallStrack", "plasticDissipation", make_function(YADE_ACCESS(&csPlasticDissipation)));
	addMethod("Law2_ScGeom_FrictPhys_CundallStrack", "initPlasticDissipation", make_function(YADE_ACCESS(&csInitPlasticDissipation)));
	SerConverters<Law2_ScGeom6D_CohFrictPhys_CohesionMoment>::reg();
	{
		using L = Law2_ScGeom6D_CohFrictPhys_CohesionMoment;
		const char* c = "Law2_ScGeom6D_CohFrictPhys_CohesionMoment";
		addMethod(c, "elasticEnergy", make_function(YADE_ACCESS(&cohEnergy<&L::elasticEnergy>)));
		addMethod(c, "normElastEnergy", make_function(YADE_ACCESS(&cohEnergy<&L::normElastEnergy>)));
		addMethod(c, "shearElastEnergy", make_function(YADE_ACCESS(&cohEnergy<&L::shearElastEnergy>)));
		addMethod(c, "bendingElastEnergy", make_function(YADE_ACCESS(&cohEnergy<&L::bendingElastEnergy>)));
		addMethod(c, "twistElastEnergy", make_function(YADE_ACCESS(&cohEnergy<&L::twistElastEnergy>)));
		addMethod(c, "plasticDissipation", make_function(YADE_ACCESS(&cohPlasticDissipation)));
		addMethod(c, "initPlasticDissipation", make_function(YADE_ACCESS(&cohInitPlasticDissipation), bp::default_call_policies(), (arg("self"), arg("value") = 0.)));
	}
	addMethod("Law2_ScGeom_MindlinPhys_Mindlin", "normElastEnergy", make_function(YADE_ACCESS(&mindlinSum<&Law2_ScGeom_MindlinPhys_Mindlin::normElastEnergy>)));
	addMethod("Law2_ScGeom_MindlinPhys_Mindlin", "contactsAdhesive", make_function(YADE_ACCESS(&mindlinSum<&Law2_ScGeom_MindlinPhys_Mindlin::contactsAdhesive>)));
	addMethod("Law2_ScGeom_MindlinPhys_Mindlin", "ratioSlidingContacts", make_function(YADE_ACCESS(&mindlinSum<&Law2_ScGeom_MindlinPhys_Mindlin::ratioSlidingContacts>)));
	addMethod("MatchMaker", "__call__", make_function(YADE_ACCESS(&mmCall), bp::default_call_policies(), (arg("self"), arg("id1"), arg("id2"), arg("val1") = std::numeric_limits<double>::quiet_NaN(), arg("val2") = std::numeric_limits<double>::quiet_NaN())));
	addMethod("MatchMaker", "computeFallback", make_function(YADE_ACCESS(&mmFallback), bp::default_call_policies(), (arg("self"), arg("val1"), arg("val2"))));
	SerConverters<Integrator>::reg();
	addProperty("Integrator", "slaves", make_function(YADE_ACCESS(&integratorSlaves)), make_function(YADE_ACCESS(&integratorSetSlaves)),
	            "List of lists of Engines to calculate the force acting on the particles; to obtain the derivatives of the states, engines inside will be run sequentially.");
	SerConverters<HydroForceEngine>::reg();
	addMethod("HydroForceEngine", "initialization", make_function(YADE_ACCESS(&hydro<&HydroForceEngine::initialization>)));
	addMethod("HydroForceEngine", "averageProfile", make_function(YADE_ACCESS(&hydro<&HydroForceEngine::averageProfile>)));
	addMethod("HydroForceEngine", "computeRadiusParts", make_function(YADE_ACCESS(&hydro<&HydroForceEngine::computeRadiusParts>)));
	addMethod("HydroForceEngine", "turbulentFluctuation", make_function(YADE_ACCESS(&hydro<&HydroForceEngine::turbulentFluctuation>)));
	addMethod("HydroForceEngine", "turbulentFluctuationZDep", make_function(YADE_ACCESS(&hydro<&HydroForceEngine::turbulentFluctuationZDep>)));
	addMethod("HydroForceEngine", "fluidResolution", make_function(YADE_ACCESS(&hydroResolution), bp::default_call_policies(), (arg("self"), arg("tfin"), arg("dt"))));
	addMethod("InsertionSortCollider", "isActivated", make_function(YADE_ACCESS(&colliderIsActivated)));
	addMethod("InsertionSortCollider", "dumpBounds", make_function(YADE_ACCESS(&dumpBounds)));

	Omega::instance().runPythonCommand = runPythonCommand;
	Omega::instance().describePythonError = [] {
		PyGILState_STATE g = PyGILState_Ensure();
		std::string      m = PyErr_Occurred() ? fetchPythonError() : std::string();
		PyGILState_Release(g);
		return m;
	};

	bp::object   u(bp::handle<>(bp::borrowed(PyImport_AddModule("yade._utils"))));
	bp::scope    s(u);
	bp::def("PWaveTimeStep", YADE_ACCESS(&PWaveTimeStep), "Get timestep accoring to the velocity of P-Wave propagation; computed from sphere radii, rigidities and masses.");
	bp::def("unbalancedForce", YADE_ACCESS(&unbalancedForce), (arg("useMaxForce") = false), "Compute the ratio of mean (or maximum, if *useMaxForce*) summary force on bodies and mean force magnitude on interactions. For perfectly static equilibrium, summary force on all bodies is zero (since forces from interactions cancel out and induce no acceleration of particles); this ratio will tend to zero as simulation stabilizes, though zero is never reached because of finite precision computation. Sufficiently small value can be e.g. 1e-2 or smaller, depending on how much equilibrium it should be.");
	bp::def("kineticEnergy", YADE_ACCESS(&kineticEnergy), (arg("findMaxId") = false), "Compute overall kinetic energy of the simulation as\n\n.. math:: \\sum\\frac{1}{2}\\left(m_i\\vec{v}_i^2+\\vec{\\omega}(\\mat{I}\\vec{\\omega}^T)\\right).\n\nFor :yref:`aspherical<Body.aspherical>` bodies, the inertia tensor $\\mat{I}$ is transformed to global frame, before multiplied by $\\vec{\\omega}$, therefore the value should be accurate.");
	bp::def("flipCell", YADE_ACCESS(&flipCell), (arg("flip") = Matrix3r(Matrix3r::Zero())), "Flip periodic cell so that angles between $R^3$ axes and transformed axes are as small as possible, using the two following facts:1. repeating in $R^3$ space the corners of a periodic cell defines a regular grid; 2. two cells leading through this process to a unique grid are equivalent and can be flipped one over another. Flipping necessitates adjustment of :yref:`Interaction.cellDist` for interactions that cross the boundary and didn't before (or vice versa), and re-initialization of collider. The *flip* argument can be used to specify desired flip: integers, each column for one axis; if zero matrix, best fit (minimizing the angles) is computed automatically.\n\nIn c++, this function is accessible as ``Shop::flipCell``.");
	bp::def("createInteraction", YADE_ACCESS(&createInteraction), (arg("id1"), arg("id2"), arg("virtualI") = false), "Create interaction between given bodies by hand.\n\nIf virtualI=False, current engines are searched for :yref:`IGeomDispatcher` and :yref:`IPhysDispatcher` (might be both hidden in :yref:`InteractionLoop`). Geometry is created using ``force`` parameter of the :yref:`geometry dispatcher<IGeomDispatcher>`, wherefore the interaction will exist even if bodies do not spatially overlap and the functor would return ``false`` under normal circumstances.\n\nIf virtualI=True the interaction is left in a virtual state.\n\n.. warning:: This function will very likely behave incorrectly for periodic simulations (though it could be extended it to handle it farily easily).");
	bp::def("getSpheresVolume", YADE_ACCESS(&getSpheresVolume), (arg("mask") = -1), "Compute the total volume of spheres in the simulation, mask parameter is considered");
	bp::def("getSpheresMass", YADE_ACCESS(&getSpheresMass), (arg("mask") = -1), "Compute the total mass of spheres in the simulation, mask parameter is considered");
	bp::def("momentum", YADE_ACCESS(&momentum), "Total linear momentum of dynamic bodies.");
	bp::def("calm", YADE_ACCESS(&calm), (arg("mask") = -1), "Set translational and rotational velocities of bodies to zero. Applied to all bodies by default. To calm only some bodies, use mask parameter, it will calm only bodies with groupMask compatible to given value");
	bp::def("scalarOnColorScale", YADE_ACCESS(&scalarOnColorScale), (arg("x"), arg("xmin") = 0., arg("xmax") = 1.), "Map a scalar to a color: blue at xmin, red at xmax.");
	bp::def("_timingEngines", YADE_ACCESS(&timingEngines));
}

}}  // namespace yade::py
