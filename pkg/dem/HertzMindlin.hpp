// The Hertz-Mindlin contact family: MindlinPhys, the Ip2 making it from two FrictMats, and the three laws on ScGeom
// (Law2_ScGeom_MindlinPhys_Mindlin, _MindlinDeresiewitz, _HertzWithLinearShear). doc/laws-hertzmindlin.md has the
// formulas, their sources in the documentation and the decisions where it is silent.
//
// The laws' arithmetic is written once, in the namespace yade::hm below: stateless functions templated on the number
// type T (Real for one contact; Lanes, four Reals in a vector register, for four contacts at once) over V3<T>
// (pkg/dem/ContactMath.hpp). The laws' go() call them with T = Real, so that a fused kernel calling them gets the same
// numbers to the bit. Branches on a contact's values are laneSelect (both sides evaluated), except rare paths kept in
// go() (a contact ending, Mindlin-Deresiewicz's history, energies).
#pragma once

#include "core/Dispatching.hpp"
#include "pkg/dem/ContactMath.hpp"
#include "pkg/dem/FrictPhys.hpp"
#include "pkg/dem/ScGeom.hpp"

namespace yade {

namespace hm {

	// ---------- the material side (Ip2): effective moduli and radius, Hertz's and Mindlin's constants ----------
	// E* = 1/((1-ν1²)/E1 + (1-ν2²)/E2) (Hertz)
	template <class T> YADE_ALWAYS_INLINE T effectiveYoung(T E1, T nu1, T E2, T nu2) {
		return E1 * E2 / ((splat<T>(1) - nu1 * nu1) * E2 + (splat<T>(1) - nu2 * nu2) * E1);
	}
	// G* = 1/((2-ν1)/G1 + (2-ν2)/G2), G = E/(2(1+ν)) (Mindlin); for equal materials G* = G/(2(2-ν))
	template <class T> YADE_ALWAYS_INLINE T effectiveShear(T E1, T nu1, T E2, T nu2) {
		const T G1 = E1 / (splat<T>(2) * (splat<T>(1) + nu1)), G2 = E2 / (splat<T>(2) * (splat<T>(1) + nu2));
		return G1 * G2 / ((splat<T>(2) - nu1) * G2 + (splat<T>(2) - nu2) * G1);
	}
	// R* = R1 R2/(R1+R2) from the reference radii (a wall or facet with `hertzian`: R1 = 1e8 R2, so R* = R2 to 1e-8)
	template <class T> YADE_ALWAYS_INLINE T effectiveRadius(T R1, T R2) { return R1 * R2 / (R1 + R2); }
	// kno = 4/3 E* √R* (F_n = kno u_N^{3/2}); kso = 8 G* √R* (k_s = kso u_N^{1/2} = 8 G* a); for equal materials
	// kso = 2 √(4R*) G/(2-ν), the documentation's form
	template <class T> YADE_ALWAYS_INLINE T hertzKno(T Estar, T Rstar) { return splat<T>(Real(4) / Real(3)) * Estar * laneSqrt(Rstar); }
	template <class T> YADE_ALWAYS_INLINE T mindlinKso(T Gstar, T Rstar) { return splat<T>(8) * Gstar * laneSqrt(Rstar); }
	// β from a coefficient of restitution: β = -ln e/√(π² + ln² e)
	inline Real betaFromRestitution(Real e) {
		const Real l = math::log(e);
		return -l / math::sqrt(math::pi * math::pi + l * l);
	}
	// α = 2 √(5/6) β_n √(2 E* √R*) = 2 √(5/6) β_n √(3/2 kno)
	template <class T> YADE_ALWAYS_INLINE T alphaOf(T betan, T kno) { return splat<T>(Real(2) * math::sqrt(Real(5) / Real(6))) * betan * laneSqrt(splat<T>(1.5) * kno); }
	// the DMT pull-off force 2π w R* with the work of adhesion w = 2γ of two surfaces of energy γ: 4π γ R*
	template <class T> YADE_ALWAYS_INLINE T dmtAdhesion(T gamma, T Rstar) { return splat<T>(4 * math::pi) * gamma * Rstar; }

	// ---------- the contact side (Law2), per step ----------
	// Hertz: the normal force's Hertz part kno u^{3/2} (u = max(u_N, 0)), the elastic normal force fnHertz - adhesion
	// (DMT: a constant attraction while in contact), the tangent stiffness kn = 3/2 kno u^{1/2}
	template <class T> struct Normal {
		T sqrtUn, fnHertz, fnElastic, kn;
	};
	template <class T> YADE_ALWAYS_INLINE Normal<T> hertzNormal(T kno, T un, T adhesion) {
		Normal<T> o;
		const T u   = laneMax0(un);
		o.sqrtUn    = laneSqrt(u);
		o.fnHertz   = kno * u * o.sqrtUn;
		o.fnElastic = o.fnHertz - adhesion;
		o.kn        = splat<T>(1.5) * kno * o.sqrtUn;
		return o;
	}
	// Mindlin's no-slip shear stiffness k_s = kso u_N^{1/2}
	template <class T> YADE_ALWAYS_INLINE T mindlinKs(T kso, T sqrtUn) { return kso * sqrtUn; }
	// the viscous coefficients (Ip2_FrictMat_FrictMat_MindlinPhys): c_n = α √m̄ u^{1/4} + 2 β_n √(m̄ k_n),
	// c_s = α √m̄ u^{1/4} + 2 β_s √(m̄ k_s); the Ip2 sets either α (from e_n) or β_n, β_s, the other zero
	template <class T> struct Damping {
		T cn, cs;
	};
	template <class T> YADE_ALWAYS_INLINE Damping<T> viscousCoefficients(T alpha, T betan, T betas, T kn, T ks, T mbar, T sqrtUn) {
		const T fromAlpha = alpha * laneSqrt(mbar) * laneSqrt(sqrtUn);
		return { fromAlpha + splat<T>(2) * betan * laneSqrt(mbar * kn), fromAlpha + splat<T>(2) * betas * laneSqrt(mbar * ks) };
	}
	// the part of v in the contact plane of normal n (the shear damper's relative velocity v_s)
	template <class T> YADE_ALWAYS_INLINE V3<T> tangential(const V3<T>& v, const V3<T>& n) { return v - dot(n, v) * n; }
	// the elastic shear force (rotated into the current plane: fsRot) incremented by -k_s Δu_s, then cut by Coulomb's
	// limit tanφ fnHertz: trial (before the cut), elastic (after), slide (cut), ratio (elastic = ratio trial)
	template <class T, class M = MaskOf<T>> struct Shear {
		V3<T> trial, elastic;
		T     ratio;
		M     slide;
	};
	template <class T, class M = MaskOf<T>> YADE_ALWAYS_INLINE Shear<T, M> coulombCut(const V3<T>& trial, T tanPhi, T fnHertz) {
		Shear<T, M> o;
		o.trial        = trial;
		const T maxFs  = laneMax0(fnHertz) * tanPhi;
		const T fs2    = dot(trial, trial);
		o.slide        = fs2 > maxFs * maxFs;
		const T fsSafe = laneSelect(o.slide, fs2, splat<T>(1));  // (no 0/0 on the side not taken)
		o.ratio        = laneSelect(o.slide, maxFs / laneSqrt(fsSafe), splat<T>(1));
		o.elastic      = o.ratio * trial;
		return o;
	}
	template <class T, class M = MaskOf<T>> YADE_ALWAYS_INLINE Shear<T, M> mindlinShear(const V3<T>& fsRot, T ks, const V3<T>& shearInc, T tanPhi, T fnHertz) {
		return coulombCut<T, M>(fsRot - ks * shearInc, tanPhi, fnHertz);
	}
	// the viscous forces on #2: normal -c_n v_n n (v_n = n·(v2-v1), positive apart), shear -c_s v_s (v_s the
	// tangential relative velocity at the contact), none while sliding. (No cut of the total normal force at zero: at
	// the end of a damped impact it pulls a little; with the cut the rebound would not give back e_n, see
	// doc/laws-hertzmindlin.md)
	template <class T> struct Viscous {
		V3<T> normal, shear;
		T     vn, fnv;  // normal relative velocity, the normal viscous force along n
	};
	template <class T, class M> YADE_ALWAYS_INLINE Viscous<T> viscousForces(T cn, T cs, const V3<T>& n, const V3<T>& dv, const V3<T>& vs, M slide) {
		Viscous<T> o;
		o.vn     = dot(n, dv);
		o.fnv    = -(cn * o.vn);
		o.normal = o.fnv * n;
		o.shear  = laneSelect(slide, V3<T>::zero(), -(cs * vs));
		return o;
	}
	// the rolling and twisting moments on #2 (includeMoment): the previous ones rotated into the current plane (bendRot,
	// twistRot) incremented by -k_r and -k_tw times the relative rotation (ω2-ω1)Δt split into its tangential and
	// normal parts; the bending moment cut at maxBendPl fnHertz when maxBendPl > 0 (eta of the Ip2)
	template <class T, class M = MaskOf<T>> struct Moments {
		V3<T> bendTrial, bend, twist;
		M     plastic;
	};
	template <class T, class M = MaskOf<T>>
	YADE_ALWAYS_INLINE Moments<T, M> contactMoments(const V3<T>& bendRot, const V3<T>& twistRot, const V3<T>& n, const V3<T>& dw, T dt, T kr, T ktw, T maxBendPl,
	                                                T fnHertz) {
		Moments<T, M> o;
		const V3<T> dth      = dw * dt;
		const V3<T> twistInc = dot(n, dth) * n;
		o.bendTrial          = bendRot - kr * (dth - twistInc);
		o.twist              = twistRot - ktw * twistInc;
		const T limit        = maxBendPl * laneMax0(fnHertz);
		const T m2           = dot(o.bendTrial, o.bendTrial);
		o.plastic            = (maxBendPl > splat<T>(0)) & (m2 > limit * limit);
		const T safe         = laneSelect(o.plastic, m2, splat<T>(1));
		o.bend               = laneSelect(o.plastic, limit / laneSqrt(safe), splat<T>(1)) * o.bendTrial;
		return o;
	}
	// the force on #1 (#2 gets the opposite): -(normal force) - (shear force), each as sustained by #2
	template <class T> YADE_ALWAYS_INLINE V3<T> forceOn1(const V3<T>& normalForce, const V3<T>& shearForce) { return -normalForce - shearForce; }
	// torques of f1 on #1 and -f1 on #2 about their centres, the branch vectors from the contact point
	template <class T> struct Torques {
		V3<T> t1, t2;
	};
	template <class T> YADE_ALWAYS_INLINE Torques<T> branchTorques(const V3<T>& f1, const V3<T>& c, const V3<T>& x1, const V3<T>& x2) {
		return { cross(c - x1, f1), cross(c - x2, -f1) };
	}
	// energies: the Hertz (DMT) normal potential 2/5 kno u^{5/2} - adhesion u, a spring's f²/(2k), the work of a slip
	// (trial - cut)·cut/k, a damper's dissipation in a step -(f·v) Δt
	template <class T> YADE_ALWAYS_INLINE T normalElasticEnergy(T kno, T un, T sqrtUn, T adhesion) {
		const T u = laneMax0(un);
		return splat<T>(Real(2) / Real(5)) * kno * u * u * sqrtUn - adhesion * u;
	}
	template <class T> YADE_ALWAYS_INLINE T springEnergy(T k, T f2) { return laneSelect(k > splat<T>(0), splat<T>(0.5) * f2 / laneSelect(k > splat<T>(0), k, splat<T>(1)), splat<T>(0)); }
	template <class T> YADE_ALWAYS_INLINE T slipWork(T k, const V3<T>& trial, const V3<T>& cut) {
		return laneSelect(k > splat<T>(0), dot(trial - cut, cut) / laneSelect(k > splat<T>(0), k, splat<T>(1)), splat<T>(0));
	}

	// ---------- Law2_ScGeom_MindlinPhys_Mindlin on one contact (u_N ≥ 0), everything but the moments ----------
	// whether any lane of a mask is set (a branch taken for four contacts at once when none of them needs its side)
	YADE_ALWAYS_INLINE bool anyLane(bool m) { return m; }
#if defined(YADE_AVX2_CLONES)
	YADE_ALWAYS_INLINE bool anyLane(LanesMask m) { return (m[0] | m[1] | m[2] | m[3]) != 0; }
#endif
	template <class T> struct MindlinIn {
		// the physics (MindlinPhys) and the adhesion in use (0 without includeAdhesion); whether the contact has
		// dampers (alpha, betan or betas nonzero)
		T       kno, kso, tanPhi, alpha, betan, betas, adhesion;
		MaskOf<T> damped;
		// the effective mass of the pair, the overlap, the normal, the geometry's rotation of the contact plane and shear
		// increment (ScGeom), the relative velocity of the centres v2 - v1 and the tangential relative velocity at
		// the contact (ScGeom::getIncidentVel, its tangential part); mbar, dv and vs are read only for a damped contact
		T     mbar, un;
		V3<T> n, orth, twist, shearInc, dv, vs;
		// the previous step's shearElastic, usElastic, usTotal (MindlinPhys)
		V3<T> shearElastic0, usElastic0, usTotal0;
	};
	template <class T, class M = MaskOf<T>> struct MindlinOut {
		Normal<T>   nrm;  // (kn: MindlinPhys::kn)
		T           ks;
		Damping<T>  damp;
		Shear<T, M> shear;  // (elastic: MindlinPhys::shearElastic; slide: isSliding)
		Viscous<T>  visc;   // (normal, shear: normalViscous, shearViscous)
		V3<T>       usElastic, usTotal, normalForce, shearForce, f1;
	};
	// the contact in three parts (mindlinContact below composes them; a caller may compute dv and vs only when
	// anyLane(in.damped)): the elastic forces and displacements; the dampers, zero for a contact without (c_n = c_s = 0
	// and no viscous force, whatever the velocities); the total forces
	template <class T, class M = MaskOf<T>> YADE_ALWAYS_INLINE void mindlinElastic(const MindlinIn<T>& in, MindlinOut<T, M>& o) {
		o.nrm       = hertzNormal(in.kno, in.un, in.adhesion);
		o.ks        = mindlinKs(in.kso, o.nrm.sqrtUn);
		o.shear     = mindlinShear<T, M>(rotateToPlane(in.shearElastic0, in.orth, in.twist), o.ks, in.shearInc, in.tanPhi, o.nrm.fnHertz);
		o.usTotal   = rotateToPlane(in.usTotal0, in.orth, in.twist) + in.shearInc;
		o.usElastic = o.shear.ratio * (rotateToPlane(in.usElastic0, in.orth, in.twist) + in.shearInc);
	}
	template <class T, class M = MaskOf<T>> YADE_ALWAYS_INLINE void mindlinUndamped(MindlinOut<T, M>& o) {
		o.damp = { splat<T>(0), splat<T>(0) };
		o.visc = { V3<T>::zero(), V3<T>::zero(), splat<T>(0), splat<T>(0) };
	}
	template <class T, class M = MaskOf<T>> YADE_ALWAYS_INLINE void mindlinViscous(const MindlinIn<T>& in, MindlinOut<T, M>& o) {
		const Damping<T> d = viscousCoefficients(in.alpha, in.betan, in.betas, o.nrm.kn, o.ks, in.mbar, o.nrm.sqrtUn);
		const Viscous<T> v = viscousForces(d.cn, d.cs, in.n, in.dv, in.vs, o.shear.slide);
		const T          z = splat<T>(0);
		const V3<T>      zv = V3<T>::zero();
		o.damp = { laneSelect(in.damped, d.cn, z), laneSelect(in.damped, d.cs, z) };
		o.visc = { laneSelect(in.damped, v.normal, zv), laneSelect(in.damped, v.shear, zv), laneSelect(in.damped, v.vn, z), laneSelect(in.damped, v.fnv, z) };
	}
	template <class T, class M = MaskOf<T>> YADE_ALWAYS_INLINE void mindlinTotal(const MindlinIn<T>& in, MindlinOut<T, M>& o) {
		o.normalForce = o.nrm.fnElastic * in.n + o.visc.normal;
		o.shearForce  = o.shear.elastic + o.visc.shear;
		o.f1          = forceOn1(o.normalForce, o.shearForce);
	}
	template <class T, class M = MaskOf<T>> YADE_ALWAYS_INLINE MindlinOut<T, M> mindlinContact(const MindlinIn<T>& in) {
		MindlinOut<T, M> o;
		mindlinElastic<T, M>(in, o);
		if (anyLane(in.damped)) mindlinViscous<T, M>(in, o);
		else mindlinUndamped<T, M>(o);
		mindlinTotal<T, M>(in, o);
		return o;
	}

	// ---------- Law2_ScGeom_MindlinPhys_HertzWithLinearShear on one contact (u_N ≥ 0) ----------
	// nonLin: 0 k_s = kso, F_s = -k_s u_s from the total elastic displacement u_s (usElastic); 1 the same with
	// k_s = kso u_N^{1/2}; 2 the shear force incremented by -k_s Δu_s (as Law2_ScGeom_MindlinPhys_Mindlin); 3 also the
	// increment from McNamara's relative velocity (the caller gives it in shearInc)
	template <class T, class M = MaskOf<T>> struct LinearShearOut {
		Normal<T>   nrm;
		T           ks;
		Shear<T, M> shear;
		V3<T>       usElastic, normalForce, f1;
	};
	template <class T, class M = MaskOf<T>>
	YADE_ALWAYS_INLINE LinearShearOut<T, M> hertzLinearShear(T kno, T kso, T tanPhi, T un, const V3<T>& n, const V3<T>& orth, const V3<T>& twist,
	                                                         const V3<T>& shearInc, const V3<T>& shearElastic0, const V3<T>& usElastic0, int nonLin) {
		LinearShearOut<T, M> o;
		o.nrm           = hertzNormal(kno, un, splat<T>(0));
		o.ks            = nonLin > 0 ? mindlinKs(kso, o.nrm.sqrtUn) : kso;
		const V3<T> us  = rotateToPlane(usElastic0, orth, twist) + shearInc;
		const V3<T> fs  = nonLin > 1 ? rotateToPlane(shearElastic0, orth, twist) - o.ks * shearInc : -(o.ks * us);
		o.shear         = coulombCut<T, M>(fs, tanPhi, o.nrm.fnHertz);
		o.usElastic     = o.shear.ratio * us;
		o.normalForce   = o.nrm.fnElastic * n;
		o.f1            = forceOn1(o.normalForce, o.shear.elastic);
		return o;
	}

	// (Law2_ScGeom_MindlinPhys_MindlinDeresiewitz's tangential force depends on its loading history, branch by branch:
	// scalar code in its go(), pkg/dem/HertzMindlin.cpp, not a lane template)
}  // namespace hm

class MindlinPhys : public RotStiffFrictPhys {
public:
	YADE_CLASS_BASE_DOC_ATTRS(MindlinPhys, RotStiffFrictPhys, "Representation of an interaction of the Hertz-Mindlin type.",
	        // (in the order of the fused kernel's rows, pkg/dem/HertzMindlin.cpp: what Law2_ScGeom_MindlinPhys_Mindlin reads
	        // and writes at every step of every contact first, then the flags, then the dampers' and the moments', so that
	        // an undamped contact's take as few cache lines as they fit in)
	        ((Real, kno, 0.0, 0, "Constant value in the formulation of the normal stiffness"))
	        ((Real, kso, 0.0, 0, "Constant value in the formulation of the tangential stiffness"))
	        ((Real, adhesionForce, 0.0, 0, "Force of adhesion as predicted by DMT"))
	        ((Real, alpha, 0.0, 0, "Constant coefficient to define contact viscous damping for non-linear elastic force-displacement relationship."))
	        ((Real, betan, 0.0, 0, "Normal Damping Ratio. Fraction of the viscous damping coefficient (normal direction) equal to $\\frac{c_n}{C_{n,crit}}$."))
	        ((Real, betas, 0.0, 0, "Shear Damping Ratio. Fraction of the viscous damping coefficient (shear direction) equal to $\\frac{c_s}{C_{s,crit}}$."))
	        ((Vector3r, shearElastic, (Vector3r::Zero()), 0, "Total elastic shear force"))
	        ((Vector3r, usElastic, (Vector3r::Zero()), 0, "Total elastic shear displacement (only elastic part)"))
	        ((Vector3r, usTotal, (Vector3r::Zero()), 0, "Total elastic shear displacement (elastic+plastic part)"))
	        ((bool, isSliding, false, 0, "check if the contact is sliding (useful to calculate the ratio of sliding contacts)"))
	        ((bool, isAdhesive, false, 0, "bool to identify if the contact is adhesive, that is to say if the contact force is attractive"))
	        ((Vector3r, normalViscous, (Vector3r::Zero()), 0, "Normal viscous component"))
	        ((Vector3r, shearViscous, (Vector3r::Zero()), 0, "Shear viscous component"))
	        ((Real, maxBendPl, 0.0, 0, "Coefficient to determine the maximum plastic moment to apply at the contact"))
	        ((Vector3r, momentBend, (Vector3r::Zero()), 0, "Artificial bending moment to provide rolling resistance in order to account for some degree of interlocking between particles"))
	        ((Vector3r, momentTwist, (Vector3r::Zero()), 0, "Artificial twisting moment (no plastic condition can be applied at the moment)"))
	        ((Vector2r, Fs, (Vector2r::Zero()), 0, "Shear force in local axes (computed incrementally)"))
	        ((Vector3r, prevU, (Vector3r::Zero()), 0, "Previous local displacement; only used with :yref:`Law2_L3Geom_FrictPhys_HertzMindlin`."))
	        ((Real, radius, math::NaN(), 0, "Contact radius (only computed with :yref:`Law2_ScGeom_MindlinPhys_Mindlin::calcEnergy`)"))
	        // (Law2_ScGeom_MindlinPhys_MindlinDeresiewitz's history, not in the reference: the loading axis, the
	        // turning points T*, T** and the branch, 0 loading, 1 unloading, 2 reloading)
	        ((Vector3r, mdAxis, (Vector3r::Zero()), Attr::hidden, "Loading axis of the Mindlin-Deresiewicz history (unit, in the contact plane; zero before the first loading)."))
	        ((Vector2r, mdTurn, (Vector2r::Zero()), Attr::hidden, "Turning points T* (loading to unloading) and T** (unloading to reloading) of the Mindlin-Deresiewicz history."))
	        ((int, mdBranch, 0, Attr::hidden, "Branch of the Mindlin-Deresiewicz history: 0 loading, 1 unloading, 2 reloading.")));
};

class Ip2_FrictMat_FrictMat_MindlinPhys : public IPhysFunctor {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Ip2_FrictMat_FrictMat_MindlinPhys, IPhysFunctor, "Calculate some physical parameters needed to obtain the normal and shear stiffnesses according to the Hertz-Mindlin formulation (as implemented in PFC). The viscous damping coefficients $c_n$, $c_s$ can be specified either using viscous damping ratios ($\\beta_n$, $\\beta_s$) or coefficients of restitution ($e_n$, $e_s$).\n\n#. If the viscous damping ratio $\\beta_n$ ($\\beta_s$) is given, it is assigned directly to :yref:`MindlinPhys.betan` (:yref:`MindlinPhys.betas`) and the viscous damping coefficient is calculated as $c_n=2\\cdot\\beta_n\\cdot\\sqrt{m_{bar}\\cdot k_n}$ ($c_s=2\\cdot\\beta_s\\cdot\\sqrt{m_{bar}\\cdot k_s}$), where $k_n$ ($k_s$) the tangential normal (shear) stiffness. Replacing $k_n=3/2\\cdot k_{no}\\cdot u_N^{0.5}$ ($k_s=k_{so}\\cdot u_N^{0.5}$) and $k_{no}=4/3\\cdot E\\cdot\\sqrt{R}$ ($k_{so}=2\\cdot\\sqrt{4\\cdot R}\\cdot G/(2-\\nu)$), we get $c_n=2\\cdot\\beta_n\\cdot\\sqrt{m_{bar}}\\cdot\\sqrt{2\\cdot E\\cdot\\sqrt{R}}\\cdot u_N^{0.25}$ ($c_s=2\\cdot\\beta_s\\cdot\\sqrt{m_{bar}}\\cdot\\sqrt{4\\cdot\\sqrt{R}\\cdot G/(2-\\nu)}\\cdot u_N^{0.25}$), where $m_{bar}$, R, E, G the effective mass and mean radius, elastic and shear moduli of the interacting particles.\n\n#. If the coefficient of restitution $e_n$ is given instead, the normal viscous damping ratio is computed using $\\beta_n=-(\\log e_n)/\\sqrt{\\pi^2+(\\log e_n)^2}$. The shear coefficient of restitution is considered as $e_s=e_n$ and the viscous damping coefficient is calculated as $c_n=c_s=\\alpha\\cdot\\sqrt{m_{bar}}\\cdot u_N^{0.25}$, where $\\alpha=2\\cdot\\sqrt{5/6}\\cdot\\beta_n\\cdot\\sqrt{2\\cdot E\\cdot\\sqrt{R}}$, i.e. $c_n=c_s=2\\cdot\\sqrt{5/6}\\cdot\\beta_n\\cdot\\sqrt{m_{bar}}\\cdot\\sqrt{2\\cdot E\\cdot\\sqrt{R}}\\cdot u_N^{0.25}$.\n\nIn both cases, the viscous forces are calculated as $F_{n,viscous}=c_n\\cdot v_n$ ($F_{s,viscous}=c_s\\cdot v_s$), where $v_n$ ($v_s$) the normal (shear) component of the relative velocity. The following rules apply:\n\n#. If $\\beta_n$ and $\\beta_s$ are used, then :yref:`MindlinPhys.alpha` =0; if $e_n$ is defined instead, then :yref:`MindlinPhys.betan` = :yref:`MindlinPhys.betas` =0.0.\n\n#. It is an error (exception) to specify both $e_n$ and $\\beta_n$ ($e_s$ and $\\beta_s$).\n\n#. If neither $e_n$ nor $\\beta_n$ is given, zero value for :yref:`MindlinPhys.betan` is used; there will be no viscous effects.\n\n#. If neither $e_s$ nor $\\beta_s$ is given, the value of :yref:`MindlinPhys.betan` is used for :yref:`MindlinPhys.betas` as well.\n\n#. To consider different viscous coefficients in the normal and shear contact directions, use $\\beta_n$, $\\beta_s$, instead of $e_n$.\n\nThe $e_n$, $\\beta_n$, $e_s$, $\\beta_s$ are :yref:`MatchMaker` objects; they can be constructed from float values to always return constant values.\n\nSee scripts/examples/spheresFactory.py for an example of specifying $e_n$ based on combination of parameters, for different materials in contact.",
	        ((Real, gamma, 0.0, Attr::triggerPostLoad, "Surface energy parameter [J/m^2] per each unit contact surface, to derive DMT formulation from HM"))
	        ((Real, eta, 0.0, Attr::triggerPostLoad, "Coefficient to determine the plastic bending moment"))
	        ((Real, krot, 0.0, Attr::triggerPostLoad, "Rotational stiffness for moment contact law"))
	        ((Real, ktwist, 0.0, Attr::triggerPostLoad, "Torsional stiffness for moment contact law"))
	        ((std::shared_ptr<MatchMaker>, en, , 0, "Normal coefficient of restitution $e_n$."))
	        ((std::shared_ptr<MatchMaker>, es, , 0, "Shear coefficient of restitution $e_s$."))
	        ((std::shared_ptr<MatchMaker>, betan, , 0, "Normal viscous damping ratio $\\beta_n$."))
	        ((std::shared_ptr<MatchMaker>, betas, , 0, "Shear viscous damping ratio $\\beta_s$."))
	        ((std::shared_ptr<MatchMaker>, frictAngle, , 0, "Instance of :yref:`MatchMaker` determining how to compute the friction angle of an interaction. If ``None``, minimum value is used.")));
	std::vector<std::string> argTypes() const override { return { "FrictMat", "FrictMat" }; }
	void                     go(const std::shared_ptr<Material>& m1, const std::shared_ptr<Material>& m2, Interaction& I) override;
	void                     postLoad(const std::string& attr) override;
};

class Law2_ScGeom_MindlinPhys_Mindlin : public LawFunctor {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Law2_ScGeom_MindlinPhys_Mindlin, LawFunctor, "Constitutive law for the Hertz-Mindlin formulation. It includes non linear elasticity in the normal direction as predicted by Hertz for two non-conforming elastic contact bodies. In the shear direction, instead, it reseambles the simplified case without slip discussed in Mindlin's paper, where a linear relationship between shear force and tangential displacement is provided. Finally, the Mohr-Coulomb criterion is employed to established the maximum friction force which can be developed at the contact. Moreover, it is also possible to include the effect of linear viscous damping through the definition of the parameters $\\beta_n$ and $\\beta_s$.",
	        ((bool, preventGranularRatcheting, true, 0, "bool to avoid granular ratcheting"))
	        ((bool, includeAdhesion, false, 0, "bool to include the adhesion force following the DMT formulation. If true, also the normal elastic energy takes into account the adhesion effect."))
	        ((bool, includeMoment, false, 0, "bool to consider rolling resistance (if :yref:`Ip2_FrictMat_FrictMat_MindlinPhys::eta` is 0.0, no plastic condition is applied.)"))
	        ((bool, neverErase, false, 0, "Keep interactions even if particles go away from each other (only in case another constitutive law is in the scene, e.g. :yref:`Law2_ScGeom_CapillaryPhys_Capillarity`)"))
	        ((bool, calcEnergy, false, 0, "bool to calculate energy terms (shear potential energy, dissipation of energy due to friction and dissipation of energy due to normal and tangential damping)"))
	        ((Real, frictionDissipation, 0, 0, "Energy dissipation due to sliding"))
	        ((Real, shearEnergy, 0, 0, "Shear elastic potential energy"))
	        ((Real, normDampDissip, 0, 0, "Energy dissipated by normal damping"))
	        ((Real, shearDampDissip, 0, 0, "Energy dissipated by tangential damping"))
	        ((long, shearEnergyIter, -1, Attr::hidden | Attr::noSave, "Step whose contacts shearEnergy sums (it restarts from zero at the first contact of a new step).")));
	std::vector<std::string> argTypes() const override { return { "ScGeom", "MindlinPhys" }; }
	bool                     go(IGeom& g, IPhys& p, Interaction& I) override;
	// the law on one contact (go() and the fused kernel), the forces into these buffers
	// (state2: #2's image in a periodic cell, if not b2's state)
	bool apply(ScGeom& g, MindlinPhys& p, Body::id_t id1, Body::id_t id2, const Body& b1, const Body& b2, Vector3r* force, Vector3r* torque,
	           const State* state2 = nullptr);
	// the Python methods
	Real normElastEnergy() const;
	Real contactsAdhesive() const;
	Real ratioSlidingContacts() const;
};

class Law2_ScGeom_MindlinPhys_MindlinDeresiewitz : public LawFunctor {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Law2_ScGeom_MindlinPhys_MindlinDeresiewitz, LawFunctor, "Hertz-Mindlin contact law with partial slip solution, as described in [Thornton1991]_.",
	        ((bool, neverErase, false, 0, "Keep interactions even if particles go away from each other (only in case another constitutive law is in the scene, e.g. :yref:`Law2_ScGeom_CapillaryPhys_Capillarity`)")));
	std::vector<std::string> argTypes() const override { return { "ScGeom", "MindlinPhys" }; }
	bool                     go(IGeom& g, IPhys& p, Interaction& I) override;
};

class Law2_ScGeom_MindlinPhys_HertzWithLinearShear : public LawFunctor {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Law2_ScGeom_MindlinPhys_HertzWithLinearShear, LawFunctor, "Constitutive law for the Hertz formulation (using :yref:`MindlinPhys.kno`) and linear behavior in shear (using :yref:`MindlinPhys.kso` for stiffness and :yref:`FrictPhys.tangensOfFrictionAngle`).\n\n.. note:: No viscosity or damping. If you need those, look at  :yref:`Law2_ScGeom_MindlinPhys_Mindlin`, which also includes non-linear Mindlin shear.",
	        ((bool, neverErase, false, 0, "Keep interactions even if particles go away from each other (only in case another constitutive law is in the scene, e.g. :yref:`Law2_ScGeom_CapillaryPhys_Capillarity`)"))
	        ((int, nonLin, 0, Attr::triggerPostLoad, "Shear force nonlinearity (the value determines how many features of the non-linearity are taken in account). 1: ks as in HM 2: shearElastic increment computed as in HM 3. granular ratcheting disabled.")));
	std::vector<std::string> argTypes() const override { return { "ScGeom", "MindlinPhys" }; }
	bool                     go(IGeom& g, IPhys& p, Interaction& I) override;
	void                     postLoad(const std::string& attr) override;
};

}  // namespace yade
