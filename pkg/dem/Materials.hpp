// Elastic and frictional materials.
#pragma once

#include "core/Body.hpp"

namespace yade {

class ElastMat : public Material {
public:
	YADE_CLASS_BASE_DOC_ATTRS(ElastMat, Material, "Purely elastic material. The material parameters may have different meanings depending on the :yref:`IPhysFunctor` used : true Young and Poisson in :yref:`Ip2_FrictMat_FrictMat_MindlinPhys`, or contact stiffnesses in :yref:`Ip2_FrictMat_FrictMat_FrictPhys`.",
	        ((Real, young, 1e9, 0, "elastic modulus [Pa]. It has different meanings depending on the Ip functor."))
	        ((Real, poisson, .25, 0, "Poisson's ratio or the ratio between shear and normal stiffness [-]. It has different meanings depending on the Ip functor.   ")));
};

class FrictMat : public ElastMat {
public:
	YADE_CLASS_BASE_DOC_ATTRS(FrictMat, ElastMat, "Elastic material with contact friction. See also :yref:`ElastMat`.",
	        ((Real, frictionAngle, .5, 0, "Contact friction angle (in radians). Hint : use 'radians(degreesValue)' in python scripts.")));
};

}  // namespace yade
