// Python binding of Omega (the `O` object), the scene's containers and the extra methods of the core classes.
#include <unordered_set>
#include "core/Dispatching.hpp"
#include "core/Omega.hpp"
#include "core/Serialization.hpp"
#include "pkg/common/Clump.hpp"
#include "pkg/common/Shapes.hpp"
#include "py/minieigen.hpp"
#include "py/pySerializable.hpp"

#include <omp.h>
#include <boost/version.hpp>
#include <sqlite3.h>
#include <Eigen/Core>

namespace yade { namespace py {

namespace {
	// (every entry point below is an access: YADE_ACCESS in exposeOmega wraps each of them)
	Scene& scene() { return accessedScene(); }
	struct GilRelease {
		PyThreadState* st;
		GilRelease() : st(PyEval_SaveThread()) { }
		~GilRelease() { PyEval_RestoreThread(st); }
	};

	long normIndex(long i, size_t n, const char* msg) {
		if (i < 0) i += long(n);
		if (i < 0 || size_t(i) >= n) throw IndexError(msg);
		return i;
	}

	// ---------------- labels ----------------
	void collectLabeled(const SerPtr& p, std::vector<SerPtr>& out, int depth = 0) {
		if (!p || depth > 8) return;
		const ClassInfo& ci = p->classInfo();
		static const ClassInfo* eng = &Engine::staticClassInfo();
		static const ClassInfo* fun = &Functor::staticClassInfo();
		if (ci.isA(*eng) || ci.isA(*fun)) {
			const AttrInfo* la = ci.findAttr("label");
			if (la && !std::get<std::string>(la->get(*p)).empty()) out.push_back(p);
		} else
			return;  // labels live on engines and functors and what they contain
		for (const AttrInfo* a : ci.allAttrs()) {
			if (a->type == VariantIndex<SerPtr, AttrValue>::value) collectLabeled(std::get<SerPtr>(a->get(*p)), out, depth + 1);
			else if (a->type == VariantIndex<SerPtrVec, AttrValue>::value) {
				AttrValue v = a->get(*p);  // keep the vector alive while iterating
				for (auto& q : std::get<SerPtrVec>(v))
					collectLabeled(q, out, depth + 1);
			}
		}
	}
	void updateLabels(const std::vector<std::shared_ptr<Engine>>& engines) {
		std::vector<SerPtr> labeled;
		for (auto& e : engines)
			collectLabeled(e, labeled);
		bp::object builtins = bp::import("builtins");
		for (auto& p : labeled) {
			std::string lab = std::get<std::string>(p->getAttr("label"));
			bp::setattr(builtins, lab.c_str(), toObject(p));
		}
	}

	// ---------------- bodies ----------------
	struct pyBodyContainer {
		long appendOne(const std::shared_ptr<Body>& b) {
			if (!b) throw TypeError("Cannot append None to O.bodies.");
			Scene&   s = scene();
			return s.bodies->insert(b, s.iter, s.time);
		}
		bp::object append(bp::object o) {
			bp::extract<std::shared_ptr<Body>> one(o);
			if (one.check() && o.ptr() != Py_None) return bp::object(appendOne(one()));
			if (!PySequence_Check(o.ptr()) || PyUnicode_Check(o.ptr()))
				throw TypeError("O.bodies.append takes a Body or a sequence of Bodies, not " + std::string(Py_TYPE(o.ptr())->tp_name) + ".");
			std::vector<std::shared_ptr<Body>> bs;
			for (int i = 0; i < bp::len(o); i++) {
				bp::extract<std::shared_ptr<Body>> e(o[i]);
				if (!e.check() || !e()) throw TypeError("O.bodies.append: item " + std::to_string(i) + " is not a Body.");
				bs.push_back(e());
			}
			// check all before inserting any, so that a bad list changes nothing
			std::unordered_set<const Body*> seen;
			seen.reserve(bs.size());
			for (size_t i = 0; i < bs.size(); i++) {
				if (bs[i]->id >= 0)
					throw IndexError("Body already has id " + std::to_string(bs[i]->id) + " set; appending such body (for the second time) is not allowed.");
				if (!seen.insert(bs[i].get()).second) throw IndexError("The same body is twice in the list appended to O.bodies.");
			}
			bp::list ids;
			Scene&   s = scene();
			for (auto& b : bs)
				ids.append(s.bodies->insert(b, s.iter, s.time));
			return std::move(ids);
		}
		std::shared_ptr<Body> get(long id) { return scene().bodies->at(id, true); }
		long                  len() { return long(scene().bodies->size()); }
		bp::object            iter() {
                        bp::list l;
                        for (auto& b : *scene().bodies)
                                if (b) l.append(b);
                        return l.attr("__iter__")();
		}
		bool erase(long id, bool eraseClumpMembers) {
			// (interactions of the erased body go with it; a clump's members become standalone, or go too)
			if (id < 0 || id > long(std::numeric_limits<Body::id_t>::max())) return false;
			return clumps::erase(scene(), Body::id_t(id), eraseClumpMembers);
		}
		// ---- clumps ----
		// a body id, or a list of them (ids: ints, numpy's too)
		static Body::id_t idOf(bp::object o, const char* where) {
			bp::extract<long> e(o);
			if (PyBool_Check(o.ptr()) || !e.check()) throw TypeError(std::string(where) + ": body ids must be integers, not " + Py_TYPE(o.ptr())->tp_name + ".");
			const long v = e();
			if (v < 0 || v > long(std::numeric_limits<Body::id_t>::max())) throw IndexError(std::string(where) + ": there is no body #" + std::to_string(v) + ".");
			return Body::id_t(v);
		}
		static std::vector<Body::id_t> idList(bp::object o, const char* where, bool oneAllowed) {
			std::vector<Body::id_t> r;
			if (oneAllowed && bp::extract<long>(o).check() && !PySequence_Check(o.ptr())) return { idOf(o, where) };
			if (!PySequence_Check(o.ptr()) || PyUnicode_Check(o.ptr()))
				throw TypeError(std::string(where) + ": a list of body ids is expected, not " + Py_TYPE(o.ptr())->tp_name + ".");
			for (long i = 0; i < bp::len(o); i++)
				r.push_back(idOf(o[i], where));
			return r;
		}
		bp::tuple appendClumped(bp::object o, int discretization) {
			if (!PySequence_Check(o.ptr()) || PyUnicode_Check(o.ptr()))
				throw TypeError("appendClumped takes a list of Bodies, not " + std::string(Py_TYPE(o.ptr())->tp_name) + ".");
			if (bp::len(o) == 0) throw ValueError("appendClumped: the list of bodies is empty.");
			std::vector<const Body*> bs;
			for (long i = 0; i < bp::len(o); i++) {
				bp::extract<std::shared_ptr<Body>> e(o[i]);
				if (!e.check() || !e()) throw TypeError("appendClumped: item " + std::to_string(i) + " is not a Body.");
				bs.push_back(e().get());
			}
			clumps::checkGrid(bs, std::max(0, discretization));  // (before anything is appended)
			bp::list ids = bp::extract<bp::list>(append(o));  // (checks all before appending any)
			std::vector<Body::id_t> v;
			for (long i = 0; i < bp::len(ids); i++)
				v.push_back(bp::extract<Body::id_t>(ids[i]));
			const Body::id_t cid = clumps::make(scene(), v, std::max(0, discretization));
			return bp::make_tuple(cid, ids);
		}
		long clump(bp::object o, int discretization) { return clumps::make(scene(), idList(o, "clump", false), std::max(0, discretization)); }
		void addToClump(bp::object b, bp::object c, int discretization) {
			clumps::addTo(scene(), idList(b, "addToClump", true), idOf(c, "addToClump"), std::max(0, discretization));
		}
		void releaseFromClump(bp::object b, bp::object c, int discretization) {
			const Body::id_t bid = idOf(b, "releaseFromClump"), cid = idOf(c, "releaseFromClump");
			if (!clumps::release(scene(), bid, cid, std::max(0, discretization)))
				if (PyErr_WarnEx(PyExc_UserWarning,
				                 ("releaseFromClump: clump #" + std::to_string(cid) + " has only 2 members; body #" + std::to_string(bid) +
				                  " is not released (erase the clump instead).")
				                         .c_str(),
				                 1) < 0)
					bp::throw_error_already_set();
		}
		bp::list replaceByClumps(bp::object templates, bp::object amounts, int discretization) {
			if (!PySequence_Check(templates.ptr()) || !PySequence_Check(amounts.ptr()))
				throw TypeError("replaceByClumps takes a list of clump templates (utils.clumpTemplate) and a list of amounts.");
			std::vector<clumps::Template> ts;
			for (long k = 0; k < bp::len(templates); k++) {
				bp::object t = templates[k];
				if (!PyObject_HasAttrString(t.ptr(), "relRadii") || !PyObject_HasAttrString(t.ptr(), "relPositions"))
					throw TypeError("replaceByClumps: template " + std::to_string(k) + " is not a clump template (utils.clumpTemplate: relRadii and relPositions).");
				clumps::Template c;
				bp::object       rr = t.attr("relRadii"), rp = t.attr("relPositions");
				for (long i = 0; i < bp::len(rr); i++)
					c.radii.push_back(bp::extract<Real>(rr[i])());
				for (long i = 0; i < bp::len(rp); i++) {
					bp::extract<Vector3r> e(rp[i]);
					if (!e.check()) throw TypeError("replaceByClumps: template " + std::to_string(k) + ": relPositions[" + std::to_string(i) + "] is not a Vector3.");
					c.pos.push_back(e());
				}
				ts.push_back(std::move(c));
			}
			std::vector<Real> am;
			for (long k = 0; k < bp::len(amounts); k++) {
				bp::extract<Real> e(amounts[k]);
				if (!e.check()) throw TypeError("replaceByClumps: amount " + std::to_string(k) + " is not a number.");
				am.push_back(e());
			}
			bp::list r;
			for (auto& [cid, ids] : clumps::replaceByClumps(scene(), ts, am, discretization)) {
				bp::list l;
				for (Body::id_t i : ids)
					l.append(i);
				r.append(bp::make_tuple(cid, l));
			}
			return r;
		}
		double getRoundness(bp::object excludeList) { return static_cast<double>(clumps::roundness(scene(), idList(excludeList, "getRoundness", false))); }
		void   updateClumpProperties(bp::object excludeList, int discretization) {
                        clumps::updateAll(scene(), idList(excludeList, "updateClumpProperties", false), std::max(0, discretization));
		}
		void growClump(bp::object c, double m, bool updateMass) {
			Scene& s = scene();
			clumps::grow(s, clumps::clumpBody(s, idOf(c, "growParticles"), "growParticles"), Real(m), updateMass);
		}
		void deleteClumpMember(const std::shared_ptr<Body>& clumpBody, const std::shared_ptr<Body>& memberBody) {
			if (!clumpBody || !memberBody) throw TypeError("deleteClumpMember takes the clump's Body and the member's Body.");
			Scene& s = scene();
			clumps::clumpBody(s, clumpBody->id, "deleteClumpMember");
			if (!(memberBody->isClumpMember() && memberBody->clumpId == clumpBody->id) || !s.bodies->exists(memberBody->id) || s.bodies->body[memberBody->id] != memberBody)
				throw ValueError("deleteClumpMember: body #" + std::to_string(memberBody->id) + " is not a member of clump #" + std::to_string(clumpBody->id) + ".");
			clumps::erase(s, memberBody->id, false);
		}
		void deleteClumpBody(const std::shared_ptr<Body>& clumpBody) {
			if (!clumpBody) throw TypeError("deleteClumpBody takes the clump's Body.");
			Scene& s = scene();
			Body&  b = clumps::clumpBody(s, clumpBody->id, "deleteClumpBody");
			if (&b != clumpBody.get()) throw ValueError("deleteClumpBody: the body given is not the one in O.bodies.");
			clumps::erase(s, clumpBody->id, false);
		}
		void clear() {
			for (auto& b : *scene().bodies)
				if (b) b->id = Body::ID_NONE;
			scene().bodies->clear();
			scene().interactions->clear();
		}
		bp::object replace(bp::object o) {
			clear();
			return append(o);
		}
		long insertAtId(const std::shared_ptr<Body>& b, long id) {
			return scene().bodies->insertAtId(b, Body::id_t(id), scene().iter, scene().time);
		}
	};

	// ---------------- interactions ----------------
	struct pyInteractionContainer {
		std::shared_ptr<Interaction> get(bp::object key) {
			bp::extract<bp::tuple> t(key);
			if (!t.check() || bp::len(key) != 2) throw TypeError("O.interactions must be indexed by a pair of body ids: O.interactions[id1,id2].");
			long id1 = bp::extract<long>(key[0]), id2 = bp::extract<long>(key[1]);
			auto I   = scene().interactions->find(Body::id_t(id1), Body::id_t(id2));
			if (!I) throw IndexError("No such interaction");
			return I;
		}
		bp::object iter() {
			bp::list l;
			for (auto& I : *scene().interactions)
				if (I->isReal()) l.append(I);
			return l.attr("__iter__")();
		}
		long len() { return long(scene().interactions->size()); }
		long countReal() { return long(scene().interactions->countReal()); }
		std::shared_ptr<Interaction> nth(long n) {
			long k = 0;
			for (auto& I : *scene().interactions)
				if (I->isReal() && k++ == n) return I;
			throw IndexError("Interaction number out of range (" + std::to_string(n) + ">=" + std::to_string(k) + ").");
		}
		bp::list withBody(long id, bool all) {
			bp::list l;
			for (auto& I : scene().interactions->withBody(Body::id_t(id)))
				if (all || I->isReal()) l.append(I);
			return l;
		}
		bp::list withBodyReal(long id) { return withBody(id, false); }
		bp::list withBodyAll(long id) { return withBody(id, true); }
		bp::list all(bool onlyReal) {
			bp::list l;
			for (auto& I : *scene().interactions)
				if (!onlyReal || I->isReal()) l.append(I);
			return l;
		}
		bool has(long id1, long id2, bool onlyReal) {
			auto I = scene().interactions->find(Body::id_t(id1), Body::id_t(id2));
			return I && (!onlyReal || I->isReal());
		}
		void erase(long id1, long id2) {
			if (!scene().interactions->erase(Body::id_t(id1), Body::id_t(id2))) throw IndexError("No such interaction");
		}
		void eraseNonReal() {
			scene().interactions->eraseNonReal();
		}
		void clear() {
			scene().interactions->clear();
		}
		bool getSerializeSorted() { return scene().interactions->serializeSorted; }
		void setSerializeSorted(bool b) { scene().interactions->serializeSorted = b; }
	};

	// ---------------- forces ----------------
	struct pyForceContainer {
		static Body::id_t checked(long id) {
			if (id < 0 || size_t(id) >= scene().bodies->size()) throw IndexError("Body id out of range.");
			return Body::id_t(id);
		}
		Vector3r f(long id, bool) {
			scene().forces.sync();
			return scene().forces.totalForce(checked(id));
		}
		Vector3r t(long id, bool) {
			scene().forces.sync();
			return scene().forces.totalTorque(checked(id));
		}
		void     addF(long id, const Vector3r& v, bool permanent) {
                        if (permanent) setPermF(id, scene().forces.getPermForce(checked(id)) + v);
                        else scene().forces.addForce(checked(id), v);
		}
		void addT(long id, const Vector3r& v, bool permanent) {
			if (permanent) setPermT(id, scene().forces.getPermTorque(checked(id)) + v);
			else scene().forces.addTorque(checked(id), v);
		}
		void     setPermF(long id, const Vector3r& v) { scene().forces.setPermForce(checked(id), v); }
		void     setPermT(long id, const Vector3r& v) { scene().forces.setPermTorque(checked(id), v); }
		Vector3r permF(long id) { return scene().forces.getPermForce(checked(id)); }
		Vector3r permT(long id) { return scene().forces.getPermTorque(checked(id)); }
		bool     getPermForceUsed() { return scene().forces.permForceUsed(); }
		void     reset(bool resetAll) {
                        scene().forces.reset(resetAll);
		}
		long syncCount() { return scene().forces.syncCount; }
	};

	// ---------------- materials ----------------
	struct pyMaterialContainer {
		long appendOne(const std::shared_ptr<Material>& m) {
			if (!m) throw TypeError("Cannot append None to O.materials.");
			auto& mats = scene().materials;
			for (auto& x : mats)
				if (x == m) throw IndexError("This material is already in O.materials (id " + std::to_string(m->id) + ").");
			m->id = int(mats.size());
			mats.push_back(m);
			return m->id;
		}
		bp::object append(bp::object o) {
			bp::extract<std::shared_ptr<Material>> one(o);
			if (one.check() && o.ptr() != Py_None) return bp::object(appendOne(one()));
			if (!PySequence_Check(o.ptr()) || PyUnicode_Check(o.ptr()))
				throw TypeError("O.materials.append takes a Material or a sequence of Materials.");
			bp::list ids;
			for (int i = 0; i < bp::len(o); i++) {
				bp::extract<std::shared_ptr<Material>> e(o[i]);
				if (!e.check() || !e()) throw TypeError("O.materials.append: item " + std::to_string(i) + " is not a Material.");
				ids.append(appendOne(e()));
			}
			return std::move(ids);
		}
		long index(const std::string& label) {
			auto& mats = scene().materials;
			for (size_t i = 0; i < mats.size(); i++)
				if (mats[i]->label == label) return long(i);
			throw KeyError("No material labeled '" + label + "'.");
		}
		std::shared_ptr<Material> get(bp::object key) {
			auto&                       mats = scene().materials;
			bp::extract<std::string> s(key);
			if (s.check()) return mats[index(s())];
			bp::extract<long> i(key);
			if (!i.check()) throw TypeError("O.materials must be indexed by an int or a label (str).");
			return mats[normIndex(i(), mats.size(), "Material id out of range.")];
		}
		long       len() { return long(scene().materials.size()); }
		bp::object iter() {
			bp::list l;
			for (auto& m : scene().materials)
				l.append(m);
			return l.attr("__iter__")();
		}
	};

	// ---------------- tags ----------------
	struct pyTags {
		std::string get(const std::string& k) {
			bool        found;
			std::string v = scene().getTag(k, found);
			if (!found) throw KeyError(k);
			return v;
		}
		void     set(const std::string& k, const std::string& v) { scene().setTag(k, v); }
		void     del(const std::string& k) { scene().delTag(k); }
		bool     has(const std::string& k) {
                        bool found;
                        scene().getTag(k, found);
                        return found;
		}
		bp::list keys() {
			bp::list l;
			for (auto& k : scene().tagKeys())
				l.append(k);
			return l;
		}
		bp::list values() {
			bp::list l;
			for (auto& k : scene().tagKeys())
				l.append(get(k));
			return l;
		}
		bp::list items() {
			bp::list l;
			for (auto& k : scene().tagKeys())
				l.append(bp::make_tuple(k, get(k)));
			return l;
		}
		long       len() { return long(scene().tags.size()); }
		bp::object iter() { return keys().attr("__iter__")(); }
		void       update(bp::dict d) {
                        bp::list it = d.items();
                        for (int i = 0; i < bp::len(it); i++)
                                set(bp::extract<std::string>(it[i][0]), bp::extract<std::string>(it[i][1]));
		}
	};

	// ---------------- O.hold(): the simulation kept between two steps for a with-block ----------------
	struct pyHold {
		std::shared_ptr<SceneAccess> access;
		void enter() {
			if (access) throw std::runtime_error("This O.hold() is already entered.");
			access = std::make_shared<SceneAccess>();
		}
		bool exit(bp::object, bp::object, bp::object) {
			access.reset();
			return false;
		}
	};

	// ---------------- Omega ----------------
	struct pyOmega {
		Omega& o() { return Omega::instance(); }
		long   iter() { return scene().iter; }
		double time() { return static_cast<double>(scene().time); }
		double dt() { return static_cast<double>(scene().dt); }
		void   setDt(double d) {
                        if (!(d > 0) || !std::isfinite(d)) throw ValueError("O.dt must be a positive finite number (got " + std::to_string(d) + ").");
                        scene().dt          = d;
                        scene().dtSetByUser = true;
		}
		SerPtr timeStepper() {
			const ClassInfo* ts = ClassRegistry::find("TimeStepper");
			if (!ts) return SerPtr();
			for (auto& e : scene().engines)
				if (e->classInfo().isA(*ts)) return e;
			return SerPtr();
		}
		bool dynDtAvailable() { return bool(timeStepper()); }
		bool dynDt() {
			SerPtr t = timeStepper();
			return t && std::get<bool>(t->getAttr("active"));
		}
		void setDynDt(bool v) {
			SerPtr t = timeStepper();
			if (!t) {
				if (v) throw std::runtime_error("O.dynDt=True needs a TimeStepper in O.engines (e.g. GlobalStiffnessTimeStepper).");
				return;
			}
			t->setAttr("active", AttrValue(v));
		}
		long   stopAtIter() { return scene().stopAtIter; }
		void   setStopAtIter(long i) { scene().stopAtIter = i; }
		double stopAtTime() { return static_cast<double>(scene().stopAtTime); }
		void   setStopAtTime(double t) { scene().stopAtTime = t; }
		bool   running() { return o().isRunning(); }
		double realtime() { return static_cast<double>(o().realTime()); }
		double speed() { return static_cast<double>(scene().speed); }
		bool   trackEnergy() { return scene().trackEnergy; }
		void   setTrackEnergy(bool e) { scene().trackEnergy = e; }
		bool   periodic() { return scene().isPeriodic; }
		void   setPeriodic(bool p) { scene().setPeriodic(p); }
		std::shared_ptr<Cell> cell() {
			if (!scene().isPeriodic || !scene().cell)
				throw std::runtime_error("O.cell: the scene is not periodic (set O.periodic=True first, which makes a default cell of 1x1x1).");
			return scene().cell;
		}
		int        subStep() { return scene().subStep; }
		bool       subStepping() { return scene().subStepping; }
		void       setSubStepping(bool s) { scene().subStepping = s; }
		int        numThreads() { return Omega::instance().numThreads; }
		bool       timingEnabled() { return Scene::timingEnabled; }
		void       setTimingEnabled(bool t) { Scene::timingEnabled = t; }
		long       forceSyncCount() { return scene().forces.syncCount; }
		void       setForceSyncCount(long c) { scene().forces.syncCount = c; }
		bp::object filename() { return o().sceneFile.empty() ? bp::object() : bp::object(o().sceneFile); }

		bp::list engines() {
			bp::list l;
			const auto& src = scene().nextEnginesSet ? scene().nextEngines : scene().engines;
			for (auto& e : src)
				l.append(e);
			return l;
		}
		void setEngines(bp::object lst) {
			if (!PySequence_Check(lst.ptr()) || PyUnicode_Check(lst.ptr())) throw TypeError("O.engines must be a list of Engines.");
			std::vector<std::shared_ptr<Engine>> es;
			for (int i = 0; i < bp::len(lst); i++) {
				bp::extract<std::shared_ptr<Engine>> e(lst[i]);
				if (!e.check() || !e()) throw TypeError("O.engines: item " + std::to_string(i) + " is not an Engine.");
				es.push_back(e());
			}
			if (o().isRunning() && o().inLoopThread()) {
				scene().nextEngines    = es;
				scene().nextEnginesSet = true;
			} else {
				scene().engines        = es;
				scene().nextEnginesSet = false;
				scene().nextEngines.clear();
			}
			updateLabels(es);
		}
		bp::list miscParams() {
			bp::list l;
			for (auto& m : scene().miscParams)
				l.append(toObject(m));
			return l;
		}
		void setMiscParams(bp::object lst) {
			SerPtrVec v;
			for (int i = 0; i < bp::len(lst); i++)
				v.push_back(fromPython(bp::object(lst[i]).ptr(), nullptr, "O.miscParams[" + std::to_string(i) + "]"));
			scene().miscParams = v;
		}
		std::shared_ptr<EnergyTracker> energy() { return scene().energy; }
		pyBodyContainer                bodies() { return {}; }
		pyInteractionContainer         interactions() { return {}; }
		pyForceContainer               forces() { return {}; }
		pyMaterialContainer            materials() { return {}; }
		pyTags                         tags() { return {}; }
		pyHold                         hold() { return {}; }
		long                           parks() { return o().parks; }

		void run(long n, bool wait) {
			o().run(n);
			if (wait) this->wait();
		}
		void pause() {
			GilRelease g;
			o().pause();
		}
		void step() {
			// (an access of this thread in progress, O.hold(), is no reason for the step to wait)
			int own = accessNesting.counted ? 1 : 0;
			GilRelease g;
			o().step(own);
		}
		// waits in slices so that Ctrl-C (KeyboardInterrupt) pauses the simulation and returns to the prompt
		void wait() {
			if (accessNesting.counted && o().isRunning() && !o().inLoopThread())
				throw std::runtime_error("O.wait() inside O.hold() would never return: the simulation cannot take a step while it is held.");
			for (;;) {
				bool stopped;
				{
					GilRelease g;
					stopped = o().waitFor(0.1);
				}
				if (stopped) return;
				if (PyErr_CheckSignals() != 0) {
					{
						GilRelease g;
						o().pause();
					}
					bp::throw_error_already_set();
				}
			}
		}
		void reset() {
			pause();
			o().scenes.clear();
			o().scenes.push_back(o().newScene());
			o().currentScene = 0;
			o().sceneFile.clear();
			o().resetTime();
			updateLabels(scene().engines);
		}
		void resetThisScene() {
			pause();
			o().setScene(o().newScene());
			updateLabels(scene().engines);
		}
		void resetTime() { o().resetTime(); }
		// in-memory snapshots (a deep copy through the attributes; files come with the saving issue)
		static inline std::map<std::string, std::shared_ptr<Scene>> tmpScenes;
		std::shared_ptr<Scene> snapshot() {
			scene().storePermForces();
			auto c = std::dynamic_pointer_cast<Scene>(scene().clone());
			if (!c) throw std::runtime_error("Could not copy the scene.");
			return c;
		}
		void saveTmp(const std::string& mark, bool quiet) {
			(void)quiet;
			tmpScenes[mark] = snapshot();
		}
		void loadTmp(const std::string& mark, bool quiet) {
			(void)quiet;
			auto it = tmpScenes.find(mark);
			if (it == tmpScenes.end()) throw std::runtime_error("No memory-saved simulation named '" + mark + "' (O.lsTmp() lists them).");
			if (o().isRunning() && o().inLoopThread())
				throw std::runtime_error("O.loadTmp() cannot be called from inside the simulation loop (e.g. from a PyRunner): it would wait for the very step that calls it.");
			pause();
			auto c = std::dynamic_pointer_cast<Scene>(it->second->clone());
			o().setScene(c);
			updateLabels(c->engines);
		}
		void save(const std::string& file, bool quiet) {
			(void)quiet;
			if (file.empty()) throw IOError("O.save needs a file name.");
			std::shared_ptr<Scene> s;
			{
				scene().storePermForces();
				s = Omega::instance().scene();
				GilRelease g;
				serialization::save(s, file);
			}
			o().sceneFile = file;
		}
		void load(const std::string& file, bool quiet) {
			(void)quiet;
			if (o().isRunning() && o().inLoopThread()) throw std::runtime_error("O.load() cannot be called from inside the simulation loop.");
			SerPtr p;
			{
				GilRelease g;
				p = serialization::load(file);  // the current scene stays untouched if this fails
			}
			auto s = std::dynamic_pointer_cast<Scene>(p);
			if (!s) throw IOError(file + ": the file holds a " + p->getClassName() + ", not a Scene.");
			pause();
			o().setScene(s);
			o().sceneFile = file;
			updateLabels(s->engines);
		}
		void reload(bool quiet) {
			if (o().sceneFile.empty()) throw std::runtime_error("O.reload(): the scene was never saved or loaded (O.filename is None).");
			load(o().sceneFile, quiet);
		}
		std::string tmpToString(const std::string& mark) {
			auto it = tmpScenes.find(mark);
			if (it == tmpScenes.end()) throw std::runtime_error("No memory-saved simulation named '" + mark + "'.");
			return serialization::toXml(it->second);
		}
		void tmpToFile(const std::string& file, const std::string& mark) {
			auto it = tmpScenes.find(mark);
			if (it == tmpScenes.end()) throw std::runtime_error("No memory-saved simulation named '" + mark + "'.");
			serialization::save(it->second, file);
		}
		std::string sceneToString() { return serialization::toXml(snapshot()); }
		void        stringToScene(const std::string& str, const std::string& mark) {
                        (void)mark;
                        auto s = std::dynamic_pointer_cast<Scene>(serialization::fromXml(str, "string"));
                        if (!s) throw IOError("string: not a Scene.");
                        pause();
                        o().setScene(s);
                        updateLabels(s->engines);
		}
		bp::list lsTmp() {
			bp::list l;
			for (auto& kv : tmpScenes)
				l.append(kv.first);
			return l;
		}
		int  addScene() {
                        o().scenes.push_back(o().newScene());
                        return int(o().scenes.size()) - 1;
		}
		void switchToScene(int i) {
			if (i < 0 || size_t(i) >= o().scenes.size()) throw IndexError("Scene number out of range.");
			pause();
			o().currentScene = i;
		}
		void switchScene() {
			if (o().scenes.size() < 2) addScene();
			switchToScene(o().currentScene == 0 ? 1 : 0);
		}
		int  thisScene() { return o().currentScene; }
		void resetAllScenes() {
			pause();
			for (auto& s : o().scenes)
				s = o().newScene();
			updateLabels(scene().engines);
		}
		void runEngine(const std::shared_ptr<Engine>& e) {
			if (!e) throw TypeError("O.runEngine needs an Engine.");
			e->scene = &scene();
			if (!e->keepsKinematics()) SphereKinematics::bump();
			e->action();
		}
		bp::object labeledEngine(const std::string& label) {
			std::vector<SerPtr> labeled;
			for (auto& e : scene().engines)
				collectLabeled(e, labeled);
			for (auto& p : labeled)
				if (std::get<std::string>(p->getAttr("label")) == label) return toObject(p);
			throw KeyError("No engine labeled '" + label + "'.");
		}
		bp::list plugins() {
			bp::list l;
			for (auto* c : ClassRegistry::all())
				l.append(c->name);
			return l;
		}
		bp::list childClassesNonrecursive(const std::string& base) {
			const ClassInfo& b = ClassRegistry::get(base);
			bp::list         l;
			for (auto* c : ClassRegistry::all())
				if (c->base == &b) l.append(c->name);
			return l;
		}
		bool isChildClassOf(const std::string& child, const std::string& base) {
			return ClassRegistry::get(child).isA(ClassRegistry::get(base)) && child != base;
		}
		void exitNoBacktrace(int status) {
			Py_Exit(status);
		}
		void disableGdb() { }
	};

	// ---------------- extra methods of the core classes ----------------
	bool     bodyDynamic(const Body& b) { return b.isDynamic(); }
	// (setters that change a body without going through attr_set mark the scene's SphereKinematics stale themselves)
	void     bodySetDynamic(Body& b, bool d) { b.setDynamic(d), SphereKinematics::bump(); }
	bool     bodyBounded(const Body& b) { return b.isBounded(); }
	void     bodySetBounded(Body& b, bool d) { b.setBounded(d), SphereKinematics::bump(); }
	bool     bodyAspherical(const Body& b) { return b.isAspherical(); }
	void     bodySetAspherical(Body& b, bool d) { b.setAspherical(d), SphereKinematics::bump(); }
	int      bodyMask(const Body& b) { return b.groupMask; }
	void     bodySetMask(Body& b, int m) { b.groupMask = m; }
	std::shared_ptr<Material> bodyMat(const Body& b) { return b.material; }
	void     bodySetMat(Body& b, const std::shared_ptr<Material>& m) { b.material = m; }
	bool     bodyIsClump(const Body& b) { return b.isClump(); }
	bool     bodyIsClumpMember(const Body& b) { return b.isClumpMember(); }
	bool     bodyIsStandalone(const Body& b) { return b.isStandalone(); }
	// Clump.members: {id: (relPos, relOri)}
	bp::dict clumpMembers(const Clump& c) {
		bp::dict d;
		for (size_t k = 0; k < c.memberIds.size() && k < c.relPos.size() && 4 * k + 3 < c.relOri.size(); k++)
			d[c.memberIds[k]] = bp::make_tuple(c.relPos[k], c.memberOri(k));
		return d;
	}
	bp::list bodyIntrs(const Body& b) {
		bp::list l;
		if (b.id < 0) return l;
		for (auto& I : scene().interactions->withBody(b.id))
			if (I->isReal()) l.append(I);
		return l;
	}
	Vector3r   stateDispl(const State& s) { return s.pos - s.refPos; }
	Vector3r   stateRot(const State& s) {
                Quaternionr relRot = s.ori * s.refOri.conjugate();
                AngleAxisr  aa(relRot);
                return aa.axis() * aa.angle();
	}
	bp::tuple  stateSe3(const State& s) { return bp::make_tuple(s.pos, s.ori); }
	void       stateSetSe3(State& s, bp::object se3) {
                s.pos = bp::extract<Vector3r>(se3[0]);
                s.ori = bp::extract<Quaternionr>(se3[1]);
                SphereKinematics::bump();
	}
	void       facetSetVertices(Facet& f, const Vector3r& a, const Vector3r& b, const Vector3r& c) { f.setVertices(a, b, c), SphereKinematics::bump(), Shape::edits++; }
	bool       interactionIsReal(const Interaction& i) { return i.isReal(); }
	std::shared_ptr<State> materialNewAssocState(const Material& m) { return m.newAssocState(); }
	int        dispIndex(const Serializable& s) { return s.classInfo().classIndex; }
	bp::list   dispHierarchy(const Serializable& s, bool names) {
                bp::list l;
                for (const ClassInfo* c = &s.classInfo(); c; c = c->base) {
                        if (names) l.append(c->name);
                        else l.append(c->classIndex);
                        if (c == c->indexRoot) break;
                }
                return l;
	}
	// EnergyTracker as a mapping
	double   energyGet(const EnergyTracker& e, const std::string& k) { return static_cast<double>(e.get(k)); }
	void     energySet(EnergyTracker& e, const std::string& k, double v) {
                int id = e.findId(k);
                if (id < 0) e.add(k, v);
                else e.energies[id] = v;
	}
	bool     energyHas(const EnergyTracker& e, const std::string& k) { return e.findId(k) >= 0; }
	bp::list energyKeys(const EnergyTracker& e) {
		bp::list l;
		for (auto& n : e.names)
			l.append(n);
		return l;
	}
	bp::list energyItems(const EnergyTracker& e) {
		bp::list l;
		for (size_t i = 0; i < e.names.size(); i++)
			l.append(bp::make_tuple(e.names[i], static_cast<double>(e.energies[i])));
		return l;
	}
	double     energyTotal(const EnergyTracker& e) { return static_cast<double>(e.total()); }
	void       energyClear(EnergyTracker& e) { e.clear(); }
	long       energyLen(const EnergyTracker& e) { return long(e.names.size()); }
	bp::object energyIter(const EnergyTracker& e) { return energyKeys(e).attr("__iter__")(); }

	// Cell: velGrad's assignment deferred through nextVelGrad (Cell.velGrad), setBox's two forms, the methods
	Matrix3r cellVelGrad(const Cell& c) { return c.velGrad; }
	void     cellSetVelGrad(Cell& c, const Matrix3r& m) {
                if (!m.allFinite()) throw ValueError("Cell.velGrad must be finite.");
                c.setVelGrad(m);
	}
	void cellSetBox(Cell& c, bp::object a, bp::object b, bp::object d) {
		Vector3r s;
		if (b.is_none() && d.is_none()) {
			bp::extract<Vector3r> v(a);
			if (!v.check()) throw TypeError("Cell.setBox takes a Vector3 or three numbers.");
			s = v();
		} else {
			bp::extract<double> x(a), y(b), z(d);
			if (!x.check() || !y.check() || !z.check()) throw TypeError("Cell.setBox takes a Vector3 or three numbers.");
			s = Vector3r(x(), y(), z());
		}
		for (int i = 0; i < 3; i++)
			if (!(s[i] > 0) || !math::isfinite(s[i]))
				throw ValueError("Cell.setBox: the sizes must be positive and finite (got " + std::to_string(static_cast<double>(s[i])) + " along axis " +
				                 std::to_string(i) + ").");
		c.setBox(s);
	}
	Vector3r   cellShearPt(const Cell& c, const Vector3r& p) { return c.shearPt(p); }
	Vector3r   cellUnshearPt(const Cell& c, const Vector3r& p) { return c.unshearPt(p); }
	Vector3r   cellWrap(const Cell& c, const Vector3r& p) { return c.wrap(p); }
	Vector3r   cellWrapPt(const Cell& c, const Vector3r& p) { return c.wrapPt(p); }
	Matrix3r   cellDefGrad(const Cell& c) { return c.getDefGrad(); }
	Matrix3r   cellSmallStrain(const Cell& c) { return c.getSmallStrain(); }
	Matrix3r   cellRotation(const Cell& c) { return c.getRotation(); }
	Matrix3r   cellLeftStretch(const Cell& c) { return c.getLeftStretch(); }
	Matrix3r   cellRightStretch(const Cell& c) { return c.getRightStretch(); }
	Matrix3r   cellLCauchyGreen(const Cell& c) { return c.getLCauchyGreenDef(); }
	Matrix3r   cellRCauchyGreen(const Cell& c) { return c.getRCauchyGreenDef(); }
	Matrix3r   cellEulerianAlmansi(const Cell& c) { return c.getEulerianAlmansiStrain(); }
	Matrix3r   cellLagrangian(const Cell& c) { return c.getLagrangianStrain(); }
	Vector3r   cellSpin(const Cell& c) { return c.getSpin(); }
	bp::tuple  cellPolarDec(const Cell& c) {
                Matrix3r R, U;
                c.getPolarDecOfDefGrad(R, U);
                return bp::make_tuple(R, U);
	}

	void addCellMethods() {
		using bp::make_function;
		addProperty("Cell", "velGrad", make_function(YADE_ACCESS(&cellVelGrad)), make_function(YADE_ACCESS(&cellSetVelGrad)),
		            ClassRegistry::get("Cell").findAttr("velGrad")->doc.c_str());
		bp::object cls = pyClass("Cell");
		auto method = [&cls](const char* name, bp::object f, const char* doc) {
			addMethod("Cell", name, f);
			bp::setattr(bp::object(cls.attr(name)), "__doc__", bp::str(doc));
		};
		method("setBox", make_function(YADE_ACCESS(&cellSetBox), bp::default_call_policies(), (bp::arg("self"), bp::arg("size"), bp::arg("y") = bp::object(), bp::arg("z") = bp::object())),
		       "setBox((Vector3)size) or setBox((float)x, (float)y, (float)z): set :yref:`Cell` shape to be rectangular, with dimensions along axes specified by the argument(s). Shorthand for assigning diagonal matrix with the respective entries to :yref:`hSize<Cell.hSize>`.");
		method("shearPt", make_function(YADE_ACCESS(&cellShearPt)), "Apply shear (cell skew+rot) on the point");
		method("unshearPt", make_function(YADE_ACCESS(&cellUnshearPt)), "Apply inverse shear on the point (removes skew+rot of the cell)");
		method("wrap", make_function(YADE_ACCESS(&cellWrap)), "Transform an arbitrary point into a point in the reference cell");
		method("wrapPt", make_function(YADE_ACCESS(&cellWrapPt)), "Wrap point inside the reference cell, assuming the cell has no skew+rot.");
		method("getDefGrad", make_function(YADE_ACCESS(&cellDefGrad)), "Returns deformation gradient tensor $\\mathbf{F}$ of the cell deformation (http://en.wikipedia.org/wiki/Finite_strain_theory)");
		method("getSmallStrain", make_function(YADE_ACCESS(&cellSmallStrain)), "Returns small strain tensor $\\boldsymbol{\\varepsilon}=\\frac{1}{2}(\\mathbf{F}+\\mathbf{F}^T)-\\mathbf{I}$ of the cell (http://en.wikipedia.org/wiki/Finite_strain_theory)");
		method("getRotation", make_function(YADE_ACCESS(&cellRotation)), "Returns rotation of the cell (orthogonal matrix $\\mathbf{R}$ from polar decomposition $\\mathbf{F}=\\mathbf{RU}$ )");
		method("getLeftStretch", make_function(YADE_ACCESS(&cellLeftStretch)), "Returns left (spatial) stretch tensor of the cell (matrix $\\mathbf{U}$ from polar decomposition $\\mathbf{F}=\\mathbf{RU}$ )");
		method("getRightStretch", make_function(YADE_ACCESS(&cellRightStretch)), "Returns right (material) stretch tensor of the cell (matrix $\\mathbf{V}$ from polar decomposition $\\mathbf{F}=\\mathbf{RU}=\\mathbf{VR}\\ \\rightarrow\\ \\mathbf{V}=\\mathbf{FR}^T$ )");
		method("getLCauchyGreenDef", make_function(YADE_ACCESS(&cellLCauchyGreen)), "Returns left Cauchy-Green deformation tensor $\\mathbf{b}=\\mathbf{FF}^T$ of the cell (http://en.wikipedia.org/wiki/Finite_strain_theory)");
		method("getRCauchyGreenDef", make_function(YADE_ACCESS(&cellRCauchyGreen)), "Returns right Cauchy-Green deformation tensor $\\mathbf{C}=\\mathbf{F}^T\\mathbf{F}$ of the cell (http://en.wikipedia.org/wiki/Finite_strain_theory)");
		method("getEulerianAlmansiStrain", make_function(YADE_ACCESS(&cellEulerianAlmansi)), "Returns Eulerian-Almansi strain tensor $\\mathbf{e}=\\frac{1}{2}(\\mathbf{I}-\\mathbf{b}^{-1})=\\frac{1}{2}(\\mathbf{I}-(\\mathbf{FF}^T)^{-1})$ of the cell (http://en.wikipedia.org/wiki/Finite_strain_theory)");
		method("getLagrangianStrain", make_function(YADE_ACCESS(&cellLagrangian)), "Returns Lagrangian strain tensor $\\mathbf{E}=\\frac{1}{2}(\\mathbf{C}-\\mathbf{I})=\\frac{1}{2}(\\mathbf{F}^T\\mathbf{F}-\\mathbf{I})=\\frac{1}{2}(\\mathbf{U}^2-\\mathbf{I})$ of the cell (http://en.wikipedia.org/wiki/Finite_strain_theory)");
		method("getPolarDecOfDefGrad", make_function(YADE_ACCESS(&cellPolarDec)), "Returns orthogonal matrix $\\mathbf{R}$ and symmetric positive semi-definite matrix $\\mathbf{U}$ as polar decomposition of deformation gradient $\\mathbf{F}$ of the cell ( $\\mathbf{F}=\\mathbf{RU}$ )");
		method("getSpin", make_function(YADE_ACCESS(&cellSpin)), "Returns the spin defined by the skew symmetric part of :yref:`velGrad<Cell.velGrad>`");
	}

	void addCoreMethods() {
		using bp::make_function;
		addCellMethods();
		addProperty("Body", "dynamic", make_function(YADE_ACCESS(&bodyDynamic)), make_function(YADE_ACCESS(&bodySetDynamic)), "Whether this body will be moved by forces. (In c++, use ``Body::isDynamic``/``Body::setDynamic``) :ydefault:`true`");
		addProperty("Body", "bounded", make_function(YADE_ACCESS(&bodyBounded)), make_function(YADE_ACCESS(&bodySetBounded)), "Whether this body should have :yref:`Body.bound` created. Note that bodies without a :yref:`bound <Body.bound>` do not participate in collision detection. (In c++, use ``Body::isBounded``/``Body::setBounded``) :ydefault:`true`");
		addProperty("Body", "aspherical", make_function(YADE_ACCESS(&bodyAspherical)), make_function(YADE_ACCESS(&bodySetAspherical)), "Whether this body has different inertia along principal axes; :yref:`NewtonIntegrator` makes use of this flag to call rotation integration routine for aspherical bodies, which is more expensive. :ydefault:`false`");
		addProperty("Body", "mask", make_function(YADE_ACCESS(&bodyMask)), make_function(YADE_ACCESS(&bodySetMask)), "Shorthand for :yref:`Body::groupMask`");
		addProperty("Body", "mat", make_function(YADE_ACCESS(&bodyMat)), make_function(YADE_ACCESS(&bodySetMat)), "Shorthand for :yref:`Body::material`");
		addProperty("Body", "isClump", make_function(YADE_ACCESS(&bodyIsClump)), bp::object(), "True if this body is clump itself, false otherwise.");
		addProperty("Body", "isClumpMember", make_function(YADE_ACCESS(&bodyIsClumpMember)), bp::object(), "True if this body is clump member, false otherwise.");
		addProperty("Body", "isStandalone", make_function(YADE_ACCESS(&bodyIsStandalone)), bp::object(), "True if this body is neither clump, nor clump member; false otherwise.");
		addMethod("Body", "intrs", make_function(YADE_ACCESS(&bodyIntrs)));
		addProperty("Clump", "members", make_function(YADE_ACCESS(&clumpMembers)), bp::object(), "Return clump members as {'id1':(relPos,relOri),...}");
		addMethod("State", "displ", make_function(YADE_ACCESS(&stateDispl)));
		addMethod("State", "rot", make_function(YADE_ACCESS(&stateRot)));
		addProperty("State", "se3", make_function(YADE_ACCESS(&stateSe3)), make_function(YADE_ACCESS(&stateSetSe3)), "Position and orientation as one object.");
		addMethod("Facet", "setVertices", make_function(YADE_ACCESS(&facetSetVertices)));
		addProperty("Interaction", "isReal", make_function(YADE_ACCESS(&interactionIsReal)), bp::object(), "True if this interaction has both geom and phys; False otherwise.");
		addMethod("Material", "newAssocState", make_function(YADE_ACCESS(&materialNewAssocState)));
		for (const char* c : { "Shape", "State", "Material", "Bound", "IGeom", "IPhys" }) {
			addProperty(c, "dispIndex", make_function(YADE_ACCESS(&dispIndex)), bp::object(), "Return class index of this instance.");
			addMethod(c, "dispHierarchy", make_function(YADE_ACCESS(&dispHierarchy), bp::default_call_policies(), (bp::arg("self"), bp::arg("names") = true)));
		}
		addMethod("EnergyTracker", "__getitem__", make_function(YADE_ACCESS(&energyGet)));
		addMethod("EnergyTracker", "__setitem__", make_function(YADE_ACCESS(&energySet)));
		addMethod("EnergyTracker", "__contains__", make_function(YADE_ACCESS(&energyHas)));
		addMethod("EnergyTracker", "has_key", make_function(YADE_ACCESS(&energyHas)));
		addMethod("EnergyTracker", "keys", make_function(YADE_ACCESS(&energyKeys)));
		addMethod("EnergyTracker", "items", make_function(YADE_ACCESS(&energyItems)));
		addMethod("EnergyTracker", "total", make_function(YADE_ACCESS(&energyTotal)));
		addMethod("EnergyTracker", "clear", make_function(YADE_ACCESS(&energyClear)));
		addMethod("EnergyTracker", "__len__", make_function(YADE_ACCESS(&energyLen)));
		addMethod("EnergyTracker", "__iter__", make_function(YADE_ACCESS(&energyIter)));
	}

	template <class E> void registerTranslator() {
		bp::register_exception_translator<E>([](const E& e) {
			try {
				throw e;
			} catch (...) {
				setPythonErrorFromCpp();
			}
		});
	}

	void setNumThreads(int n) {
		if (n < 1) throw ValueError("The number of threads must be at least 1.");
		Omega::instance().setNumThreads(n);
	}
	std::string realType() { return realTypeName(); }
	// the versions of the libraries this build was compiled against (and, where the library tells, runs with)
	bp::dict compiledVersions() {
		bp::dict d;
		d["eigen"]    = std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." + std::to_string(EIGEN_MINOR_VERSION);
		d["boost"]    = std::to_string(BOOST_VERSION / 100000) + "." + std::to_string(BOOST_VERSION / 100 % 1000) + "." + std::to_string(BOOST_VERSION % 100);
		d["sqlite"]   = std::string(SQLITE_VERSION);
		d["sqliteRuntime"] = std::string(sqlite3_libversion());
		d["python"]   = std::string(PY_VERSION);
		d["compiler"] = std::string("gcc ") + __VERSION__;
		d["openmp"]   = std::to_string(_OPENMP);
		d["real"]     = realTypeName();
		d["digits10"] = int(std::numeric_limits<Real>::digits10);
		return d;
	}
	// for tests of the container before there are functors to make contacts: adds an interaction directly
	std::shared_ptr<Interaction> insertInteraction(long id1, long id2, const std::shared_ptr<IGeom>& g, const std::shared_ptr<IPhys>& p) {
		if (!scene().bodies->exists(Body::id_t(id1)) || !scene().bodies->exists(Body::id_t(id2))) throw IndexError("Body id out of range.");
		auto I  = std::make_shared<Interaction>(Body::id_t(id1), Body::id_t(id2));
		I->geom = g;
		I->phys = p;
		if (I->isReal()) I->iterMadeReal = scene().iter;
		if (!scene().interactions->insert(I)) throw ValueError("Interaction #" + std::to_string(id1) + "+#" + std::to_string(id2) + " exists already.");
		return I;
	}
}  // namespace

void exposePkg();
std::vector<std::shared_ptr<Engine>> defaultEngines();
void exposeOmega() {
	using namespace boost::python;
	registerTranslator<TypeError>();
	registerTranslator<KeyError>();
	registerTranslator<AttributeError>();
	registerTranslator<IndexError>();
	registerTranslator<ValueError>();
	registerTranslator<IOError>();

	SerConverters<Serializable>::reg();
	SerConverters<Body>::reg();
	SerConverters<State>::reg();
	SerConverters<Shape>::reg();
	SerConverters<Material>::reg();
	SerConverters<Bound>::reg();
	SerConverters<Interaction>::reg();
	SerConverters<IGeom>::reg();
	SerConverters<IPhys>::reg();
	SerConverters<Engine>::reg();
	SerConverters<Functor>::reg();
	SerConverters<Facet>::reg();
	SerConverters<Clump>::reg();
	SerConverters<EnergyTracker>::reg();
	SerConverters<Cell>::reg();

	exposeSerializables(scope());
	addCoreMethods();
	exposePkg();
	// new scenes get the default engines, the first one too; their labels are globals
	Omega::instance().setUpNewScene = [](Scene& s) { s.engines = defaultEngines(); };
	if (Omega::instance().scene()->engines.empty()) Omega::instance().scene()->engines = defaultEngines();
	updateLabels(Omega::instance().scene()->engines);

	class_<pyBodyContainer>("BodyContainer", "Access to the bodies of the simulation: ``O.bodies[id]``, ``len(O.bodies)``, iteration.", no_init)
	        .def("__getitem__", YADE_ACCESS(&pyBodyContainer::get))
	        .def("__len__", YADE_ACCESS(&pyBodyContainer::len))
	        .def("__iter__", YADE_ACCESS(&pyBodyContainer::iter))
	        .def("append", YADE_ACCESS(&pyBodyContainer::append), (arg("self"), arg("b")), "Append one Body instance (returns its id) or a list of them (returns the list of ids).")
	        .def("erase", YADE_ACCESS(&pyBodyContainer::erase), (arg("self"), arg("id"), arg("eraseClumpMembers") = false), "Erase body with the given id; all interaction will be deleted by InteractionLoop in the next step. If a clump is erased use *O.bodies.erase(clumpId,True)* to erase the clump AND its members.")
	        .def("appendClumped", YADE_ACCESS(&pyBodyContainer::appendClumped), (arg("self"), arg("b"), arg("discretization") = 0), "Append given list of bodies as a clump (rigid aggregate); returns a tuple of (``clumpId``, [``memberId1,memberId2,...``]). Clump masses and inertia are computed automatically depending upon *discretization* (for details see :yref:`clump()<BodyContainer.clump>`).")
	        .def("clump", YADE_ACCESS(&pyBodyContainer::clump), (arg("self"), arg("ids"), arg("discretization") = 0), "Clump given bodies together (creating a rigid aggregate); returns ``clumpId``. A precise definition of clump masses and inertia when clump members overlap requires *discretization*>0 and is achieved in this case by integration/summation over mass points using a regular grid of cells (grid cells length is defined as $L_{min}$/*discretization*, where $L_{min}$ is the minimum length of an Axis-Aligned Bounding Box. If *discretization*<=0 sum of inertias from members is simply used, which is faster but accurate only for non-overlapping members).")
	        .def("addToClump", YADE_ACCESS(&pyBodyContainer::addToClump), (arg("self"), arg("b"), arg("c"), arg("discretization") = 0), "Add body b (or a list of bodies) to an existing clump c. c must be clump and b may not be a clump member of c. Clump masses and inertia are adapted automatically (for details see :yref:`clump()<BodyContainer.clump>`).\n\n.. note:: If b is a clump itself, then all members will be added to c and b will be deleted. If b is a clump member of clump d, then all members from d will be added to c and d will be deleted. If you need to add just clump member b, :yref:`release<BodyContainer.releaseFromClump>` this member from d first.")
	        .def("releaseFromClump", YADE_ACCESS(&pyBodyContainer::releaseFromClump), (arg("self"), arg("b"), arg("c"), arg("discretization") = 0), "Release body b from clump c. b must be a clump member of c. Clump masses and inertia are adapted automatically (for details see :yref:`clump()<BodyContainer.clump>`).\n\n.. note:: If c contains only 2 members b will not be released and a warning will appear. In this case clump c should be :yref:`erased<BodyContainer.erase>`.")
	        .def("replaceByClumps", YADE_ACCESS(&pyBodyContainer::replaceByClumps), (arg("self"), arg("ctList"), arg("amounts"), arg("discretization") = 0), "Replace spheres by clumps using a list of clump templates and a list of amounts; returns a list of tuples: ``[(clumpId1,[memberId1,memberId2,...]),(clumpId2,[memberId1,memberId2,...]),...]``. A new clump will have the same volume as the sphere, that was replaced. Clump masses and inertia are adapted automatically (for details see :yref:`clump()<BodyContainer.clump>`).\n\n\t *O.bodies.replaceByClumps( [utils.clumpTemplate([1,1],[.5,.5])] , [.9] ) #will replace 90 % of all standalone spheres by 'dyads'*")
	        .def("getRoundness", YADE_ACCESS(&pyBodyContainer::getRoundness), (arg("self"), arg("excludeList") = bp::list()), "Returns roundness coefficient RC = R2/R1. R1 is the equivalent sphere radius of a clump. R2 is the minimum radius of a sphere, that imbeds the clump. If just spheres are present RC = 1. If clumps are present 0 < RC < 1. Bodies can be excluded from the calculation by giving a list of ids: *O.bodies.getRoundness([ids])*.")
	        .def("updateClumpProperties", YADE_ACCESS(&pyBodyContainer::updateClumpProperties), (arg("self"), arg("excludeList") = bp::list(), arg("discretization") = 5), "Manually force Yade to update clump properties mass, volume and inertia (for details of 'discretization' value see :yref:`clump()<BodyContainer.clump>`). Can be used, when clumps are modified or erased during a simulation. Clumps can be excluded from the calculation by giving a list of ids: *O.bodies.updateProperties([ids])*.")
	        .def("_growClump", YADE_ACCESS(&pyBodyContainer::growClump), (arg("self"), arg("c"), arg("multiplier"), arg("updateMass") = true), "(utils.growParticles' helper) Scale the clump c and its members by multiplier about its centroid.")
	        .def("deleteClumpMember", YADE_ACCESS(&pyBodyContainer::deleteClumpMember), (arg("self"), arg("clumpBody"), arg("memberBody")), "Erase clump member.")
	        .def("deleteClumpBody", YADE_ACCESS(&pyBodyContainer::deleteClumpBody), (arg("self"), arg("clumpBody")), "Erase clump member.")
	        .def("clear", YADE_ACCESS(&pyBodyContainer::clear), "Remove all bodies (interactions not checked)")
	        .def("replace", YADE_ACCESS(&pyBodyContainer::replace), (arg("self"), arg("b")), "Replace all bodies by the given list.")
	        .def("insertAtId", YADE_ACCESS(&pyBodyContainer::insertAtId), (arg("self"), arg("b"), arg("insertatid")), "Insert a body at the given id (which must be free).");
	class_<pyInteractionContainer>("InteractionContainer", "Access to interactions of simulation, by using ``O.interactions[id1,id2]`` or iteration (which skips non-real interactions).", no_init)
	        .def("__getitem__", YADE_ACCESS(&pyInteractionContainer::get))
	        .def("__len__", YADE_ACCESS(&pyInteractionContainer::len))
	        .def("__iter__", YADE_ACCESS(&pyInteractionContainer::iter))
	        .def("countReal", YADE_ACCESS(&pyInteractionContainer::countReal), "Return number of interactions that are \"real\", i.e. they have phys and geom.")
	        .def("nth", YADE_ACCESS(&pyInteractionContainer::nth), (arg("self"), arg("n")), "Return n-th interaction from the container (usable for picking random interaction).")
	        .def("withBody", YADE_ACCESS(&pyInteractionContainer::withBodyReal), (arg("self"), arg("id")), "Return list of real interactions of given body.")
	        .def("withBodyAll", YADE_ACCESS(&pyInteractionContainer::withBodyAll), (arg("self"), arg("id")), "Return list of all (real as well as non-real) interactions of given body.")
	        .def("all", YADE_ACCESS(&pyInteractionContainer::all), (arg("self"), arg("onlyReal") = false), "Return list of all interactions. Virtual interaction are filtered out if onlyReal=True.")
	        .def("has", YADE_ACCESS(&pyInteractionContainer::has), (arg("self"), arg("id1"), arg("id2"), arg("onlyReal") = false), "Tell if a pair of ids id1, id2 corresponds to an existing interaction (real or not depending on onlyReal)")
	        .def("erase", YADE_ACCESS(&pyInteractionContainer::erase), (arg("self"), arg("id1"), arg("id2")), "Erase one interaction, given by id1, id2 (internally, ``requestErase`` is called -- the interaction might still exist as potential, if the :yref:`Collider` decides so).")
	        .def("eraseNonReal", YADE_ACCESS(&pyInteractionContainer::eraseNonReal), "Erase all interactions that are not :yref:`real <InteractionContainer.countReal>`.")
	        .def("clear", YADE_ACCESS(&pyInteractionContainer::clear), "Remove all interactions, and invalidate persistent collider data (if the collider supports it).")
	        .add_property("serializeSorted", YADE_ACCESS(&pyInteractionContainer::getSerializeSorted), YADE_ACCESS(&pyInteractionContainer::setSerializeSorted));
	class_<pyForceContainer>("ForceContainer", "Access to the forces and torques acting on bodies.", no_init)
	        .def("f", YADE_ACCESS(&pyForceContainer::f), (arg("self"), arg("id"), arg("sync") = false), "Resultant force on body, excluding gravity. For clumps in openMP, synchronize the force container with sync=True, else the value will be wrong.")
	        .def("t", YADE_ACCESS(&pyForceContainer::t), (arg("self"), arg("id"), arg("sync") = false), "Torque applied on body. For clumps in openMP, synchronize the force container with sync=True, else the value will be wrong.")
	        .def("m", YADE_ACCESS(&pyForceContainer::t), (arg("self"), arg("id"), arg("sync") = false), "Deprecated alias for t (torque).")
	        .def("addF", YADE_ACCESS(&pyForceContainer::addF), (arg("self"), arg("id"), arg("f"), arg("permanent") = false), "Apply force on body (accumulates). The force applies for one iteration, then it is reset by ForceResetter. \n # permanent parameter is deprecated, instead of addF(...,permanent=True) use setPermF(...).")
	        .def("addT", YADE_ACCESS(&pyForceContainer::addT), (arg("self"), arg("id"), arg("t"), arg("permanent") = false), "Apply torque on body (accumulates). The torque applies for one iteration, then it is reset by ForceResetter. \n # permanent parameter is deprecated, instead of addT(...,permanent=True) use setPermT(...).")
	        .def("setPermF", YADE_ACCESS(&pyForceContainer::setPermF), (arg("self"), arg("id"), arg("f")), "Set force on body (replaces value). The force applies until it is overwritten by another setPermF or reset.")
	        .def("setPermT", YADE_ACCESS(&pyForceContainer::setPermT), (arg("self"), arg("id"), arg("t")), "Set torque on body (replaces value). The torque applies until it is overwritten by another setPermT or reset.")
	        .def("permF", YADE_ACCESS(&pyForceContainer::permF), (arg("self"), arg("id")), "Permanent force on body.")
	        .def("permT", YADE_ACCESS(&pyForceContainer::permT), (arg("self"), arg("id")), "Permanent torque on body.")
	        .def("getPermForceUsed", YADE_ACCESS(&pyForceContainer::getPermForceUsed), "Check wether permanent forces are present.")
	        .def("reset", YADE_ACCESS(&pyForceContainer::reset), (arg("self"), arg("resetAll") = true), "Reset the force container, including user defined permanent forces/torques. resetAll=False will keep permanent forces/torques unchanged.")
	        .add_property("syncCount", YADE_ACCESS(&pyForceContainer::syncCount), "Number of synchronizations  of ForceContainer (cummulative); if significantly higher than number of steps, there might be unnecessary syncs hurting performance.");
	class_<pyMaterialContainer>("MaterialContainer", "Container for :yref:`Materials<Material>`. A material can be accessed using \n\n #. numerical index in range(0,len(cont)), like cont[2]; \n #. textual label that was given to the material, like cont['steel']. This etails traversing all materials and should not be used frequently.", no_init)
	        .def("append", YADE_ACCESS(&pyMaterialContainer::append), (arg("self"), arg("m")), "Add new shared :yref:`Material`; changes its id and return it, or a list of ids for a list of materials.")
	        .def("index", YADE_ACCESS(&pyMaterialContainer::index), (arg("self"), arg("label")), "Return id of material, given its label.")
	        .def("__getitem__", YADE_ACCESS(&pyMaterialContainer::get))
	        .def("__len__", YADE_ACCESS(&pyMaterialContainer::len))
	        .def("__iter__", YADE_ACCESS(&pyMaterialContainer::iter));
	class_<pyTags>("TagsWrapper", "Container emulating dictionary semantics for some simulation tags (string=string). Keys must not contain '='.", no_init)
	        .def("__getitem__", YADE_ACCESS(&pyTags::get))
	        .def("__setitem__", YADE_ACCESS(&pyTags::set))
	        .def("__delitem__", YADE_ACCESS(&pyTags::del))
	        .def("__contains__", YADE_ACCESS(&pyTags::has))
	        .def("has_key", YADE_ACCESS(&pyTags::has))
	        .def("keys", YADE_ACCESS(&pyTags::keys))
	        .def("values", YADE_ACCESS(&pyTags::values))
	        .def("items", YADE_ACCESS(&pyTags::items))
	        .def("__len__", YADE_ACCESS(&pyTags::len))
	        .def("__iter__", YADE_ACCESS(&pyTags::iter))
	        .def("update", YADE_ACCESS(&pyTags::update));
	class_<pyHold>("SceneHold", "Context manager returned by :yref:`O.hold()<Omega.hold>`.", no_init)
	        .def("__enter__", &pyHold::enter)
	        .def("__exit__", &pyHold::exit);
	class_<pyOmega>("Omega")
	        .add_property("iter", YADE_ACCESS(&pyOmega::iter), "Get current step number")
	        .add_property("time", YADE_ACCESS(&pyOmega::time), "Return virtual (model world) time of the simulation.")
	        .add_property("dt", YADE_ACCESS(&pyOmega::dt), YADE_ACCESS(&pyOmega::setDt), "Current timestep (Δt) value.")
	        .add_property("dynDt", YADE_ACCESS(&pyOmega::dynDt), YADE_ACCESS(&pyOmega::setDynDt), "Whether a :yref:`TimeStepper` is used for dynamic Δt control. See :yref:`dt<Omega.dt>` on how to enable/disable :yref:`TimeStepper`.")
	        .add_property("dynDtAvailable", YADE_ACCESS(&pyOmega::dynDtAvailable), "Whether a :yref:`TimeStepper` is amongst :yref:`O.engines<Omega.engines>`, activated or not.")
	        .add_property("stopAtIter", YADE_ACCESS(&pyOmega::stopAtIter), YADE_ACCESS(&pyOmega::setStopAtIter), "Get/set number of iteration after which the simulation will stop.")
	        .add_property("stopAtTime", YADE_ACCESS(&pyOmega::stopAtTime), YADE_ACCESS(&pyOmega::setStopAtTime), "Get/set time after which the simulation will stop.")
	        .add_property("running", &pyOmega::running, "Whether background thread is currently running a simulation.")
	        .add_property("realtime", &pyOmega::realtime, "Return clock (human world) time the simulation has been running.")
	        .add_property("speed", YADE_ACCESS(&pyOmega::speed), "Return current calculation speed [iter/sec].")
	        .add_property("trackEnergy", YADE_ACCESS(&pyOmega::trackEnergy), YADE_ACCESS(&pyOmega::setTrackEnergy), "When energy tracking is enabled or disabled in this simulation.")
	        .add_property("periodic", YADE_ACCESS(&pyOmega::periodic), YADE_ACCESS(&pyOmega::setPeriodic), "Get/set whether the scene is periodic or not (True/False).")
	        .add_property("cell", YADE_ACCESS(&pyOmega::cell), "Periodic cell of the current scene (a RuntimeError if the scene is aperiodic: set O.periodic=True first).")
	        .add_property("subStep", YADE_ACCESS(&pyOmega::subStep), "Get the current subStep number (only meaningful if O.subStepping==True); -1 when outside the loop, otherwise either 0 (O.subStepping==False) or number of engine to be run (O.subStepping==True)")
	        .add_property("subStepping", YADE_ACCESS(&pyOmega::subStepping), YADE_ACCESS(&pyOmega::setSubStepping), "Get/set whether subStepping is active.")
	        .add_property("numThreads", YADE_ACCESS(&pyOmega::numThreads), "Get maximum number of threads openMP can use.")
	        .add_property("timingEnabled", YADE_ACCESS(&pyOmega::timingEnabled), YADE_ACCESS(&pyOmega::setTimingEnabled), "Globally enable/disable timing services (see documentation of the :yref:`timing module<yade.timing>`).")
	        .add_property("forceSyncCount", YADE_ACCESS(&pyOmega::forceSyncCount), YADE_ACCESS(&pyOmega::setForceSyncCount), "Counts number of resets of the force container, for profiling.")
	        .add_property("filename", YADE_ACCESS(&pyOmega::filename), "Filename under which the current simulation was saved (None if never saved).")
	        .add_property("engines", YADE_ACCESS(&pyOmega::engines), YADE_ACCESS(&pyOmega::setEngines), "List of engines in the simulation (corresponds to Scene::engines in C++ code).")
	        .add_property("miscParams", YADE_ACCESS(&pyOmega::miscParams), YADE_ACCESS(&pyOmega::setMiscParams), "MiscParams in the simulation (Scene::mistParams), usually used to save serializables that don't fit anywhere else, like GL functors")
	        .add_property("energy", YADE_ACCESS(&pyOmega::energy), ":yref:`EnergyTracker` of the current simulation. (meaningful only with :yref:`O.trackEnergy<Omega.trackEnergy>`)")
	        .add_property("bodies", YADE_ACCESS(&pyOmega::bodies), "Bodies in the current simulation (container supporting index access by id and iteration)")
	        .add_property("interactions", YADE_ACCESS(&pyOmega::interactions), "Access to :yref:`interactions<Interaction>` of simulation, by using \n\n#. id's of both :yref:`Bodies<Body>` of the interactions, e.g. ``O.interactions[23,65]``\n#. iteraction over the whole container::\n\n\tfor i in O.interactions: print(i.id1,i.id2)\n\n.. note::\n\tIteration silently skips interactions that are not :yref:`real<Interaction.isReal>`.")
	        .add_property("forces", YADE_ACCESS(&pyOmega::forces), ":yref:`ForceContainer` (forces, torques, displacements) in the current simulation.")
	        .add_property("materials", YADE_ACCESS(&pyOmega::materials), "Shared materials; they can be accessed by id or by label")
	        .add_property("tags", YADE_ACCESS(&pyOmega::tags), "Tags (string=string dictionary) of the current simulation (container supporting string-index access/assignment)")
	        .add_property("thisScene", YADE_ACCESS(&pyOmega::thisScene), "Return current scene's id.")
	        .def("run", &pyOmega::run, (arg("self"), arg("nSteps") = -1, arg("wait") = false), "Run the simulation. *nSteps* how many steps to run, then stop (if positive); *wait* will cause not returning to python until simulation will have stopped.")
	        .def("hold", &pyOmega::hold, "Return a context manager that keeps the simulation between two steps while its with-block runs: ``with O.hold(): ...`` sees and changes the scene as one consistent state, also while the simulation runs in the background (each single access from Python waits for the end of the current step by itself; the block makes several of them one). The loop continues when the block ends; ``O.pause()`` inside it stops the loop without another step, ``O.wait()`` inside it raises.")
	        .add_property("_parks", &pyOmega::parks, "How many times the loop paused between two steps for accesses from Python (for tests).")
	        .def("pause", &pyOmega::pause, "Stop simulation execution. (May be called from within the loop, and it will stop after the current step).")
	        .def("step", &pyOmega::step, "Advance the simulation by one step. Returns after the step will have finished.")
	        .def("wait", &pyOmega::wait, "Don't return until the simulation will have been paused. (Returns immediately if not running).")
	        .def("reset", YADE_ACCESS(&pyOmega::reset), "Reset simulations completely (including another scene!).")
	        .def("resetThisScene", YADE_ACCESS(&pyOmega::resetThisScene), "Reset current scene.")
	        .def("resetCurrentScene", YADE_ACCESS(&pyOmega::resetThisScene), "Reset current scene.")
	        .def("resetAllScenes", YADE_ACCESS(&pyOmega::resetAllScenes), "Reset all scenes.")
	        .def("saveTmp", YADE_ACCESS(&pyOmega::saveTmp), (arg("self"), arg("mark") = "", arg("quiet") = false), "Save simulation to memory (disappears at shutdown), can be loaded later with loadTmp. *mark* optionally distinguishes different memory-saved simulations.")
	        .def("loadTmp", YADE_ACCESS(&pyOmega::loadTmp), (arg("self"), arg("mark") = "", arg("quiet") = false), "Load simulation previously stored in memory by saveTmp. *mark* optionally distinguishes multiple saved simulations")
	        .def("save", YADE_ACCESS(&pyOmega::save), (arg("self"), arg("file"), arg("quiet") = false), "Save current simulation to file (should be .xml or .xml.bz2 or .yade or .yade.gz). .xml files are bigger than .yade, but can be more or less easily (due to their size) opened and edited, e.g. with text editors. .bz2 and .gz correspond both to compressed versions. All saved files should be *loaded in the same version of Yade*, otherwise bad things may happen.")
	        .def("load", YADE_ACCESS(&pyOmega::load), (arg("self"), arg("file"), arg("quiet") = false), "Load simulation from file. The file should be :yref:`saved<Omega.save>` in the same version of Yade, otherwise compatibility is not guaranteed.")
	        .def("reload", YADE_ACCESS(&pyOmega::reload), (arg("self"), arg("quiet") = false), "Reload current simulation")
	        .def("tmpToString", YADE_ACCESS(&pyOmega::tmpToString), (arg("self"), arg("mark") = ""), "Return XML of :yref:`saveTmp<Omega.saveTmp>` 'd simulation as string.")
	        .def("tmpToFile", YADE_ACCESS(&pyOmega::tmpToFile), (arg("self"), arg("fileName"), arg("mark") = ""), "Save XML of :yref:`saveTmp<Omega.saveTmp>` 'd simulation into *fileName*.")
	        .def("sceneToString", YADE_ACCESS(&pyOmega::sceneToString), "Return the entire scene as a string. Equivalent to using O.save(...) except that the scene goes to a string instead of a file. (see also stringToScene())")
	        .def("stringToScene", YADE_ACCESS(&pyOmega::stringToScene), (arg("self"), arg("arg2"), arg("mark") = ""), "Load simulation from a string passed as argument (see also sceneToString).")
	        .def("lsTmp", YADE_ACCESS(&pyOmega::lsTmp), "Return list of all memory-saved simulations.")
	        .def("resetTime", YADE_ACCESS(&pyOmega::resetTime), "Reset simulation time: step number, virtual and real time. (Doesn't touch anything else, including timings).")
	        .def("addScene", YADE_ACCESS(&pyOmega::addScene), "Add new scene to Omega, returns its number")
	        .def("switchScene", YADE_ACCESS(&pyOmega::switchScene), "Switch to alternative simulation (while keeping the old one). Calling the function again switches back to the first one. Note that most variables from the first simulation will still refer to the first simulation even after the switch\n(e.g. b=O.bodies[4]; O.switchScene(); [b still refers to the body in the first simulation here])")
	        .def("switchWorld", YADE_ACCESS(&pyOmega::switchScene), "Alias of switchScene (the name the tutorial uses).")
	        .def("switchToScene", YADE_ACCESS(&pyOmega::switchToScene), (arg("self"), arg("i")), "Switch to defined scene. Default scene has number 0, other scenes have to be created by addScene method.")
	        .def("runEngine", YADE_ACCESS(&pyOmega::runEngine), (arg("self"), arg("e")), "Run given engine exactly once; simulation time, step number etc. will not be incremented (use only if you know what you do).")
	        .def("labeledEngine", YADE_ACCESS(&pyOmega::labeledEngine), (arg("self"), arg("label")), "Return instance of engine/functor with the given label. This function shouldn't be called by the user directly; every ehange in O.engines will assign respective global python variables according to labels.\n\nFor example:\n\n\t *O.engines=[InsertionSortCollider(label='collider')]*\n\n\t *collider.nBins=5 # collider has become a variable after assignment to O.engines automatically*")
	        .def("plugins", YADE_ACCESS(&pyOmega::plugins), "Return list of all plugins registered in the class factory.")
	        .def("childClassesNonrecursive", YADE_ACCESS(&pyOmega::childClassesNonrecursive), (arg("self"), arg("base")), "Return list of all classes deriving from given class, as registered in the class factory")
	        .def("isChildClassOf", YADE_ACCESS(&pyOmega::isChildClassOf), (arg("self"), arg("child"), arg("base")), "Tells whether the first class derives from the second one (both given as strings).")
	        .def("exitNoBacktrace", YADE_ACCESS(&pyOmega::exitNoBacktrace), (arg("self"), arg("status") = 0), "Disable SEGV handler and exit, optionally with given status number.")
	        .def("disableGdb", YADE_ACCESS(&pyOmega::disableGdb), "Revert SEGV and ABRT handlers to system defaults.");
	// (deliberately not an access: the tests check that reaching the scene outside one while running is refused)
	def("_unguardedBodyCount", +[]() { return long(scene().bodies->size()); });
	// the message of an exception that stopped the loop and that no O.wait() re-raised yet ('' if none, or running)
	def("_uncollectedLoopError", +[]() { return Omega::instance().isRunning() ? std::string() : Omega::instance().loopError; });
	// a new list of the default engines (the one source of it: new scenes, the namespace's defaultEngines, utils)
	def("_defaultEngines", +[]() {
		bp::list l;
		for (auto& e : defaultEngines())
			l.append(e);
		return l;
	});
	// the fused kernels' per-path counters: {"Ig2+Law2": (contacts served one at a time, four at a time)} since the
	// start (the tests' proof that a fast path ran: a fast path silently switched off cannot pass)
	def("_fusedKernels", +[]() {
		bp::dict d;
		for (const FusedKernel* r : FusedKernel::rows())
			d[r->name()] = bp::make_tuple(r->servedOne.load(), r->servedFour.load());
		return d;
	});
	// of those served one at a time, the contacts crossing the periodic cell: {"Ig2+Law2": count}
	def("_fusedKernelsShifted", +[]() {
		bp::dict d;
		for (const FusedKernel* r : FusedKernel::rows())
			d[r->name()] = r->servedShifted.load();
		return d;
	});
	// whether the AVX2 copies of the per-step loops run (and with them the four-at-a-time kernels)
	def("_avx2", +[]() { return useAvx2(); });
	def("_setNumThreads", &setNumThreads);
	def("_realType", &realType);
	def("_compiledVersions", &compiledVersions, "Versions of the libraries of this build: eigen, boost, sqlite (compiled) and sqliteRuntime, python, compiler, openmp (_OPENMP date), real (the precision's name), digits10.");
	def("_insertInteraction", YADE_ACCESS(&insertInteraction), (arg("id1"), arg("id2"), arg("geom") = std::shared_ptr<IGeom>(), arg("phys") = std::shared_ptr<IPhys>()));
}

}}  // namespace yade::py

BOOST_PYTHON_MODULE(_yade) {
	namespace bp = boost::python;
	bp::docstring_options docopt;
	docopt.enable_all();
	docopt.disable_cpp_signatures();
	{
		// math types live in their own module so that they print as yade.minieigenHP.Vector3 and import as yade.minieigenHP
		bp::object me(bp::handle<>(bp::borrowed(PyImport_AddModule("yade.minieigenHP"))));
		bp::scope  s(me);
		yade::exposeMinieigen();
	}
	{
		bp::object t(bp::handle<>(bp::borrowed(PyImport_AddModule("yade._minieigenTest"))));
		bp::scope  s(t);
		yade::exposeMinieigenTestHelpers();
	}
	{
		bp::object wr(bp::handle<>(bp::borrowed(PyImport_AddModule("yade.wrapper"))));
		bp::scope  s(wr);
		yade::py::exposeOmega();
	}
}
