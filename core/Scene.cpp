#include "core/Scene.hpp"

#include <chrono>
#include <ctime>
#include <cstdlib>
#include <omp.h>
#include <unistd.h>

namespace yade {

YADE_PLUGIN(EnergyTracker)
YADE_PLUGIN(Scene)

int EnergyTracker::findId(const std::string& name) const {
	for (size_t i = 0; i < names.size(); i++)
		if (names[i] == name) return int(i);
	return -1;
}
void EnergyTracker::add(const std::string& name, Real val, bool reset) {
	int id = findId(name);
	if (id < 0) {
		names.push_back(name);
		energies.push_back(0);
		resetStep.push_back(reset ? 1 : 0);
		id = int(names.size()) - 1;
	}
	energies[id] += val;
}
std::atomic<unsigned long> EnergyTracker::serials { 0 };
void EnergyTracker::beginDeferred(int threads) {
	if (int(partial.size()) < threads) partial.resize(threads);
	deferred = true;
}
void EnergyTracker::endDeferred() {
	deferred = false;
	for (auto& p : partial) {
		for (size_t id = 0; id < p.size() && id < energies.size(); id++)
			energies[id] += p[id];
		p.clear();
	}
}
void EnergyTracker::addThreadSafe(const char* name, Real val, bool reset, Slot& slot) {
	if (slot.serial != serial.v || size_t(slot.id) >= energies.size()) {
		int id;
#pragma omp critical(yadeEnergyNames)
		{
			id = findId(name);
			if (id < 0) {
				names.push_back(name);
				energies.push_back(0);
				resetStep.push_back(reset ? 1 : 0);
				id = int(names.size()) - 1;
			}
		}
		slot = { serial.v, id };
	}
	if (deferred) {
		auto& p = partial[omp_get_thread_num()];
		if (p.size() <= size_t(slot.id)) p.resize(slot.id + 1, Real(0));
		p[slot.id] += val;
		return;
	}
#if defined(YADE_REAL_DOUBLE) || !(defined(YADE_REAL_LONG_DOUBLE) || defined(YADE_REAL_FLOAT128))
#pragma omp atomic
	energies[slot.id] += val;
#else
#pragma omp critical(yadeEnergyAdd)
	energies[slot.id] += val;
#endif
}

Real EnergyTracker::get(const std::string& name) const {
	int id = findId(name);
	if (id < 0) throw KeyError("Unknown energy name '" + name + "'.");
	return energies[id];
}
Real EnergyTracker::total() const {
	Real t = 0;
	for (const Real& e : energies)
		t += e;
	return t;
}
void EnergyTracker::clear() {
	names.clear();
	energies.clear();
	resetStep.clear();
	serial.renew();
}
void EnergyTracker::resetResettables() {
	for (size_t i = 0; i < energies.size(); i++)
		if (resetStep[i]) energies[i] = 0;
}

void Scene::moveToNextTimeStep() {
	if (nextEnginesSet) {
		engines.swap(nextEngines);
		nextEngines.clear();
		nextEnginesSet = false;
	}
	auto runEngine = [this](const std::shared_ptr<Engine>& e) {
		e->scene = this;
		if (e->dead || !e->isActivated()) return;
		if (!e->keepsKinematics()) SphereKinematics::bump();
		if (timingEnabled) {
			auto t0 = std::chrono::steady_clock::now();
			e->action();
			e->execTime += std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
			e->execCount++;
		} else
			e->action();
	};
	if (!subStepping) {
		// the prologue: the periodic cell's integration, undone if an engine of the step throws (the step did not
		// happen: iter and time stay, and so does the cell)
		const std::shared_ptr<Cell> c = isPeriodic ? cell : nullptr;  // (alive even if a PyRunner drops it)
		Matrix3r    cellBefore[4];
		if (c) {
			cellBefore[0] = c->hSize, cellBefore[1] = c->trsf, cellBefore[2] = c->prevHSize, cellBefore[3] = c->shiftVelGrad;
			c->integrateAndUpdate(dt);
		}
		subStep = 0;
		try {
			// by index: a PyRunner may assign O.engines, which then lands in nextEngines, not here
			for (size_t i = 0; i < engines.size(); i++) {
				subStep = int(i);
				std::shared_ptr<Engine> e = engines[i];  // keep alive even if erased meanwhile
				runEngine(e);
			}
		} catch (...) {
			if (c) {
				c->hSize = cellBefore[0], c->trsf = cellBefore[1], c->prevHSize = cellBefore[2], c->shiftVelGrad = cellBefore[3];
				c->update();
			}
			throw;
		}
		subStep = -1;
		iter++;
		time += dt;
	} else {
		if (subStep < 0) {
			if (isPeriodic && cell) cell->integrateAndUpdate(dt);  // (the prologue)
			subStep = 0;
		} else if (size_t(subStep) < engines.size()) {
			std::shared_ptr<Engine> e = engines[subStep];
			runEngine(e);
			subStep++;
		} else {
			iter++;
			time += dt;
			subStep = -1;
		}
	}
}

void Scene::setPeriodic(bool p) {
	if (p == isPeriodic && (!p || cell)) return;
	if (p) cell = std::make_shared<Cell>();
	else cell.reset();
	isPeriodic = p;
	Interaction::edits++;  // (what the contact loop knew of the interactions: whether they cross the cell)
}

std::string Scene::getTag(const std::string& key, bool& found) const {
	for (const std::string& t : tags) {
		auto eq = t.find('=');
		if (t.compare(0, eq, key) == 0 && eq == key.size()) {
			found = true;
			return t.substr(eq + 1);
		}
	}
	found = false;
	return "";
}
void Scene::setTag(const std::string& key, const std::string& value) {
	if (key.find('=') != std::string::npos) throw ValueError("Tag key must not contain '=': " + key);
	for (std::string& t : tags) {
		auto eq = t.find('=');
		if (eq == key.size() && t.compare(0, eq, key) == 0) {
			t = key + "=" + value;
			return;
		}
	}
	tags.push_back(key + "=" + value);
}
void Scene::delTag(const std::string& key) {
	for (auto it = tags.begin(); it != tags.end(); ++it) {
		auto eq = it->find('=');
		if (eq == key.size() && it->compare(0, eq, key) == 0) {
			tags.erase(it);
			return;
		}
	}
	throw KeyError(key);
}
std::vector<std::string> Scene::tagKeys() const {
	std::vector<std::string> r;
	for (const std::string& t : tags)
		r.push_back(t.substr(0, t.find('=')));
	return r;
}

void Scene::fillDefaultTags() {
	std::time_t now = std::time(nullptr);
	char        buf[64];
	std::strftime(buf, sizeof(buf), "%Y%m%dT%H%M%S", std::localtime(&now));
	std::string isoTime(buf);
	const char* user = std::getenv("USER");
	if (!user) user = std::getenv("LOGNAME");
	char host[256] = "localhost";
	gethostname(host, sizeof(host) - 1);
	std::string u = user ? user : "unknown";
	setTag("author", u + "~(" + u + "@" + host + ")");
	setTag("user", u);
	setTag("isoTime", isoTime);
	std::string id = isoTime + "p" + std::to_string(getpid());
	setTag("id", id);
	setTag("d.id", id);
	setTag("id.d", id);
}

void Scene::storePermForces() {
	permForces  = forces.permForce;
	permTorques = forces.permTorque;
}
void Scene::postLoad(const std::string&) {
	forces.reset(true);
	for (size_t i = 0; i < permForces.size(); i++)
		forces.setPermForce(Body::id_t(i), permForces[i]);
	for (size_t i = 0; i < permTorques.size(); i++)
		forces.setPermTorque(Body::id_t(i), permTorques[i]);
	forces.permUsed = !permForces.empty();
}

}  // namespace yade
