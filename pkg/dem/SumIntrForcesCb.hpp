// SumIntrForcesCb (documentation §2.3.12): the callback summing the magnitudes of the interactions' forces.
#pragma once

#include "pkg/common/Callbacks.hpp"

namespace yade {

class SumIntrForcesCb : public IntrCallback {
public:
	YADE_CLASS_BASE_DOC_ATTRS(SumIntrForcesCb, IntrCallback, "Callback summing magnitudes of forces over all interactions. :yref:`IPhys` of interactions must derive from :yref:`NormShearPhys` (responsability fo the user).\n\nThe magnitude of an interaction's force is that of its normal plus shear force; interactions of other physics are not counted.",
	        ((Real, force, 0, Attr::readonly | Attr::noSave, "Sum of the magnitudes of the forces (normal plus shear) of the real interactions in the last step of the loop. |yupdate|"))
	        ((int, numIntr, 0, Attr::readonly | Attr::noSave, "Number of interactions summed in :yref:`force<SumIntrForcesCb.force>`. |yupdate|")));
	FuncPtr     stepInit() override;
	static void go(IntrCallback* cb, Interaction* I);
};

}  // namespace yade
