// Python side of the boundary controllers: TriaxialStressController's stress(id) and its computed properties
// (boxVolume, porosity, strain, ...), the deprecated engines' setContactProperties.
#include "pkg/dem/Triaxial.hpp"
#include "py/pySerializable.hpp"

namespace yade { namespace py {

namespace {
	using TSC = TriaxialStressController;
	Vector3r tscStress(TSC& t, int id) { return t.stress(id); }
	double   tscBoxVolume(const TSC& t) { return static_cast<double>(t.boxVolume()); }
	double   tscParticlesVolume(const TSC& t) { return static_cast<double>(t.particlesVolume()); }
	double   tscPorosity(const TSC& t) { return static_cast<double>(t.porosity()); }
	Vector3r tscStrain(const TSC& t) { return t.strainVec; }
	Vector3r tscStrainRate(const TSC& t) { return t.strainRateVec; }
	template <int k> double tscMaxVel(const TSC& t) { return static_cast<double>(t.maxVel[k]); }
	template <class E> void setContactProperties(E& e, double frictionDegree) {
		e.scene = &accessedScene();
		e.setContactProperties(frictionDegree);
	}
}

void exposeControllers() {
	using bp::arg;
	using bp::make_function;
	SerConverters<TSC>::reg();
	SerConverters<TriaxialCompressionEngine>::reg();
	SerConverters<ThreeDTriaxialEngine>::reg();
	addMethod("TriaxialStressController", "stress", make_function(YADE_ACCESS(&tscStress), bp::default_call_policies(), (arg("self"), arg("id"))));
	bp::object none;
	addProperty("TriaxialStressController", "boxVolume", make_function(YADE_ACCESS(&tscBoxVolume)), none, "Total packing volume.");
	addProperty("TriaxialStressController", "particlesVolume", make_function(YADE_ACCESS(&tscParticlesVolume)), none, "Total volume of particles (clumps and :yref:`dynamic<Body.dynamic>` spheres). |ycomp|");
	addProperty("TriaxialStressController", "spheresVolume", make_function(YADE_ACCESS(&tscParticlesVolume)), none, "Shorthand for :yref:`TriaxialStressController::particlesVolume`");
	addProperty("TriaxialStressController", "porosity", make_function(YADE_ACCESS(&tscPorosity)), none, "Porosity of the packing, computed from :yref:`particlesVolume<TriaxialStressController::particlesVolume>` and :yref:`boxVolume<TriaxialStressController::boxVolume>`. |yupdate|");
	addProperty("TriaxialStressController", "strain", make_function(YADE_ACCESS(&tscStrain)), none, "Current strain in a vector (exx,eyy,ezz). The values reflect true (logarithmic) strain.");
	addProperty("TriaxialStressController", "strainRate", make_function(YADE_ACCESS(&tscStrainRate)), none, "Current strain rate in a vector d/dt(exx,eyy,ezz).");
	addProperty("TriaxialStressController", "max_vel1", make_function(YADE_ACCESS(&tscMaxVel<0>)), none, "see :yref:`TriaxialStressController::max_vel` |ycomp|");
	addProperty("TriaxialStressController", "max_vel2", make_function(YADE_ACCESS(&tscMaxVel<1>)), none, "see :yref:`TriaxialStressController::max_vel` |ycomp|");
	addProperty("TriaxialStressController", "max_vel3", make_function(YADE_ACCESS(&tscMaxVel<2>)), none, "see :yref:`TriaxialStressController::max_vel` |ycomp|");
	addMethod("TriaxialCompressionEngine", "setContactProperties", make_function(YADE_ACCESS(&setContactProperties<TriaxialCompressionEngine>), bp::default_call_policies(), (arg("self"), arg("frictionDegree"))));
	addMethod("ThreeDTriaxialEngine", "setContactProperties", make_function(YADE_ACCESS(&setContactProperties<ThreeDTriaxialEngine>), bp::default_call_policies(), (arg("self"), arg("frictionDegree"))));
}

}}  // namespace yade::py
