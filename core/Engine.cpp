#include "core/Engine.hpp"

namespace yade {
YADE_PLUGIN(TimingDeltas)
YADE_PLUGIN(Engine)
YADE_PLUGIN(GlobalEngine)
YADE_PLUGIN(PartialEngine)
YADE_ABSTRACT(Functor)
}  // namespace yade
