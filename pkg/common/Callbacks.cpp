#include "pkg/common/Callbacks.hpp"
#include "pkg/common/Engines.hpp"

namespace yade {

YADE_ABSTRACT(IntrCallback)

std::vector<std::pair<IntrCallback*, IntrCallback::FuncPtr>> InteractionLoop::callbacksInit() {
	std::vector<std::pair<IntrCallback*, IntrCallback::FuncPtr>> r;
	for (const auto& c : callbacks)
		if (c)
			if (IntrCallback::FuncPtr f = c->stepInit()) r.emplace_back(c.get(), f);
	return r;
}

void InteractionLoop::callbacksRun(const std::vector<std::pair<IntrCallback*, IntrCallback::FuncPtr>>& cbs) {
	for (const auto& I : scene->interactions->interaction)
		if (I && I->isReal())
			for (const auto& c : cbs)
				c.second(c.first, I.get());
}

}  // namespace yade
