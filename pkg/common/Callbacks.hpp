// Callbacks of the contact loop (documentation §2.3.12): objects called for every real interaction after the
// InteractionLoop processed it.
#pragma once

#include "core/Interaction.hpp"
#include "core/Serializable.hpp"

namespace yade {

class IntrCallback : public Serializable {
public:
	// the function stepInit returns: called with the callback and each real interaction of the step
	using FuncPtr = void (*)(IntrCallback*, Interaction*);
	YADE_CLASS_BASE_DOC(IntrCallback, Serializable, "Abstract callback object which will be called for every (real) :yref:`Interaction` after the interaction has been processed by :yref:`InteractionLoop`.\n\nAt the beginning of the interaction loop, ``stepInit`` is called, initializing the object; it returns either ``NULL`` (to deactivate the callback during this time step) or pointer to function, which will then be passed (1) pointer to the callback object itself and (2) pointer to :yref:`Interaction`.\n\nThis functionality is accessible from python by passing 4th argument to :yref:`InteractionLoop` constructor, or by appending the callback object to :yref:`InteractionLoop::callbacks`.\n\nThe functions are called after the loop processed all interactions, one interaction after the other in the order of the container, from one thread.");
	virtual FuncPtr stepInit() { return nullptr; }
};

}  // namespace yade
