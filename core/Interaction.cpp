#include "core/Interaction.hpp"
#include "core/Kinematics.hpp"

namespace yade {
YADE_PLUGIN(IGeom)
YADE_PLUGIN(IPhys)
YADE_PLUGIN(Interaction)
std::atomic<unsigned long> Interaction::edits { 0 };
std::atomic<unsigned long> SphereKinematics::edits { 0 };
}  // namespace yade
