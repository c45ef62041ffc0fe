#include "core/Engine.hpp"

namespace yade {

void TimingDeltas::add(const char* label, long long nsec, long long count) {
#pragma omp critical(yadeTimingDeltas)
	{
		Entry* e = nullptr;
		for (auto& d : data)
			if (d.label == label) e = &d;
		if (!e) {
			data.push_back(Entry { label, 0, 0 });
			e = &data.back();
		}
		e->nsec += nsec;
		e->count += count;
	}
}
YADE_PLUGIN(TimingDeltas)
YADE_PLUGIN(Engine)
YADE_PLUGIN(GlobalEngine)
YADE_PLUGIN(PartialEngine)
YADE_ABSTRACT(Functor)
}  // namespace yade
