#include "pkg/common/OpenGLRenderer.hpp"

#include <algorithm>

namespace yade {

YADE_ABSTRACT(GlShapeFunctor)
YADE_ABSTRACT(GlStateFunctor)
YADE_ABSTRACT(GlBoundFunctor)
YADE_ABSTRACT(GlIGeomFunctor)
YADE_ABSTRACT(GlIPhysFunctor)
YADE_PLUGIN(Gl1_Box)
YADE_PLUGIN(Gl1_Cylinder)
YADE_PLUGIN(Gl1_ChainedCylinder)
YADE_PLUGIN(Gl1_Facet)
YADE_PLUGIN(Gl1_GridConnection)
YADE_PLUGIN(Gl1_PFacet)
YADE_PLUGIN(Gl1_Sphere)
YADE_PLUGIN(Gl1_Tetra)
YADE_PLUGIN(Gl1_Wall)
YADE_PLUGIN(Gl1_Aabb)
YADE_PLUGIN(Gl1_L3Geom)
YADE_PLUGIN(Gl1_L6Geom)
YADE_PLUGIN(Gl1_CpmPhys)
YADE_PLUGIN(Gl1_NormPhys)
YADE_PLUGIN(GlShapeDispatcher)
YADE_PLUGIN(GlStateDispatcher)
YADE_PLUGIN(GlBoundDispatcher)
YADE_PLUGIN(GlIGeomDispatcher)
YADE_PLUGIN(GlIPhysDispatcher)
YADE_PLUGIN(GlExtraDrawer)
YADE_PLUGIN(OpenGLRenderer)

namespace {
	template <class V> std::vector<std::pair<Functor*, std::vector<std::string>>> glTypesOf(const V& functors) {
		std::vector<std::pair<Functor*, std::vector<std::string>>> r;
		for (auto& f : functors)
			if (f) r.emplace_back(f.get(), f->argTypes());
		return r;
	}
}

#define YADE_GL_DISPATCHER_TYPES_(Klass) \
	std::vector<std::pair<Functor*, std::vector<std::string>>> Klass::functorTypes() const { return glTypesOf(functors); }
YADE_GL_DISPATCHER_TYPES_(GlShapeDispatcher)
YADE_GL_DISPATCHER_TYPES_(GlStateDispatcher)
YADE_GL_DISPATCHER_TYPES_(GlBoundDispatcher)
YADE_GL_DISPATCHER_TYPES_(GlIGeomDispatcher)
YADE_GL_DISPATCHER_TYPES_(GlIPhysDispatcher)
#undef YADE_GL_DISPATCHER_TYPES_

void OpenGLRenderer::hideBody(int id) {
	if (id < 0) throw std::out_of_range("OpenGLRenderer.hideBody: invalid body id " + std::to_string(id) + ".");
	auto it = std::lower_bound(hiddenBodies.begin(), hiddenBodies.end(), id);
	if (it == hiddenBodies.end() || *it != id) hiddenBodies.insert(it, id);
}
void OpenGLRenderer::showBody(int id) {
	if (id < 0) throw std::out_of_range("OpenGLRenderer.showBody: invalid body id " + std::to_string(id) + ".");
	auto it = std::lower_bound(hiddenBodies.begin(), hiddenBodies.end(), id);
	if (it != hiddenBodies.end() && *it == id) hiddenBodies.erase(it);
}
bool OpenGLRenderer::isHidden(int id) const { return std::binary_search(hiddenBodies.begin(), hiddenBodies.end(), id); }

}  // namespace yade
