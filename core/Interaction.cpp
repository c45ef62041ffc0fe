#include "core/Interaction.hpp"

namespace yade {
YADE_PLUGIN(IGeom)
YADE_PLUGIN(IPhys)
YADE_PLUGIN(Interaction)
}  // namespace yade
