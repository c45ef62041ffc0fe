#include "core/Containers.hpp"
#include "lib/base/Threads.hpp"

#include <algorithm>
#include <omp.h>

namespace yade {

YADE_PLUGIN(BodyContainer)
// InteractionContainer: with serializeSorted, the interactions are written (saved, copied by saveTmp) ordered by the
// ids of their bodies (id1, then id2) instead of in the table's order, so that files of the same state compare equal
YADE_PLUGIN_CUSTOM(InteractionContainer)
void InteractionContainer::yadeDescribe(ClassInfo& ci) {
	yadeDescribeAttrs(ci);
	for (AttrInfo& a : ci.attrs) {
		if (a.name != "interaction") continue;
		a.get = [plain = a.get](const Serializable& s) {
			AttrValue v = plain(s);
			if (!static_cast<const InteractionContainer&>(s).serializeSorted) return v;
			auto& all = std::get<SerPtrVec>(v);
			const auto ids = [](const SerPtr& p) {
				const Interaction& I = static_cast<const Interaction&>(*p);
				return std::make_pair(I.id1, I.id2);
			};
			std::stable_sort(all.begin(), all.end(), [&](const SerPtr& x, const SerPtr& y) { return ids(x) < ids(y); });
			return v;
		};
	}
}

const std::shared_ptr<Body>& BodyContainer::at(long id, bool allowNegative) const {
	if (allowNegative && id < 0) id += long(body.size());
	if (id < 0 || size_t(id) >= body.size()) throw IndexError("Body id out of range.");
	return body[id];
}

Body::id_t BodyContainer::insert(const std::shared_ptr<Body>& b, long iter, Real time) {
	if (!b) throw TypeError("Cannot append None as a body.");
	if (b->id >= 0)
		throw IndexError("Body already has id " + std::to_string(b->id) + " set; appending such body (for the second time) is not allowed.");
	b->id       = Body::id_t(body.size());
	b->iterBorn = iter;
	b->timeBorn = time;
	body.push_back(b);
	SphereKinematics::bump();  // (a new slot: the loop starts again anyway, the number of bodies changed)
	return b->id;
}

Body::id_t BodyContainer::insertAtId(const std::shared_ptr<Body>& b, Body::id_t id, long iter, Real time) {
	if (!b) throw TypeError("Cannot insert None as a body.");
	if (id < 0) throw IndexError("Body id out of range.");
	if (b->id >= 0)
		throw IndexError("Body already has id " + std::to_string(b->id) + " set; appending such body (for the second time) is not allowed.");
	if (size_t(id) < body.size() && body[id]) throw IndexError("Body id " + std::to_string(id) + " is already used.");
	if (size_t(id) >= body.size()) body.resize(id + 1);
	b->id       = id;
	b->iterBorn = iter;
	b->timeBorn = time;
	body[id]    = b;
	bodiesChanged();
	return id;
}

bool BodyContainer::erase(Body::id_t id) {
	if (!exists(id)) return false;
	body[id]->id = Body::ID_NONE;  // so that it can be appended again
	body[id].reset();
	bodiesChanged();
	// trailing empty slots are not kept
	while (!body.empty() && !body.back())
		body.pop_back();
	return true;
}

static inline std::pair<Body::id_t, Body::id_t> ordered(Body::id_t a, Body::id_t b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); }

void InteractionContainer::link(size_t ix) {
	const auto& I = interaction[ix];
	size_t      m = size_t(std::max(I->id1, I->id2));
	if (adj.size() <= m) adj.resize(m + 1);
	adj[I->id1][I->id2] = I.get();
	adj[I->id2][I->id1] = I.get();
	I->linIx            = int(ix);
}

bool InteractionContainer::insert(const std::shared_ptr<Interaction>& i) {
	if (i->id1 < 0 || i->id2 < 0) throw IndexError("Interaction ids must be non-negative.");
	if (i->id1 == i->id2) throw ValueError("An interaction needs two different bodies.");
	if (find(i->id1, i->id2)) return false;
	interaction.push_back(i);
	Hot h;
	h.id1 = i->id1, h.id2 = i->id2;
	hot.push_back(h);
	layout++;
	link(interaction.size() - 1);
	return true;
}

const std::shared_ptr<Interaction>& InteractionContainer::find(Body::id_t id1, Body::id_t id2) const {
	static const std::shared_ptr<Interaction> none;
	if (id1 < 0 || id2 < 0 || size_t(id1) >= adj.size()) return none;
	auto it = adj[id1].find(id2);
	return it == adj[id1].end() ? none : interaction[it->second->linIx];
}

Interaction* InteractionContainer::findRaw(Body::id_t id1, Body::id_t id2) const {
	if (id1 < 0 || id2 < 0 || size_t(id1) >= adj.size()) return nullptr;
	auto it = adj[id1].find(id2);
	return it == adj[id1].end() ? nullptr : it->second;
}

bool InteractionContainer::erase(Body::id_t id1, Body::id_t id2) {
	if (id1 < 0 || id2 < 0 || size_t(id1) >= adj.size()) return false;
	auto it = adj[id1].find(id2);
	if (it == adj[id1].end()) return false;
	size_t ix = size_t(it->second->linIx);
	adj[id1].erase(it);
	adj[id2].erase(id1);
	interaction[ix]->linIx = -1;
	layout++;
	if (ix + 1 != interaction.size()) {
		interaction[ix] = std::move(interaction.back());
		interaction.pop_back();
		hot[ix] = hot.back();
		hot.pop_back();
		interaction[ix]->linIx = int(ix);
	} else interaction.pop_back(), hot.pop_back();
	return true;
}

std::vector<std::shared_ptr<Interaction>> InteractionContainer::withBody(Body::id_t id) const {
	std::vector<std::shared_ptr<Interaction>> r;
	if (id < 0 || size_t(id) >= adj.size()) return r;
	for (auto& kv : adj[id])
		r.push_back(interaction[kv.second->linIx]);
	std::sort(r.begin(), r.end(), [id](const auto& a, const auto& b) {
		return (a->id1 == id ? a->id2 : a->id1) < (b->id1 == id ? b->id2 : b->id1);
	});
	return r;
}

void InteractionContainer::clear() {
	interaction.clear();
	hot.clear();
	layout++;
	collidersMustRun = true;
	adj.clear();
}

size_t InteractionContainer::countReal() const {
	size_t n = 0;
	for (const auto& i : interaction)
		if (i->isReal()) n++;
	return n;
}

void InteractionContainer::eraseNonReal() {
	eraseIf([](const Interaction& I) { return !I.isReal(); });
}

bool InteractionContainer::orderBy(const std::vector<int>& bodyKey, int slack, bool force) {
	const size_t n = interaction.size();
	if (n < 2) return false;
	orderKey.resize(n);
	auto keyOf = [&](Body::id_t id) { return size_t(id) < bodyKey.size() ? bodyKey[id] : noKey; };
	long misplaced = 0;
	int  top = std::numeric_limits<int>::min(), maxKey = -1;
	for (size_t i = 0; i < n; i++) {
		const int k = std::min(keyOf(hot[i].id1), keyOf(hot[i].id2));
		orderKey[i] = k;
		if (k != noKey) {
			if (long(k) + slack < long(top)) misplaced++;
			top = std::max(top, k), maxKey = std::max(maxKey, k);
		} else top = noKey;
	}
	if (!force && misplaced * 64 <= long(n)) return false;
	if (maxKey < 0) return false;  // (nothing has a key)
	// a counting sort (stable), noKey as the key after the largest
	const int K = maxKey + 1;
	orderCount.assign(size_t(K) + 2, 0);
	for (size_t i = 0; i < n; i++)
		orderCount[size_t(orderKey[i] == noKey ? K : orderKey[i]) + 1]++;
	for (int k = 0; k <= K; k++)
		orderCount[k + 1] += orderCount[k];
	orderPerm.resize(n);
	for (size_t i = 0; i < n; i++)
		orderPerm[orderCount[orderKey[i] == noKey ? K : orderKey[i]]++] = int(i);
	std::vector<std::shared_ptr<Interaction>> I2(n);
	std::vector<Hot>                          H2(n);
	for (size_t j = 0; j < n; j++) {
		if (j + 16 < n) __builtin_prefetch(interaction[orderPerm[j + 16]].get(), 1);
		const int i = orderPerm[j];
		I2[j]       = std::move(interaction[i]);
		H2[j]       = hot[i];
		I2[j]->linIx = int(j);
	}
	interaction.swap(I2);
	hot.swap(H2);
	layout++;
	return true;
}

void InteractionContainer::postLoad(const std::string&) {
	adj.clear();
	hot.assign(interaction.size(), Hot {});
	layout++;
	for (size_t i = 0; i < interaction.size(); i++) {
		hot[i].id1 = interaction[i]->id1, hot[i].id2 = interaction[i]->id2;
		link(i);
	}
}

ForceContainer::ForceContainer() {
	int n = omp_get_max_threads();
	force.resize(n);
	torque.resize(n);
}
void ForceContainer::resize(size_t n, int threads) {
	if (threads < omp_get_max_threads()) threads = omp_get_max_threads();
	if (int(force.size()) < threads) {
		sync();
		force.resize(threads, std::vector<Vector3r>(size_, Vector3r::Zero()));
		torque.resize(threads, std::vector<Vector3r>(size_, Vector3r::Zero()));
	}
	if (n <= size_) return;
	for (auto& f : force)
		f.resize(n, Vector3r::Zero());
	for (auto& t : torque)
		t.resize(n, Vector3r::Zero());
	size_ = n;
}
void ForceContainer::grow(Body::id_t id) {
	if (id < 0) throw IndexError("Body id out of range.");
	if (size_t(id) >= size_) {
		if (omp_in_parallel()) throw std::logic_error("ForceContainer must be resized before a parallel region.");
		resize(size_t(id) + 1);
	}
}
void ForceContainer::addForce(Body::id_t id, const Vector3r& f) {
	grow(id);
	int t = omp_get_thread_num();  // 0 outside parallel regions
	force[t][id] += f;
	if (t) synced.store(false, std::memory_order_relaxed);
}
void ForceContainer::addTorque(Body::id_t id, const Vector3r& tq) {
	grow(id);
	int t = omp_get_thread_num();  // 0 outside parallel regions
	torque[t][id] += tq;
	if (t) synced.store(false, std::memory_order_relaxed);
}
void ForceContainer::sync() {
	if (synced) return;
	const long n = long(size_);
	for (size_t t = 1; t < force.size(); t++) {
		if (force[t].size() < size_) continue;
		Vector3r *f0 = force[0].data(), *t0 = torque[0].data(), *ft = force[t].data(), *tt = torque[t].data();
#pragma omp parallel for schedule(static) if (n > 5000 && !omp_in_parallel())
		for (long i = 0; i < n; i++) {
			f0[i] += ft[i];
			t0[i] += tt[i];
			ft[i] = Vector3r::Zero();
			tt[i] = Vector3r::Zero();
		}
	}
	synced = true;
	syncCount++;
}
void ForceContainer::setPermForce(Body::id_t id, const Vector3r& f) {
	grow(id);
	if (permForce.size() <= size_t(id)) permForce.resize(id + 1, Vector3r::Zero()), permTorque.resize(id + 1, Vector3r::Zero());
	permForce[id] = f;
	permUsed      = true;
}
void ForceContainer::setPermTorque(Body::id_t id, const Vector3r& t) {
	grow(id);
	if (permTorque.size() <= size_t(id)) permForce.resize(id + 1, Vector3r::Zero()), permTorque.resize(id + 1, Vector3r::Zero());
	permTorque[id] = t;
	permUsed       = true;
}
void ForceContainer::reset(bool resetAll) {
	// thread buffers other than 0 are zero already after a sync
	// (split as sync() splits the bodies: each thread clears the lines it wrote last, instead of
	// one thread taking them all from the other cores' caches: 8x faster on two threads in the benchmark)
	const size_t nb = synced ? 1 : force.size();
	for (size_t t = 0; t < nb; t++) {
		auto&      f = force[t];
		auto&      tq = torque[t];
		const long n  = long(std::min(f.size(), tq.size()));
#pragma omp parallel if (n > 5000 && omp_get_max_threads() > 1 && !omp_in_parallel())
		{
			const auto [lo, hi] = threadPart(n);
			std::fill(f.begin() + lo, f.begin() + hi, Vector3r::Zero());
			std::fill(tq.begin() + lo, tq.begin() + hi, Vector3r::Zero());
		}
	}
	synced = true;
	if (resetAll) {
		permForce.clear();
		permTorque.clear();
		permUsed = false;
	}
}

}  // namespace yade
