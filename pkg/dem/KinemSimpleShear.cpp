#include "pkg/dem/KinemSimpleShear.hpp"
#include "core/Omega.hpp"
#include "core/Serialization.hpp"
#include "pkg/common/Shapes.hpp"
#include "pkg/dem/FrictPhys.hpp"

#include <iostream>
#include <sstream>

namespace yade {

YADE_PLUGIN(KinemSimpleShearBox)
YADE_PLUGIN(KinemCTDEngine)
YADE_PLUGIN(KinemCNDEngine)
YADE_PLUGIN(KinemCNLEngine)
YADE_PLUGIN(KinemCNSEngine)

namespace {
	// a box's half-size along a global axis
	Real halfSize(const Body& b, int axis) {
		if (auto* bx = dynamic_cast<const Box*>(b.shape.get())) return (b.state->ori.toRotationMatrix().cwiseAbs() * bx->extents)[axis];
		return 0;
	}
	// a box's own half thickness across its face (its local x extent: the lateral plates turn about z)
	Real localHalf(const Body& b, int axis) {
		if (auto* bx = dynamic_cast<const Box*>(b.shape.get())) return bx->extents[axis];
		return 0;
	}
	std::string num(Real v) {
		std::ostringstream o;
		o << static_cast<double>(v);
		return o.str();
	}
}

void KinemSimpleShearBox::checkBoxes() const {
	const int         ids[6]   = { id_boxleft, id_boxbas, id_boxright, id_topbox, id_boxback, id_boxfront };
	const char* const names[6] = { "id_boxleft", "id_boxbas", "id_boxright", "id_topbox", "id_boxback", "id_boxfront" };
	for (int i = 0; i < 6; i++) {
		if (!scene->bodies->exists(ids[i]))
			throw IndexError(getClassName() + "." + names[i] + "=" + std::to_string(ids[i]) + ": there is no such body; the engine moves the six boxes of the simple shear box (SimpleShear).");
		const Body& b = *(*scene->bodies)[ids[i]];
		if (!b.shape || dynamic_cast<const Sphere*>(b.shape.get()))
			throw ValueError(getClassName() + "." + names[i] + "=" + std::to_string(ids[i]) + ": body #" + std::to_string(ids[i]) + " is not a plate of the box (a Box is needed).");
		for (int j = 0; j < i; j++)
			if (ids[j] == ids[i]) throw ValueError(getClassName() + "." + names[i] + " and " + names[j] + " are both " + std::to_string(ids[i]) + ": the six plates must be distinct.");
	}
}

Real KinemSimpleShearBox::topInnerY() const { return box(id_topbox).state->pos[1] - halfSize(box(id_topbox), 1); }
Real KinemSimpleShearBox::bottomInnerY() const { return box(id_boxbas).state->pos[1] + halfSize(box(id_boxbas), 1); }
Real KinemSimpleShearBox::plateArea() const {
	const Real w = (box(id_boxfront).state->pos[2] - halfSize(box(id_boxfront), 2)) - (box(id_boxback).state->pos[2] + halfSize(box(id_boxback), 2));
	return (pivotRight[0] - pivotLeft[0]) * w;
}
Real KinemSimpleShearBox::topForce() const {
	scene->forces.sync();
	return scene->forces.getForce(id_topbox)[1];
}
Real KinemSimpleShearBox::topStiffness() const {
	Real k = 0;
	for (const auto& I : scene->interactions->withBody(id_topbox))
		if (I->isReal())
			if (auto* p = dynamic_cast<const NormPhys*>(I->phys.get())) k += p->kn;
	return k;
}

void KinemSimpleShearBox::init() {
	for (int id : { id_boxleft, id_boxbas, id_boxright, id_topbox, id_boxback, id_boxfront })
		(*scene->bodies)[id]->setDynamic(false);
	y0    = box(id_topbox).state->pos[1];
	f0    = topForce();
	topX0 = box(id_topbox).state->pos[0];
	const Real yb = bottomInnerY();
	const Body &l = box(id_boxleft), &r = box(id_boxright);
	pivotLeft     = Vector3r(l.state->pos[0] + halfSize(l, 0), yb, l.state->pos[2]);
	pivotRight    = Vector3r(r.state->pos[0] - halfSize(r, 0), yb, r.state->pos[2]);
	if (!(pivotRight[0] > pivotLeft[0]))
		throw ValueError(getClassName() + ": the left plate (#" + std::to_string(id_boxleft) + ") must be left of the right plate (#" + std::to_string(id_boxright) + ").");
	if (!(topInnerY() > yb))
		throw ValueError(getClassName() + ": the upper plate (#" + std::to_string(id_topbox) + ") must be above the lower plate (#" + std::to_string(id_boxbas) + ").");
	firstRun = false;
}

void KinemSimpleShearBox::letMove(Real vx, Real vy) {
	const Real dt = scene->dt;
	for (int id : { id_boxbas, id_boxback, id_boxfront })
		state(id).vel = Vector3r::Zero(), state(id).angVel = Vector3r::Zero();
	State& top = state(id_topbox);
	top.vel    = Vector3r(vx, vy, 0);
	top.angVel = Vector3r::Zero();
	// the upper plate after this step: the lateral plates join the pivots to it
	const Real H = topInnerY() + vy * dt - pivotLeft[1];
	const Real g = top.pos[0] + vx * dt - topX0;
	const Real a = math::atan2(H, g);
	const Vector3r d(math::cos(a), math::sin(a), 0);
	const Real     len = H / math::sin(a);  // (the inner face from the pivot to the upper plate)
	// the current angle, from the left plate's turn about z
	const Quaternionr& q   = state(id_boxleft).ori;
	const Real         now = math::pi / 2 + 2 * math::atan2(q.z(), q.w());
	alpha                  = now;
	struct Side {
		int      id;
		Vector3r pivot, out;
	} sides[2] = { { id_boxleft, pivotLeft, Vector3r(-math::sin(a), math::cos(a), 0) }, { id_boxright, pivotRight, Vector3r(math::sin(a), -math::cos(a), 0) } };
	for (const Side& s : sides) {
		State&         st     = state(s.id);
		const Vector3r target = s.pivot + 0.5 * len * d + localHalf(box(s.id), 0) * s.out;
		st.vel                = dt > 0 ? Vector3r((target - st.pos) / dt) : Vector3r::Zero();
		st.vel[2]             = 0;
		st.angVel             = Vector3r(0, 0, dt > 0 ? (a - now) / dt : Real(0));
	}
}

Real KinemSimpleShearBox::controlledVerticalVelocity(Real target) const {
	const Real dt = scene->dt, F = topForce(), K = topStiffness(), lim = max_vel * dt;
	// up (positive) when the sample pushes the plate harder than the target
	Real d = K > 0 ? (1 - wallDamping) * (F - target) / K : (F < target ? -lim : (F > target ? lim : Real(0)));
	d      = std::min(lim, std::max(-lim, d));
	return dt > 0 ? d / dt : Real(0);
}

void KinemSimpleShearBox::saveState(const std::string& what) {
	const std::string name = Key + "_" + what + ".yade.gz";
	for (const auto& s : Omega::instance().scenes)
		if (s.get() == scene) {
			scene->storePermForces();
			serialization::save(s, name);
			if (LOG) std::cout << getClassName() << ": saved " << name << std::endl;
			return;
		}
}

void KinemSimpleShearBox::action() {
	throw std::runtime_error("KinemSimpleShearBox is the base of the simple shear engines; use KinemCNDEngine, KinemCNLEngine, KinemCNSEngine or KinemCTDEngine.");
}

void KinemCTDEngine::action() {
	checkBoxes();
	if (firstRun) init();
	const Real sigma   = topForce() / plateArea() / 1000;  // [kPa], > 0 in compression
	const bool reached = compSpeed == 0 || (compSpeed > 0 ? sigma >= targetSigma : sigma <= targetSigma);
	temoin_save.resize(sigma_save.size(), 0);
	for (size_t i = 0; i < sigma_save.size(); i++)
		if (!temoin_save[i] && compSpeed != 0 && (compSpeed > 0 ? sigma >= sigma_save[i] : sigma <= sigma_save[i])) {
			saveState("sigma" + num(sigma_save[i]));
			temoin_save[i] = 1;
		}
	if (reached) {
		if (compSpeed != 0) {
			if (LOG) std::cout << "KinemCTDEngine: sigma=" << static_cast<double>(sigma) << " kPa reached the target " << static_cast<double>(targetSigma) << " kPa" << std::endl;
			saveState("sigma" + num(targetSigma));
			compSpeed = 0;  // (the compression stops)
		}
		letMove(0, 0);
	} else
		letMove(0, -compSpeed);
}

void KinemCNDEngine::action() {
	checkBoxes();
	if (firstRun) init();
	const bool shearOn = math::abs(gamma) < math::abs(gammalim);
	letMove(shearOn ? shearSpeed : Real(0), 0);
	if (shearOn) {
		gamma += shearSpeed * scene->dt;
		if (LOG && math::abs(gamma) >= math::abs(gammalim)) std::cout << "KinemCNDEngine: gammalim reached, the shear stops." << std::endl;
	}
	temoin_save.resize(gamma_save.size(), 0);
	for (size_t i = 0; i < gamma_save.size(); i++)
		if (!temoin_save[i] && math::abs(gamma) >= math::abs(gamma_save[i])) {
			saveState("gamma" + num(gamma_save[i]));
			temoin_save[i] = 1;
		}
}

void KinemCNLEngine::action() {
	checkBoxes();
	if (firstRun) init();
	const bool shearOn = math::abs(gamma) < math::abs(gammalim);
	// the normal load stays the initial one, f0
	letMove(shearOn ? shearSpeed : Real(0), shearOn ? controlledVerticalVelocity(f0) : Real(0));
	if (shearOn) {
		gamma += shearSpeed * scene->dt;
		if (LOG && math::abs(gamma) >= math::abs(gammalim)) std::cout << "KinemCNLEngine: gammalim reached, the shear stops." << std::endl;
	}
	temoin_save.resize(gamma_save.size(), 0);
	for (size_t i = 0; i < gamma_save.size(); i++)
		if (!temoin_save[i] && math::abs(gamma) >= math::abs(gamma_save[i])) {
			saveState("gamma" + num(gamma_save[i]));
			temoin_save[i] = 1;
		}
}

void KinemCNSEngine::action() {
	checkBoxes();
	if (firstRun) init();
	const bool shearOn = math::abs(gamma) < math::abs(gammalim);
	// the normal force follows the plate's settlement with the stiffness KnC [MPa/mm = 1e9 Pa/m] over the plate's area
	const Real target = f0 + KnC * 1e9 * plateArea() * (y0 - box(id_topbox).state->pos[1]);
	letMove(shearOn ? shearSpeed : Real(0), shearOn ? controlledVerticalVelocity(target) : Real(0));
	if (shearOn) {
		gamma += shearSpeed * scene->dt;
		if (LOG && math::abs(gamma) >= math::abs(gammalim)) std::cout << "KinemCNSEngine: gammalim reached, the shear stops." << std::endl;
	}
}

}  // namespace yade
