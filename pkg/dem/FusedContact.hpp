// The one driver of the fused contact kernels (FusedKernel, core/Dispatching.hpp): for a geometry kind (two spheres, a
// wall and a sphere) and a law's kernel description, the gather of the bodies' values from the arrays, the geometry
// update (pkg/dem/ContactGeometry.hpp), the law's formulas (the law's own stateless functions), the stores and the
// force adds, for one contact (Real) and for four at once (Lanes, AVX2, two spheres). A law on the fast path is its
// formulas plus one row: YADE_FUSED_KERNEL(kind, lawKernel) in its own file.
//
// A law's kernel description K provides:
//   using Law, Phys;                        the Law2 functor and the exact IPhys class
//   static bool fusable(const Law&);        whether the law's settings of this step are those the kernel computes
//   static Real* base(Phys&);               the first field of the physics' rows (the fields K reads and writes)
//   template <class T> struct In;           the per-contact values K reads, and
//   template <class T> static In<T> load(const Rows<T>&);   from the rows (YADE_ROW_OFFSET: a layout that does not hold
//                                           is a build error)
//   template <class T> static void bodies(In<T>&, const SphereArrays&, const Body::id_t* id1, const Body::id_t* id2);
//                                           (optional) what K reads of the bodies beyond the arrays (e.g. masses, from
//                                           the objects), into In after load; one id per lane
//   static constexpr int prefetchRows;      (optional) the batch asks for the contacts' geometry rows and this many
//                                           Reals of physics rows from the base before it computes (a law whose
//                                           physics spans several cache lines: their misses then overlap)
//   template <class T, class M> static Out compute(const Law&, const In<T>&, const ContactGeom<T>&);
//                                           Out has at least V3<T> f (force on #1; #2 gets -f), t1, t2 (torques), M gone
//   template <class T, class M> static void store(Rows<T>&, const In<T>&, const Out&);
//   static constexpr EnergyTerm energyTerms[]; and
//   template <class T, class M> static void energies(const In<T>&, const Out&, T* value, M* present);
//                                           the energies added per contact (in this order) when O.trackEnergy is on
// and optionally
//   static constexpr bool rareLanes = true; Out has M rare: the contacts whose case compute does not compute (a bond
//                                           that breaks, ...), which the driver gives, with their geometry updated
//                                           and their physics untouched, to
//   static bool applyRare(Law&, Geom&, Phys&, const SphereArrays&, id1, id2);   the law on one contact, its forces
//                                           and energies added (false: the contact is gone); static constexpr int
//                                           span: the Reals from base() that store writes
//   static constexpr bool storesGeom = true; and storeGeom(const Rows<T>& g, const In<T>&, const Out&): values of the
//                                           geometry the law changes (rows from ScGeom::normal on, at most geomSpan)
// A geometry kind may give the law more than ContactGeom: Extra<T> (e.g. the rotations of ScGeom6D), passed to
// compute as a fourth argument, made by Geo::extra (one contact, after finish) and Geo::finish4 (four).
#pragma once

#include "core/Dispatching.hpp"
#include "core/Scene.hpp"
#include "pkg/dem/ContactGeometry.hpp"
#include "pkg/dem/ScGeom.hpp"

#include <cstddef>
#include <cstring>

namespace yade {

// (offsetof on classes with virtual functions: GCC computes it for classes without virtual bases, which these are)
#pragma GCC diagnostic ignored "-Winvalid-offsetof"
// the position of `field` in Reals from `base`, both members of Klass (a build error unless a whole number of Reals)
#define YADE_ROW_OFFSET(Klass, base, field)                                                                                                              \
	([]() constexpr {                                                                                                                                  \
		static_assert((offsetof(Klass, field) - offsetof(Klass, base)) % sizeof(Real) == 0, #Klass "::" #field " is not a whole number of Reals from " #base); \
		return int((offsetof(Klass, field) - offsetof(Klass, base)) / sizeof(Real));                                                                 \
	}())

// the position in bytes of `field` from `base` (an int field read by Rows::getInt)
#define YADE_BYTE_OFFSET(Klass, base, field) int(offsetof(Klass, field) - offsetof(Klass, base))

// Per-contact fields as rows of Reals from a base pointer: one contact's (Real), or four contacts' (Lanes: lane k from
// contact k; four consecutive Reals come in and go out by a transposition)
template <class T> struct Rows;
template <> struct Rows<Real> {
	Real* p;
	YADE_ALWAYS_INLINE Real get(int off) const { return p[off]; }
	// an int field `byteOff` bytes from the base, as a Real
	YADE_ALWAYS_INLINE Real getInt(int byteOff) const {
		int v;
		std::memcpy(&v, reinterpret_cast<const char*>(p) + byteOff, sizeof v);
		return Real(v);
	}
	YADE_ALWAYS_INLINE void get4(int off, Real& a, Real& b, Real& c, Real& d) const { a = p[off], b = p[off + 1], c = p[off + 2], d = p[off + 3]; }
	YADE_ALWAYS_INLINE void put(int off, Real a) const { p[off] = a; }
	YADE_ALWAYS_INLINE void put2(int off, Real a, Real b) const { p[off] = a, p[off + 1] = b; }
	YADE_ALWAYS_INLINE void put4(int off, Real a, Real b, Real c, Real d) const { p[off] = a, p[off + 1] = b, p[off + 2] = c, p[off + 3] = d; }
	// a bool field `byteOff` bytes from the base
	YADE_ALWAYS_INLINE void putFlag(int byteOff, bool v) const { std::memcpy(reinterpret_cast<char*>(p) + byteOff, &v, sizeof v); }
};
#if defined(YADE_AVX2_CLONES)
// (generic vector code, not intrinsics: a law's load and store, templates without a target, call these, and they are
// inlined into the AVX2 copies, where the shuffles become AVX2's unpack and permute)
namespace lanesRows {
	using Index = long long __attribute__((vector_size(32)));
	YADE_ALWAYS_INLINE void transpose(Lanes& a, Lanes& b, Lanes& c, Lanes& d) {
		const Lanes t0 = __builtin_shuffle(a, b, Index { 0, 4, 2, 6 }), t1 = __builtin_shuffle(a, b, Index { 1, 5, 3, 7 });
		const Lanes t2 = __builtin_shuffle(c, d, Index { 0, 4, 2, 6 }), t3 = __builtin_shuffle(c, d, Index { 1, 5, 3, 7 });
		a = __builtin_shuffle(t0, t2, Index { 0, 1, 4, 5 }), b = __builtin_shuffle(t1, t3, Index { 0, 1, 4, 5 });
		c = __builtin_shuffle(t0, t2, Index { 2, 3, 6, 7 }), d = __builtin_shuffle(t1, t3, Index { 2, 3, 6, 7 });
	}
	YADE_ALWAYS_INLINE Lanes load(const double* p) {
		Lanes v;
		std::memcpy(&v, p, sizeof v);
		return v;
	}
	YADE_ALWAYS_INLINE void store(double* p, const Lanes& v) { std::memcpy(p, &v, sizeof v); }
}
template <> struct Rows<Lanes> {
	double* p[4];
	YADE_ALWAYS_INLINE Lanes get(int off) const { return Lanes { p[0][off], p[1][off], p[2][off], p[3][off] }; }
	YADE_ALWAYS_INLINE Lanes getInt(int byteOff) const {
		Lanes r;
		for (int k = 0; k < 4; k++)
			r[k] = Rows<Real> { p[k] }.getInt(byteOff);
		return r;
	}
	YADE_ALWAYS_INLINE void  get4(int off, Lanes& a, Lanes& b, Lanes& c, Lanes& d) const {
		a = lanesRows::load(p[0] + off), b = lanesRows::load(p[1] + off), c = lanesRows::load(p[2] + off), d = lanesRows::load(p[3] + off);
		lanesRows::transpose(a, b, c, d);
	}
	YADE_ALWAYS_INLINE void put(int off, Lanes a) const {
		for (int k = 0; k < 4; k++)
			p[k][off] = a[k];
	}
	YADE_ALWAYS_INLINE void put2(int off, Lanes a, Lanes b) const {
		const Lanes lo = __builtin_shuffle(a, b, lanesRows::Index { 0, 4, 2, 6 }), hi = __builtin_shuffle(a, b, lanesRows::Index { 1, 5, 3, 7 });
		std::memcpy(p[0] + off, &lo, 2 * sizeof(double)), std::memcpy(p[1] + off, &hi, 2 * sizeof(double));
		std::memcpy(p[2] + off, reinterpret_cast<const double*>(&lo) + 2, 2 * sizeof(double));
		std::memcpy(p[3] + off, reinterpret_cast<const double*>(&hi) + 2, 2 * sizeof(double));
	}
	YADE_ALWAYS_INLINE void put4(int off, Lanes a, Lanes b, Lanes c, Lanes d) const {
		lanesRows::transpose(a, b, c, d);
		lanesRows::store(p[0] + off, a), lanesRows::store(p[1] + off, b), lanesRows::store(p[2] + off, c), lanesRows::store(p[3] + off, d);
	}
	template <class M> YADE_ALWAYS_INLINE void putFlag(int byteOff, M m) const {
		for (int k = 0; k < 4; k++)
			Rows<Real> { p[k] }.putFlag(byteOff, m[k] != 0);
	}
};
#endif
// a mask true in every lane
template <class M> YADE_ALWAYS_INLINE M allLanes() {
	if constexpr (std::is_same_v<M, bool>) return true;
	else return M {} == M {};
}

// the lanes set in a mask, as bits (1 << k: lane k)
YADE_ALWAYS_INLINE unsigned laneBits(bool m) { return m ? 1u : 0u; }
#if defined(YADE_AVX2_CLONES)
// (in the registers: each lane's bit, then or-ed across the lanes by two shuffles)
YADE_ALWAYS_INLINE unsigned laneBits(LanesMask m) {
	using Index        = long long __attribute__((vector_size(32)));
	const LanesMask b  = m & LanesMask { 1, 2, 4, 8 };
	const LanesMask t  = b | __builtin_shuffle(b, Index { 2, 3, 0, 1 });
	return unsigned((t | __builtin_shuffle(t, Index { 1, 0, 3, 2 }))[0]);
}
#endif

// an energy a law adds per contact: its name and whether it is reset at every step (EnergyTracker)
struct EnergyTerm {
	const char* name;
	bool        reset;
};
// the energies' slots of a law's kernel, per thread (initial-exec: the library is loaded with the program, and a
// general-dynamic thread-local costs a call per access)
template <class K> struct EnergySlots {
	static constexpr int n = int(std::size(K::energyTerms));
	__attribute__((tls_model("initial-exec"))) static inline thread_local EnergyTracker::Slot slot[n];
	// the energies of one contact added under their names (the generic path's adds and the scalar kernel's)
	template <class In, class Out> static YADE_ALWAYS_INLINE void add(Scene& sc, const In& in, const Out& o) {
		Real v[n];
		bool has[n];
		K::energies(in, o, v, has);
		for (int j = 0; j < n; j++)
			if (has[j]) sc.energy->addDeferrable(K::energyTerms[j].name, v[j], K::energyTerms[j].reset, slot[j]);
	}
};

// ---------- the geometry kinds: how the bodies of a contact are read and its ScGeom updated ----------
namespace fused {
	using SphereArrays = FusedKernel::SphereArrays;

	// two spheres, both in the arrays (Ig2_Sphere_Sphere_ScGeom::updateSpheres on an existing contact)
	struct SphereSphere {
		using Ig2                    = Ig2_Sphere_Sphere_ScGeom;
		using Geom                   = ScGeom;
		static constexpr bool batch  = true;  // (four at a time below)
		static bool           fusable(const Ig2& f) { return f.avoidGranularRatcheting; }
		static YADE_ALWAYS_INLINE void update(ContactGeom<Real>& c, const Ig2& f, const SphereArrays& a, Body::id_t id1, Body::id_t id2, const ScGeom& g) {
			updateShifted(c, f, a, id1, id2, g, NoShift {});
		}
		// (#2 at its image s: a contact crossing the periodic cell)
		template <class Shift>
		static YADE_ALWAYS_INLINE void updateShifted(ContactGeom<Real>& c, const Ig2&, const SphereArrays& a, Body::id_t id1, Body::id_t id2, const ScGeom& g,
		                                             const Shift& s) {
			const FusedKernel::PosRad &p1 = a.pr[id1], &p2 = a.pr[id2];
			const FusedKernel::VelAng &v1 = a.va[id1], &v2 = a.va[id2];
			setBodies(c, S3(p1.pos), S3(v1.vel), S3(v1.angVel), S3(p2.pos), S3(v2.vel), S3(v2.angVel), s);
			c.dt = a.dt;
			sphereSphereGeom(c, p1.rad, p2.rad);
			contactIncrements(c, S3(g.normal), true);
		}
		// what the Ig2 does after the ScGeom part is stored (nothing here)
		static YADE_ALWAYS_INLINE void finish(Geom&, const Ig2&, const SphereArrays&, Body::id_t, Body::id_t) { }
	};
	// a wall (#1, read from its objects: a few bodies, in cache) and a sphere (Ig2_Wall_Sphere_ScGeom::update)
	struct WallSphere {
		using Ig2                   = Ig2_Wall_Sphere_ScGeom;
		using Geom                  = ScGeom;
		static constexpr bool batch = false;
		static bool           fusable(const Ig2& f) { return f.noRatch; }
		static YADE_ALWAYS_INLINE void update(ContactGeom<Real>& c, const Ig2& f, const SphereArrays& a, Body::id_t id1, Body::id_t id2, const ScGeom& g) {
			updateShifted(c, f, a, id1, id2, g, NoShift {});
		}
		template <class Shift>
		static YADE_ALWAYS_INLINE void updateShifted(ContactGeom<Real>& c, const Ig2& f, const SphereArrays& a, Body::id_t id1, Body::id_t id2, const ScGeom& g,
		                                             const Shift& s) {
			const Body&                 wb = *a.bodies[id1];
			const Wall&                 w  = static_cast<const Wall&>(*wb.shape);
			const State&                s1 = *wb.state;
			const FusedKernel::PosRad&  p2 = a.pr[id2];
			const FusedKernel::VelAng&  v2 = a.va[id2];
			const int                   ax = w.axis;
			const Real                  r  = p2.rad;
			const Real dist = shiftedCoord(p2.pos[ax], ax, s) - s1.pos[ax];
			const Real side = w.sense == 0 ? (g.normal[ax] >= 0 ? Real(1) : Real(-1)) : Real(w.sense);  // (an existing contact)
			setBodies(c, S3(s1.pos), S3(s1.vel), S3(s1.angVel), S3(p2.pos), S3(v2.vel), S3(v2.angVel), s);
			c.dt = a.dt;
			wallSphereGeom(c, ax, side, dist, r, f.hertzian ? Real(1e8) * r : r);
			contactIncrements(c, S3(g.normal), true);
		}
		static YADE_ALWAYS_INLINE void finish(Geom&, const Ig2&, const SphereArrays&, Body::id_t, Body::id_t) { }
	};

	// ScGeom's rows, from its normal on: normal, contactPoint, refR1, refR2, penetrationDepth, shearInc, twist_axis,
	// orthonormal_axis (the batch stores them by fours)
	struct ScGeomRows {
		static constexpr int cp = YADE_ROW_OFFSET(ScGeom, normal, contactPoint), r1 = YADE_ROW_OFFSET(ScGeom, normal, refR1),
		                     r2 = YADE_ROW_OFFSET(ScGeom, normal, refR2), un = YADE_ROW_OFFSET(ScGeom, normal, penetrationDepth),
		                     shearInc = YADE_ROW_OFFSET(ScGeom, normal, shearInc), twist = YADE_ROW_OFFSET(ScGeom, normal, twist_axis),
		                     orth = YADE_ROW_OFFSET(ScGeom, normal, orthonormal_axis);
		static_assert(cp == 3 && r1 == 6 && r2 == 7 && un == 8 && shearInc == 9 && twist == 12 && orth == 15,
		              "ScGeom's fields from normal to orthonormal_axis must be contiguous Reals in this order (the batch kernel's rows)");
	};
	static_assert(sizeof(FusedKernel::PosRad) == 4 * sizeof(Real) && sizeof(Vector3r) == 3 * sizeof(Real) && sizeof(FusedKernel::VelAng) == 8 * sizeof(Real),
	              "the kinematic arrays' entries must be rows of Reals: pos, rad; vel, angVel");

	// one contact: the geometry, the law, the stores, the energies, the forces
	template <class K, class = void> struct PrefetchRows : std::integral_constant<int, 0> { };
	template <class K> struct PrefetchRows<K, std::void_t<decltype(K::prefetchRows)>> : std::integral_constant<int, K::prefetchRows> { };
	// the cache lines of n Reals from p, asked for writing
	YADE_ALWAYS_INLINE void prefetchReals(const double* p, int n) {
		const char* b = reinterpret_cast<const char*>(p);
		for (int o = 0; o < n * int(sizeof(double)); o += 64)
			__builtin_prefetch(b + o, 1);
		__builtin_prefetch(b + n * sizeof(double) - 1, 1);
	}
	// (a law that reads values of the bodies beyond the arrays gives `bodies`)
	template <class K, class = void> struct ReadsBodies : std::false_type { };
	template <class K>
	struct ReadsBodies<K, std::void_t<decltype(K::bodies(std::declval<typename K::template In<Real>&>(), std::declval<const SphereArrays&>(),
	                                                     static_cast<const Body::id_t*>(nullptr), static_cast<const Body::id_t*>(nullptr)))>>
	        : std::true_type { };

	template <class K, class = void> struct HasRare : std::false_type { };
	template <class K> struct HasRare<K, std::void_t<decltype(K::rareLanes)>> : std::bool_constant<K::rareLanes> { };
	template <class K, class = void> struct StoresGeom : std::false_type { };
	template <class K> struct StoresGeom<K, std::void_t<decltype(K::storesGeom)>> : std::bool_constant<K::storesGeom> { };
	template <class Geo, class = void> struct HasExtra : std::false_type { };
	template <class Geo> struct HasExtra<Geo, std::void_t<typename Geo::template Extra<Real>>> : std::true_type { };
	// whether the batch fetches the rest of long geometry and physics objects itself (both longer than the walk's
	// prefetch, a law with rare lanes)
	template <class Geo, class K> struct PrefetchSpans : std::bool_constant<HasRare<K>::value && (sizeof(typename Geo::Geom) > 192 || sizeof(typename K::Phys) > 128)> { };
	struct NoExtra { };
	// the geometry kind's extra values of four contacts (NoExtra without), made in place
#if defined(YADE_AVX2_CLONES)
	template <class Geo>
	YADE_ALWAYS_INLINE YADE_TARGET_AVX2 auto extraOf4(IGeomFunctor& ig2, const Rows<Lanes>& G, const SphereArrays& a, InteractionContainer::Hot* const* h,
	                                                   const ContactGeom<Lanes>& c) {
		if constexpr (HasExtra<Geo>::value) return Geo::finish4(static_cast<const typename Geo::Ig2&>(ig2), G, a, h, c);
		else return NoExtra {};
	}
#endif
	template <class Geo, class Geom, class Ig2>
	YADE_ALWAYS_INLINE auto extraOf(const Geom& g, const Ig2& f2, const SphereArrays& a, Body::id_t id1, Body::id_t id2) {
		if constexpr (HasExtra<Geo>::value) return Geo::extra(g, f2, a, id1, id2);
		else return NoExtra {};
	}
	// the law's formulas on a contact, with the geometry kind's extra values when it has them
	template <class Geo, class K, class T, class M, class In, class X>
	YADE_ALWAYS_INLINE auto computeOf(const typename K::Law& L, const In& in, const ContactGeom<T>& c, const X& x) {
		if constexpr (HasExtra<Geo>::value) return K::template compute<T, M>(L, in, c, x);
		else return K::template compute<T, M>(L, in, c);
	}

	// (a geometry kind that can take #2 at its periodic image: updateShifted; a law whose rare contacts go to its own
	// code, which reads the bodies' states, cannot)
	template <class Geo, class = void> struct Shiftable : std::false_type { };
	template <class Geo>
	struct Shiftable<Geo, std::void_t<decltype(&Geo::template updateShifted<CellShift<Real>>)>> : std::true_type { };

	template <class Geo, class K, bool energy, class Shift = NoShift>
	YADE_ALWAYS_INLINE bool runOne(IGeomFunctor& ig2, LawFunctor& law, const SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& ig, IPhys& ip,
	                               const Shift& s = {}) {
		using Geom            = typename Geo::Geom;
		Geom&                  g  = static_cast<Geom&>(ig);
		const auto&            f2 = static_cast<const typename Geo::Ig2&>(ig2);
		ContactGeom<Real>      c;
		if constexpr (std::is_same_v<Shift, NoShift>) Geo::update(c, f2, a, id1, id2, g);
		else Geo::updateShifted(c, f2, a, id1, id2, g, s);
		g.store(c);
		Geo::finish(g, f2, a, id1, id2);
		const typename K::Law& L = static_cast<const typename K::Law&>(law);
		typename K::Phys&      ph = static_cast<typename K::Phys&>(ip);
		const Rows<Real>       p { K::base(ph) };
		auto                   in = K::load(p);
		if constexpr (ReadsBodies<K>::value) K::bodies(in, a, &id1, &id2);
		const auto x = extraOf<Geo>(g, f2, a, id1, id2);
		const auto o = computeOf<Geo, K, Real, bool>(L, in, c, x);
		if constexpr (HasRare<K>::value)
			if (o.rare) return K::applyRare(static_cast<typename K::Law&>(law), g, ph, a, id1, id2);
		if (o.gone) return false;
		K::store(p, in, o);
		if constexpr (StoresGeom<K>::value) K::storeGeom(Rows<Real> { g.normal.data() }, in, o);
		if (energy) EnergySlots<K>::add(*L.scene, in, o);
		addTo(a.force[id1], o.f);
		subFrom(a.force[id2], o.f);
		addTo(a.torque[id1], o.t1);
		addTo(a.torque[id2], o.t2);
		return true;
	}

#if defined(YADE_AVX2_CLONES)
	// v += x (sub: v -= x) for the first three lanes of x
	template <bool sub> YADE_ALWAYS_INLINE YADE_TARGET_AVX2 void add3(Vector3r& v, Lanes x) {
		double*       p  = v.data();
		const __m128d lo = _mm_loadu_pd(p), xl = _mm256_castpd256_pd128(x), xh = _mm256_extractf128_pd(x, 1);
		_mm_storeu_pd(p, sub ? _mm_sub_pd(lo, xl) : _mm_add_pd(lo, xl));
		_mm_store_sd(p + 2, sub ? _mm_sub_sd(_mm_load_sd(p + 2), xh) : _mm_add_sd(_mm_load_sd(p + 2), xh));
	}
	// Four contacts of two spheres at once: runOne's operations with the four in the lanes (the same roundings in each
	// lane: bit-identical), in an order that keeps few values alive at a time (16 registers): the geometry is stored as
	// soon as known; then the law; then, contact after contact in their order, the energies and the forces.
	template <class Geo, class K, bool energy>
	YADE_ALWAYS_INLINE YADE_TARGET_AVX2 unsigned runFour(IGeomFunctor& ig2, LawFunctor& law, const SphereArrays& a, InteractionContainer::Hot* const* h) {
		using R               = ScGeomRows;
		const typename K::Law& L = static_cast<const typename K::Law&>(law);
		Rows<Lanes>           G, P;
		const double *        X1[4], *X2[4], *V1[4], *V2[4];  // the bodies' positions (then radius), velocities (then angular)
#pragma GCC unroll 4
		for (int k = 0; k < 4; k++) {
			G.p[k] = static_cast<ScGeom*>(h[k]->geom)->normal.data(), P.p[k] = K::base(*static_cast<typename K::Phys*>(h[k]->phys));
			X1[k] = a.pr[h[k]->id1].pos.data(), X2[k] = a.pr[h[k]->id2].pos.data();
			V1[k] = a.va[h[k]->id1].vel.data(), V2[k] = a.va[h[k]->id2].vel.data();
		}
		if constexpr (PrefetchRows<K>::value > 0)
			for (int k = 0; k < 4; k++)
				prefetchReals(G.p[k], R::orth + 3), prefetchReals(P.p[k], PrefetchRows<K>::value);
		// (rows longer than what the walk fetched ahead, two cache lines of the physics and three of the geometry from
		// their objects' start: the rest now, while the geometry is computed)
		if constexpr (PrefetchSpans<Geo, K>::value) {
#pragma GCC unroll 4
			for (int k = 0; k < 4; k++) {
				const char* gp = reinterpret_cast<const char*>(h[k]->geom);
				const char* pp = reinterpret_cast<const char*>(h[k]->phys);
				// (the lines of the objects beyond the first 192 and 128 bytes; fixed offsets, the objects of a contact
				// being in one allocation aligned to a line, Fused::pack)
				for (int b = 192; b < int(sizeof(typename Geo::Geom)); b += 64)
					__builtin_prefetch(gp + b, 1);
				for (int b = 128; b < int(sizeof(typename K::Phys)); b += 64)
					__builtin_prefetch(pp + b, 1);
			}
			if constexpr (HasExtra<Geo>::value) Geo::prefetch4(static_cast<const typename Geo::Ig2&>(ig2), a, h);
		}
		ContactGeom<Lanes> c;
		Lanes              r1, r2, unused;
		V3<Lanes>          n0;
		load4(X1, 0, c.x1.x, c.x1.y, c.x1.z, r1), load4(X2, 0, c.x2.x, c.x2.y, c.x2.z, r2);
		c.x2 = shiftedPos(c.x2, NoShift {});
		c.dt = splat<Lanes>(a.dt);
		sphereSphereGeom(c, r1, r2);
		G.get4(0, n0.x, n0.y, n0.z, unused);
		c.orth = orthOf(n0, c.n);
		G.put4(0, c.n.x, c.n.y, c.n.z, c.contactPoint.x);
		G.put4(4, c.contactPoint.y, c.contactPoint.z, r1, r2);
		load4(V1, 2, unused, c.w1.x, c.w1.y, c.w1.z), load4(V2, 2, unused, c.w2.x, c.w2.y, c.w2.z);
		c.twist = twistOf(c.n, c.w1 + c.w2, c.dt);
		G.put4(R::twist, c.twist.x, c.twist.y, c.twist.z, c.orth.x);
		G.put2(R::orth + 1, c.orth.y, c.orth.z);
		load4(V1, 0, c.v1.x, c.v1.y, c.v1.z, unused), load4(V2, 0, c.v2.x, c.v2.y, c.v2.z, unused);
		c.shearInc = shearIncOf(c.n, incidentVel(c, true), c.dt);
		G.put4(R::un, c.un, c.shearInc.x, c.shearInc.y, c.shearInc.z);
		auto in = K::load(P);
		if constexpr (ReadsBodies<K>::value) {
			Body::id_t i1[4], i2[4];
			for (int k = 0; k < 4; k++)
				i1[k] = h[k]->id1, i2[k] = h[k]->id2;
			K::bodies(in, a, i1, i2);
		}
		const auto x = extraOf4<Geo>(ig2, G, a, h, c);
		const auto o = computeOf<Geo, K, Lanes, LanesMask>(L, in, c, x);
		// the contacts left to the law's scalar code (K::rareLanes): their stores go to a scratch row, their physics
		// stays as it was for applyRare below
		unsigned rare = 0;
		if constexpr (HasRare<K>::value) {
			alignas(32) Real scratch[2][64];
			static_assert(K::span <= 64 && (!StoresGeom<K>::value || K::geomSpan <= 64), "the scratch rows are too short");
			rare = laneBits(o.rare);
			Rows<Lanes> PS = P, GS = G;
			for (int k = 0; k < 4; k++)
				if (rare & (1u << k)) PS.p[k] = scratch[0], GS.p[k] = scratch[1];
			K::store(PS, in, o);
			if constexpr (StoresGeom<K>::value) K::storeGeom(GS, in, o);
		} else {
			K::store(P, in, o);
			if constexpr (StoresGeom<K>::value) K::storeGeom(G, in, o);
		}
		// the forces, per contact
		Lanes f[4] = { o.f.x, o.f.y, o.f.z, unused }, t1[4] = { o.t1.x, o.t1.y, o.t1.z, unused }, t2[4] = { o.t2.x, o.t2.y, o.t2.z, unused };
		transpose4(f[0], f[1], f[2], f[3]), transpose4(t1[0], t1[1], t1[2], t1[3]), transpose4(t2[0], t2[1], t2[2], t2[3]);
		constexpr int  nE = EnergySlots<K>::n;
		Lanes          ev[nE];
		LanesMask      eh[nE];
		Real*          sum[nE];
		EnergyTracker* E = energy ? L.scene->energy.get() : nullptr;
		if (energy) {
			K::energies(in, o, ev, eh);
			for (int j = 0; j < nE; j++)
				sum[j] = E->deferredSum(EnergySlots<K>::slot[j]);
		}
		unsigned gone = 0;
#pragma GCC unroll 4
		for (int k = 0; k < 4; k++) {
			if constexpr (HasRare<K>::value)
				if (rare & (1u << k)) {
					// (in its place among the four: its forces and energies are added in the order of the table)
					if (!K::applyRare(static_cast<typename K::Law&>(law), *static_cast<typename Geo::Geom*>(h[k]->geom), *static_cast<typename K::Phys*>(h[k]->phys), a,
					                  h[k]->id1, h[k]->id2))
						gone |= 1u << k;
					if (energy)
						for (int i = 0; i < nE; i++)
							sum[i] = E->deferredSum(EnergySlots<K>::slot[i]);
					continue;
				}
			if (o.gone[k]) {
				gone |= 1u << k;
				continue;
			}
			if (energy)
				// (one contact after the other, into this thread's deferred sums directly where they exist: a new
				// energy's first add may move them)
				for (int j = 0; j < nE; j++) {
					if (!eh[j][k]) continue;
					if (sum[j]) *sum[j] += ev[j][k];
					else {
						E->addDeferrable(K::energyTerms[j].name, ev[j][k], K::energyTerms[j].reset, EnergySlots<K>::slot[j]);
						for (int i = 0; i < nE; i++)
							sum[i] = E->deferredSum(EnergySlots<K>::slot[i]);
					}
				}
			add3<false>(a.force[h[k]->id1], f[k]), add3<true>(a.force[h[k]->id2], f[k]);
			add3<false>(a.torque[h[k]->id1], t1[k]), add3<false>(a.torque[h[k]->id2], t2[k]);
		}
		return gone;
	}
#endif

	// the kernels of one row, and the row
	template <class Geo, class K> struct Fused {
		template <bool energy>
		static bool one(IGeomFunctor& ig2, LawFunctor& law, const SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& g, IPhys& p) {
			return runOne<Geo, K, energy>(ig2, law, a, id1, id2, g, p);
		}
#if defined(YADE_AVX2_CLONES)
		template <bool energy>
		YADE_TARGET_AVX2 static bool oneAvx2(IGeomFunctor& ig2, LawFunctor& law, const SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& g, IPhys& p) {
			return runOne<Geo, K, energy>(ig2, law, a, id1, id2, g, p);
		}
		template <bool energy> YADE_TARGET_AVX2 static unsigned fourAvx2(IGeomFunctor& ig2, LawFunctor& law, const SphereArrays& a, InteractionContainer::Hot* const* c) {
			return runFour<Geo, K, energy>(ig2, law, a, c);
		}
#endif
		// a contact crossing the periodic cell (the shift made a CellShift; what one() does, with #2 at its image)
		template <bool energy>
		static bool oneShifted(IGeomFunctor& ig2, LawFunctor& law, const SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& g, IPhys& p,
		                       const FusedKernel::Shift& s) {
			return runOne<Geo, K, energy>(ig2, law, a, id1, id2, g, p, CellShift<Real> { S3(s.dx), S3(s.dv) });
		}
#if defined(YADE_AVX2_CLONES)
		template <bool energy>
		YADE_TARGET_AVX2 static bool oneShiftedAvx2(IGeomFunctor& ig2, LawFunctor& law, const SphereArrays& a, Body::id_t id1, Body::id_t id2, IGeom& g, IPhys& p,
		                                            const FusedKernel::Shift& s) {
			return runOne<Geo, K, energy>(ig2, law, a, id1, id2, g, p, CellShift<Real> { S3(s.dx), S3(s.dv) });
		}
#endif
		static FusedKernel::ShiftedKernel shifted(FusedKernel::Kernel s) {
			if constexpr (Shiftable<Geo>::value && !HasRare<K>::value) {
#if defined(YADE_AVX2_CLONES)
				if (s == &oneAvx2<false>) return &oneShiftedAvx2<false>;
				if (s == &oneAvx2<true>) return &oneShiftedAvx2<true>;
#endif
				if (s == &one<false>) return &oneShifted<false>;
				if (s == &one<true>) return &oneShifted<true>;
			}
			(void)s;
			return nullptr;
		}
		static FusedKernel::Kernel step(const IGeomFunctor& ig2, const LawFunctor& law, bool energy) {
			if (!Geo::fusable(static_cast<const typename Geo::Ig2&>(ig2)) || !K::fusable(static_cast<const typename K::Law&>(law))) return nullptr;
#if defined(YADE_AVX2_CLONES)
			if (useAvx2()) return energy ? &oneAvx2<true> : &oneAvx2<false>;
#endif
			return energy ? &one<true> : &one<false>;
		}
		static FusedKernel::BatchKernel batch(FusedKernel::Kernel s) {
#if defined(YADE_AVX2_CLONES)
			if constexpr (Geo::batch) {
				if (s == &oneAvx2<false>) return &fourAvx2<false>;
				if (s == &oneAvx2<true>) return &fourAvx2<true>;
			}
#endif
			(void)s;
			return nullptr;
		}
		// the geometry and the physics in one allocation, aligned to a cache line (the kernel reads and writes both)
		static void pack(Interaction& I) {
			using Geom = typename Geo::Geom;
			struct alignas(64) Pair {
				Geom               g;
				typename K::Phys   p;
			};
			if (I.geom.use_count() != 1 || I.phys.use_count() != 1 || &I.geom->classInfo() != &Geom::staticClassInfo() ||
			    &I.phys->classInfo() != &K::Phys::staticClassInfo())
				return;
			auto pair = std::make_shared<Pair>(Pair { static_cast<const Geom&>(*I.geom), static_cast<const typename K::Phys&>(*I.phys) });
			I.geom    = std::shared_ptr<IGeom>(pair, &pair->g);
			I.phys    = std::shared_ptr<IPhys>(pair, &pair->p);
		}
		static FusedKernel* row() {
			static FusedKernel r;
			r.ig2 = &Geo::Ig2::staticClassInfo(), r.geom = &Geo::Geom::staticClassInfo(), r.phys = &K::Phys::staticClassInfo();
			r.law = &K::Law::staticClassInfo();
			r.step = &step, r.batch = &batch, r.pack = &pack, r.shifted = &shifted;
			return &r;
		}
	};
}  // namespace fused

#define YADE_FUSED_CAT2(a, b) a##b
#define YADE_FUSED_CAT(a, b) YADE_FUSED_CAT2(a, b)
// one row of the fused kernels' table: geometry kind (fused::SphereSphere, fused::WallSphere) and a law's kernel
#define YADE_FUSED_KERNEL(Kind, LawKernel)                                                                                                             \
	static const bool YADE_FUSED_CAT(yadeFusedRow, __LINE__) = (FusedKernel::add(fused::Fused<Kind, LawKernel>::row()), true);

}  // namespace yade
