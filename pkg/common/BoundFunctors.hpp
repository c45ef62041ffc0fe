// Bo1 functors: axis-aligned bounding boxes of the basic shapes.
#pragma once

#include "core/Dispatching.hpp"

namespace yade {

class Bo1_Sphere_Aabb : public BoundFunctor {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Bo1_Sphere_Aabb, BoundFunctor, "Functor creating :yref:`Aabb` from :yref:`Sphere`.",
	        ((Real, aabbEnlargeFactor, -1, 0, "Relative enlargement of the bounding box; deactivated if negative.\n\n.. note::\n\tThis attribute is used to create distant interaction, but is only meaningful with an :yref:`IGeomFunctor` which will not simply discard such interactions: :yref:`Ig2_Sphere_Sphere_ScGeom::interactionDetectionFactor` should have the same value as :yref:`aabbEnlargeFactor<Bo1_Sphere_Aabb::aabbEnlargeFactor>`.")));
	std::vector<std::string> argTypes() const override { return { "Sphere" }; }
	void                     go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) override;
};

class Bo1_Facet_Aabb : public BoundFunctor {
public:
	YADE_CLASS_BASE_DOC(Bo1_Facet_Aabb, BoundFunctor, "Creates/updates an :yref:`Aabb` of a :yref:`Facet`.");
	std::vector<std::string> argTypes() const override { return { "Facet" }; }
	void                     go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) override;
};

class Bo1_Wall_Aabb : public BoundFunctor {
public:
	YADE_CLASS_BASE_DOC(Bo1_Wall_Aabb, BoundFunctor, "Creates/updates an :yref:`Aabb` of a :yref:`Wall`");
	std::vector<std::string> argTypes() const override { return { "Wall" }; }
	void                     go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) override;
};

class Bo1_Box_Aabb : public BoundFunctor {
public:
	YADE_CLASS_BASE_DOC(Bo1_Box_Aabb, BoundFunctor, "Create/update an :yref:`Aabb` of a :yref:`Box`.");
	std::vector<std::string> argTypes() const override { return { "Box" }; }
	void                     go(const Shape& shape, std::shared_ptr<Bound>& bound, const State& state, Real sweep) override;
};

}  // namespace yade
