#include "pkg/common/FileGenerator.hpp"

namespace yade {

YADE_PLUGIN(FileGenerator)
YADE_PLUGIN(TriaxialTest)
YADE_PLUGIN(SimpleShear)

}  // namespace yade
