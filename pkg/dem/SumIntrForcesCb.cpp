#include "pkg/dem/SumIntrForcesCb.hpp"
#include "pkg/dem/FrictPhys.hpp"

namespace yade {

YADE_PLUGIN(SumIntrForcesCb)

IntrCallback::FuncPtr SumIntrForcesCb::stepInit() {
	force   = 0;
	numIntr = 0;
	return &SumIntrForcesCb::go;
}

void SumIntrForcesCb::go(IntrCallback* cb, Interaction* I) {
	auto* self = static_cast<SumIntrForcesCb*>(cb);
	if (const auto* p = dynamic_cast<const NormShearPhys*>(I->phys.get())) {
		self->force += (p->normalForce + p->shearForce).norm();
		self->numIntr++;
	}
}

}  // namespace yade
