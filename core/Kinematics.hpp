// Contiguous copies of the spheres' kinematics, indexed by body id, shared by the per-step engines of one scene.
#pragma once

#include "lib/base/Math.hpp"

#include <atomic>
#include <vector>

namespace yade {

// The InteractionLoop rejects far sphere pairs and runs its fused kernels on these arrays instead of the Body, State and
// Shape objects. It fills them from the objects (the "gather"), unless NewtonIntegrator wrote them while it moved the
// bodies in the previous step and nothing else can have changed a body since: every path that may change a body's
// state, shape or the set of bodies other than NewtonIntegrator bumps `edits` (Python attribute writes, the body
// container, engines that do not declare Engine::keepsKinematics), and the arrays are current while `stamp` equals it.
struct SphereKinematics {
	// (position and radius together, as the rejection of potential pairs reads them: one cache line per two bodies)
	struct alignas(4 * sizeof(Real)) PosRad {
		Vector3r pos;
		Real     rad;  // negative: not a sphere (the entry is not kept up to date)
	};
	struct alignas(8 * sizeof(Real)) VelAng {
		Vector3r vel, angVel;
	};
	std::vector<PosRad> pr;
	std::vector<VelAng> va;
	static std::atomic<unsigned long> edits;
	static void                       bump() { edits.fetch_add(1, std::memory_order_relaxed); }
	unsigned long                     stamp = ~0ul;
	bool current(size_t nBodies) const { return stamp == edits.load(std::memory_order_relaxed) && pr.size() == nBodies; }
	void invalidate() { stamp = ~0ul; }
	// Sum over all writes of twice the largest motion of a body (displacement plus what a change of radius adds to
	// the reach): a potential pair whose gap was g when this sum was A cannot touch before it exceeds A+g
	// (InteractionContainer::Hot::until). Kahan-compensated: it runs for millions of steps.
	double approach = 0, approachLost = 0;
	long   approachRestarts = 0;  // (times the sum started again from zero, after a non-finite motion)
	void   addMotion(double maxDisp) {
                const double y = 2 * maxDisp - approachLost, t = approach + y;
                approachLost = (t - approach) - y;
                approach     = t;
	}
};

}  // namespace yade
