// Unit tests of the core: reflection, containers, the step.
#include "core/Omega.hpp"
#include "pkg/common/Shapes.hpp"
#include "pkg/dem/Materials.hpp"

#include <gtest/gtest.h>
#include <map>
#include <random>
#include <set>

using namespace yade;

TEST(Reflection, AttributesComeFromTheDeclaration) {
	const ClassInfo& ci = ClassRegistry::get("Sphere");
	ASSERT_NE(ci.findAttr("radius"), nullptr);
	ASSERT_NE(ci.findAttr("color"), nullptr);  // inherited from Shape
	EXPECT_EQ(ci.findAttr("nonexistent"), nullptr);
	EXPECT_TRUE(ci.isA(ClassRegistry::get("Shape")));
	EXPECT_FALSE(ci.isA(ClassRegistry::get("Material")));
	auto s = std::dynamic_pointer_cast<Sphere>(ClassRegistry::create("Sphere"));
	ASSERT_TRUE(s);
	EXPECT_TRUE(std::isnan(static_cast<double>(s->radius)));
	EXPECT_EQ(s->color, Vector3r(1, 1, 1));
	s->setAttr("radius", AttrValue(Real(2)));
	EXPECT_EQ(s->radius, 2);
	EXPECT_THROW(s->setAttr("radius", AttrValue(std::string("x"))), TypeError);
	EXPECT_THROW(s->getAttr("bogus"), AttributeError);
}

TEST(Reflection, DefaultsOfMaterials) {
	FrictMat m;
	EXPECT_EQ(m.density, 1000);
	EXPECT_EQ(m.young, 1e9);
	EXPECT_EQ(m.poisson, .25);
	EXPECT_EQ(m.frictionAngle, .5);
	EXPECT_EQ(m.id, -1);
}

TEST(Reflection, AbstractClassesCannotBeCreated) { EXPECT_THROW(ClassRegistry::create("Shape"), TypeError); }

TEST(Reflection, DispatchIndicesPerFamily) {
	ClassRegistry::finalize();
	const ClassInfo& sph = ClassRegistry::get("Sphere");
	const ClassInfo& fac = ClassRegistry::get("Facet");
	EXPECT_GE(sph.classIndex, 0);
	EXPECT_NE(sph.classIndex, fac.classIndex);
	EXPECT_EQ(sph.indexRoot, &ClassRegistry::get("Shape"));
	EXPECT_EQ(ClassRegistry::get("Body").classIndex, -1);
}

TEST(Reflection, CloneKeepsSharingInside) {
	// two bodies sharing one material, which the scene's list holds too: in the copy they share one material again,
	// a new one (a copy does not point into the original, and does not split what was one object)
	auto s  = std::make_shared<Scene>();
	auto m  = std::make_shared<FrictMat>();
	m->young = 123;
	s->materials.push_back(m);
	for (int i = 0; i < 2; i++) {
		auto b      = std::make_shared<Body>();
		b->shape    = std::make_shared<Sphere>(3 + i);
		b->material = m;
		s->bodies->insert(b);
	}
	auto c = std::dynamic_pointer_cast<Scene>(s->clone());
	ASSERT_TRUE(c);
	ASSERT_EQ(c->bodies->size(), 2u);
	const auto& b0 = (*c->bodies)[0];
	const auto& b1 = (*c->bodies)[1];
	EXPECT_EQ(b0->material, b1->material);
	EXPECT_EQ(b0->material, c->materials[0]);
	EXPECT_NE(b0->material, m);
	EXPECT_EQ(std::static_pointer_cast<FrictMat>(b0->material)->young, 123);
	EXPECT_NE(b0->shape, (*s->bodies)[0]->shape);
	EXPECT_EQ(std::static_pointer_cast<Sphere>(b1->shape)->radius, 4);
}

TEST(State, BlockedDofsAsString) {
	EXPECT_EQ(State::dofFromString("xyzXYZ"), State::DOF_ALL);
	EXPECT_EQ(State::dofToString(State::DOF_X | State::DOF_RZ), "xZ");
	EXPECT_THROW(State::dofFromString("xq"), ValueError);
	State s;
	s.setAttr("blockedDOFs", AttrValue(std::string("zX")));
	EXPECT_EQ(s.blockedDOFs, unsigned(State::DOF_Z | State::DOF_RX));
	EXPECT_EQ(std::get<std::string>(s.getAttr("blockedDOFs")), "zX");
}

TEST(Facet, NormalAndAreaFromVertices) {
	Facet f;
	f.setVertices(Vector3r(0, 0, 0), Vector3r(1, 0, 0), Vector3r(0, 1, 0));
	EXPECT_NEAR(static_cast<double>(f.area), .5, 1e-15);
	EXPECT_NEAR(static_cast<double>((f.normal - Vector3r(0, 0, 1)).norm()), 0, 1e-15);
}

TEST(BodyContainer, InsertEraseAndErrors) {
	BodyContainer bc;
	auto          b1 = std::make_shared<Body>(), b2 = std::make_shared<Body>();
	EXPECT_EQ(bc.insert(b1), 0);
	EXPECT_EQ(bc.insert(b2), 1);
	EXPECT_THROW(bc.insert(b1), IndexError);
	EXPECT_EQ(bc.at(-1, true), b2);
	EXPECT_THROW(bc.at(2), IndexError);
	EXPECT_TRUE(bc.erase(0));
	EXPECT_FALSE(bc.exists(0));
	EXPECT_EQ(bc.size(), 2u);
	EXPECT_FALSE(bc.erase(0));
}

TEST(InteractionContainer, LookupInEitherOrderAndSwapErase) {
	InteractionContainer ic;
	for (int i = 0; i < 5; i++)
		ASSERT_TRUE(ic.insert(std::make_shared<Interaction>(i, i + 1)));
	EXPECT_FALSE(ic.insert(std::make_shared<Interaction>(1, 0)));
	EXPECT_TRUE(ic.find(1, 0));
	EXPECT_TRUE(ic.find(0, 1));
	EXPECT_FALSE(ic.find(0, 2));
	EXPECT_EQ(ic.withBody(1).size(), 2u);
	EXPECT_TRUE(ic.erase(1, 0));
	EXPECT_FALSE(ic.find(0, 1));
	EXPECT_EQ(ic.size(), 4u);
	// the moved last interaction is still found
	EXPECT_TRUE(ic.find(4, 5));
	EXPECT_EQ(ic.find(4, 5)->linIx, 0);
	EXPECT_THROW(ic.insert(std::make_shared<Interaction>(3, 3)), ValueError);
}

// orderBy: the entries sorted by the smaller key of their bodies (stable, keyless last), the lookups and the
// loop's copies (hot) moved with them; left alone while few are out of order, unless forced
TEST(InteractionContainer, OrderByKeepsLookupsAndHotEntries) {
	InteractionContainer ic;
	std::mt19937         rng(7);
	const int            nb = 400;
	std::vector<int>     key(nb);
	for (int i = 0; i < nb; i++)
		key[i] = int(rng() % 50);
	key[3] = InteractionContainer::noKey;  // (a wall, say)
	key[4] = InteractionContainer::noKey;
	std::set<std::pair<int, int>> made;
	while (made.size() < 3000) {
		int a = int(rng() % nb), b = int(rng() % nb);
		if (a == b) continue;
		if (made.insert({ std::min(a, b), std::max(a, b) }).second) ic.insert(std::make_shared<Interaction>(a, b));
	}
	ic.insert(std::make_shared<Interaction>(1000, 1001));  // (ids beyond the keys: last)
	// tag each hot entry with its interaction's creation rank, to check they travel together and ties keep their order
	std::map<std::pair<int, int>, int> rank;
	for (size_t i = 0; i < ic.size(); i++) {
		rank[{ ic.interaction[i]->id1, ic.interaction[i]->id2 }] = int(i);
		ic.hot[i].law = int(i);
	}
	const unsigned long layout = ic.layout;
	auto rankOf = [&](const Interaction& I) { return rank[std::make_pair(I.id1, I.id2)]; };
	auto keyOf = [&](const Interaction& I) {
		auto k = [&](int id) { return id < nb ? key[id] : InteractionContainer::noKey; };
		return std::min(k(I.id1), k(I.id2));
	};
	ASSERT_TRUE(ic.orderBy(key, 0));
	EXPECT_NE(ic.layout, layout);
	ASSERT_EQ(ic.size(), 3001u);
	for (size_t i = 0; i < ic.size(); i++) {
		const Interaction& I = *ic.interaction[i];
		EXPECT_EQ(I.linIx, int(i));
		EXPECT_EQ(ic.hot[i].id1, I.id1);
		EXPECT_EQ(ic.hot[i].id2, I.id2);
		EXPECT_EQ(ic.hot[i].law, rankOf(I));
		EXPECT_EQ(ic.find(I.id2, I.id1).get(), &I);
		if (i > 0) {
			const Interaction& P = *ic.interaction[i - 1];
			EXPECT_LE(keyOf(P), keyOf(I)) << i;
			if (keyOf(P) == keyOf(I)) EXPECT_LT(rankOf(P), rankOf(I)) << i;
		}
	}
	EXPECT_EQ(ic.interaction.back()->id1, 1000);
	// sorted now: nothing to do, unless forced; a few out of place are tolerated, many are not
	EXPECT_FALSE(ic.orderBy(key, 0));
	EXPECT_TRUE(ic.orderBy(key, 0, true));
	for (int k = 0; k < 20; k++)
		ic.insert(std::make_shared<Interaction>(5 + k, 200 + k));
	EXPECT_FALSE(ic.orderBy(key, 0));  // (20 of 3,021 entries: below 1/64)
	for (int k = 0; k < 60; k++)
		ic.insert(std::make_shared<Interaction>(30 + k, 300 + k));
	EXPECT_TRUE(ic.orderBy(key, 0));
	for (size_t i = 1; i < ic.size(); i++)
		EXPECT_LE(keyOf(*ic.interaction[i - 1]), keyOf(*ic.interaction[i])) << i;
	// the slack: keys lower by at most that much than one before them do not count as out of order
	std::vector<int> shifted(key);
	for (int i = 0; i < nb; i++)
		if (shifted[i] != InteractionContainer::noKey && rng() % 2) shifted[i] = std::max(0, shifted[i] - 2);
	EXPECT_FALSE(ic.orderBy(shifted, 2));
	EXPECT_TRUE(ic.orderBy(shifted, 0));
	// nothing keyed: nothing to order
	EXPECT_FALSE(ic.orderBy(std::vector<int>(), 0, true));
}

TEST(ForceContainer, OneStepAndPermanentForces) {
	ForceContainer f;
	f.addForce(3, Vector3r(1, 2, 3));
	f.addForce(3, Vector3r(1, 0, 0));
	EXPECT_EQ(f.getForce(3), Vector3r(2, 2, 3));
	f.setPermForce(3, Vector3r(0, 0, 1));
	EXPECT_EQ(f.totalForce(3), Vector3r(2, 2, 4));
	f.reset(false);
	EXPECT_EQ(f.totalForce(3), Vector3r(0, 0, 1));
	f.reset(true);
	EXPECT_EQ(f.totalForce(3), Vector3r::Zero());
	EXPECT_EQ(f.getForce(1000), Vector3r::Zero());
	EXPECT_THROW(f.addForce(-1, Vector3r::Zero()), IndexError);
}

namespace {
struct CountingEngine : public GlobalEngine {
	int  n = 0;
	void action() override { n++; }
};
}

TEST(Scene, StepRunsLiveEnginesAndAdvancesTime) {
	Scene s;
	auto  e1 = std::make_shared<CountingEngine>(), e2 = std::make_shared<CountingEngine>();
	e2->dead = true;
	s.engines = { e1, e2 };
	s.dt      = .5;
	s.moveToNextTimeStep();
	s.moveToNextTimeStep();
	EXPECT_EQ(e1->n, 2);
	EXPECT_EQ(e2->n, 0);
	EXPECT_EQ(s.iter, 2);
	EXPECT_EQ(s.time, 1.);
}

TEST(Scene, Tags) {
	Scene s;
	s.fillDefaultTags();
	bool found;
	std::string id = s.getTag("id", found);
	EXPECT_TRUE(found);
	EXPECT_NE(id.find('p'), std::string::npos);
	s.setTag("user", "x");
	EXPECT_EQ(s.getTag("user", found), "x");
	EXPECT_THROW(s.setTag("a=b", "c"), ValueError);
	EXPECT_THROW(s.delTag("nope"), KeyError);
}

TEST(Omega, RunStopsAtIter) {
	Omega& o = Omega::instance();
	auto   e = std::make_shared<CountingEngine>();
	o.scene()->engines = { e };
	long i0            = o.scene()->iter;
	o.run(50);
	o.wait();
	EXPECT_EQ(o.scene()->iter, i0 + 50);
	EXPECT_EQ(e->n, 50);
	EXPECT_FALSE(o.isRunning());
}
