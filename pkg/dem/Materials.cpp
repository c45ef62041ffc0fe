#include "pkg/dem/Materials.hpp"

namespace yade {
YADE_PLUGIN(ElastMat)
YADE_PLUGIN(FrictMat)
}  // namespace yade
