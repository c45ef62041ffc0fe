// The renderer's settings as data (§2.3.14 Rendering): OpenGLRenderer, the Gl1_* functors and their dispatchers, with
// the documented attributes and defaults, so that scripts which configure the view run. Nothing draws in this version.
// Most functor settings are static, as in the original: one value per class, set on the class or on any instance.
#pragma once

#include "core/Dispatching.hpp"

namespace yade {

// what the Gl functors accept (their `bases`), and what their dispatchers dispatch on
class GlFunctorTypes {
public:
	virtual ~GlFunctorTypes()                         = default;
	virtual std::vector<std::string> argTypes() const = 0;
};

// ---- functor families ----
class GlShapeFunctor : public Functor, public GlFunctorTypes {
public:
	YADE_CLASS_BASE_DOC(GlShapeFunctor, Functor, "Abstract functor for rendering :yref:`Shape` objects.");
	std::vector<std::string> argTypes() const override { return {}; }
};
class GlStateFunctor : public Functor, public GlFunctorTypes {
public:
	YADE_CLASS_BASE_DOC(GlStateFunctor, Functor, "Abstract functor for rendering :yref:`State` objects.");
	std::vector<std::string> argTypes() const override { return {}; }
};
class GlBoundFunctor : public Functor, public GlFunctorTypes {
public:
	YADE_CLASS_BASE_DOC(GlBoundFunctor, Functor, "Abstract functor for rendering :yref:`Bound` objects.");
	std::vector<std::string> argTypes() const override { return {}; }
};
class GlIGeomFunctor : public Functor, public GlFunctorTypes {
public:
	YADE_CLASS_BASE_DOC(GlIGeomFunctor, Functor, "Abstract functor for rendering :yref:`IGeom` objects.");
	std::vector<std::string> argTypes() const override { return {}; }
};
class GlIPhysFunctor : public Functor, public GlFunctorTypes {
public:
	YADE_CLASS_BASE_DOC(GlIPhysFunctor, Functor, "Abstract functor for rendering :yref:`IPhys` objects.");
	std::vector<std::string> argTypes() const override { return {}; }
};

#define YADE_GL_ARG_(T) \
	std::vector<std::string> argTypes() const override { return { T }; }

// ---- shapes ----
class Gl1_Box : public GlShapeFunctor {
public:
	YADE_CLASS_BASE_DOC(Gl1_Box, GlShapeFunctor, "Renders :yref:`Box` object");
	YADE_GL_ARG_("Box")
};

class Gl1_Cylinder : public GlShapeFunctor {
public:
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_Cylinder, GlShapeFunctor, "Renders :yref:`Cylinder` object",
	        ((bool, wire, false, 0, "Only show wireframe (controlled by ``glutSlices`` and ``glutStacks``."))
	        ((bool, glutNormalize, true, 0, "Fix normals for non-wire rendering"))
	        ((int, glutSlices, 8, 0, "Number of sphere slices."))
	        ((int, glutStacks, 4, 0, "Number of sphere stacks.")));
	YADE_GL_ARG_("Cylinder")
};

class Gl1_ChainedCylinder : public Gl1_Cylinder {
public:
	YADE_CLASS_BASE_DOC(Gl1_ChainedCylinder, Gl1_Cylinder, "Renders :yref:`ChainedCylinder` object including a shift for compensating flexion.");
	YADE_GL_ARG_("ChainedCylinder")
};

class Gl1_Facet : public GlShapeFunctor {
public:
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_Facet, GlShapeFunctor, "Renders :yref:`Facet` object",
	        ((bool, normals, false, 0, "In wire mode, render normals of facets and edges; facet's :yref:`colors<Shape::color>` are disregarded in that case.")));
	YADE_GL_ARG_("Facet")
};

class Gl1_GridConnection : public GlShapeFunctor {
public:
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_GridConnection, GlShapeFunctor, "Renders :yref:`Cylinder` object",
	        ((bool, wire, false, 0, "Only show wireframe (controlled by ``glutSlices`` and ``glutStacks``."))
	        ((bool, glutNormalize, true, 0, "Fix normals for non-wire rendering"))
	        ((int, glutSlices, 8, 0, "Number of cylinder slices."))
	        ((int, glutStacks, 4, 0, "Number of cylinder stacks.")));
	YADE_GL_ARG_("GridConnection")
};

class Gl1_PFacet : public GlShapeFunctor {
public:
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_PFacet, GlShapeFunctor, "Renders :yref:`Facet` object",
	        ((bool, wire, false, 0, "Only show wireframe (controlled by ``glutSlices`` and ``glutStacks``.")));
	YADE_GL_ARG_("PFacet")
};

class Gl1_Sphere : public GlShapeFunctor {
public:
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_Sphere, GlShapeFunctor, "Renders :yref:`Sphere` object",
	        ((Real, quality, 1.0, 0, "Change discretization level of spheres. quality>1 for better image quality, at the price of more cpu/gpu usage, 0<quality<1 for faster rendering. If mono-color spheres are displayed (:yref:`Gl1_Sphere::stripes` = False), quality mutiplies :yref:`Gl1_Sphere::glutSlices` and :yref:`Gl1_Sphere::glutStacks`. If striped spheres are displayed (:yref:`Gl1_Sphere::stripes` = True), only integer increments are meaningfull : quality=1 and quality=1.9 will give the same result, quality=2 will give finer result."))
	        ((bool, wire, false, 0, "Only show wireframe (controlled by ``glutSlices`` and ``glutStacks``."))
	        ((bool, stripes, false, 0, "In non-wire rendering, show stripes clearly showing particle rotation."))
	        ((bool, localSpecView, true, 0, "Compute specular light in local eye coordinate system."))
	        ((int, glutSlices, 12, 0, "Base number of sphere slices, multiplied by :yref:`Gl1_Sphere::quality` before use); not used with ``stripes`` (see `glut{Solid,Wire}Sphere reference <http://www.opengl.org/documentation/specs/glut/spec3/node81.html>`_)"))
	        ((int, glutStacks, 6, 0, "Base number of sphere stacks, multiplied by :yref:`Gl1_Sphere::quality` before use; not used with ``stripes`` (see `glut{Solid,Wire}Sphere reference <http://www.opengl.org/documentation/specs/glut/spec3/node81.html>`_)"))
	        ((bool, circleView, false, 0, "For 2D simulations : display tori instead of spheres, so they will appear like circles if the viewer is looking in the right direction. In this case, remember to disable perspective by pressing \"t\"-key in the viewer."))
	        ((Real, circleRelThickness, 0.2, 0, "If :yref:`Gl1_Sphere::circleView` is enabled, this is the torus diameter relative to the sphere radius (i.e. the circle relative thickness)."))
	        ((std::string, circleAllowedRotationAxis, "z", 0, "If :yref:`Gl1_Sphere::circleView` is enabled, this is the only axis ('x', 'y' or 'z') along which rotation is allowed for the 2D simulation. It allows right orientation of the tori to appear like circles in the viewer. For example, if circleAllowedRotationAxis='x' is set, blockedDOFs=\"YZ\" should also be set for all your particles.")));
	YADE_GL_ARG_("Sphere")
};

class Gl1_Tetra : public GlShapeFunctor {
public:
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_Tetra, GlShapeFunctor, "Renders :yref:`Tetra` object",
	        ((bool, wire, true, 0, "TODO")));
	YADE_GL_ARG_("Tetra")
};

class Gl1_Wall : public GlShapeFunctor {
public:
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_Wall, GlShapeFunctor, "Renders :yref:`Wall` object",
	        ((int, div, 20, 0, "Number of divisions of the wall inside visible scene part.")));
	YADE_GL_ARG_("Wall")
};

// ---- bounds ----
class Gl1_Aabb : public GlBoundFunctor {
public:
	YADE_CLASS_BASE_DOC(Gl1_Aabb, GlBoundFunctor, "Render Axis-aligned bounding box (:yref:`Aabb`).");
	YADE_GL_ARG_("Aabb")
};

// ---- interaction geometry ----
class Gl1_L3Geom : public GlIGeomFunctor {
public:
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_L3Geom, GlIGeomFunctor, "Render :yref:`L3Geom` geometry.",
	        ((bool, axesLabels, false, 0, "Whether to display labels for local axes (x,y,z)"))
	        ((Real, axesScale, 1., 0, "Scale local axes, their reference length being half of the minimum radius."))
	        ((Real, axesWd, 1., 0, "Width of axes lines, in pixels; not drawn if non-positive"))
	        ((Real, uPhiWd, 2., 0, "Width of lines for drawing displacements (and rotations for :yref:`L6Geom`); not drawn if non-positive."))
	        ((Real, uScale, 1., 0, "Scale local displacements (:yref:`u<L3Geom.u>` - :yref:`u0<L3Geom.u0>`); 1 means the true scale, 0 disables drawing local displacements; negative values are permissible.")));
	YADE_GL_ARG_("L3Geom")
};

class Gl1_L6Geom : public Gl1_L3Geom {
public:
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_L6Geom, Gl1_L3Geom, "Render :yref:`L6Geom` geometry.",
	        ((Real, phiScale, 1., 0, "Scale local rotations (:yref:`phi<L6Geom.phi>` - :yref:`phi0<L6Geom.phi0>`). The default scale is to draw $\\pi$ rotation with length equal to minimum radius.")));
	YADE_GL_ARG_("L6Geom")
};

// ---- interaction physics ----
class Gl1_CpmPhys : public GlIPhysFunctor {
public:
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_CpmPhys, GlIPhysFunctor, "Render :yref:`CpmPhys` objects of interactions.",
	        ((bool, contactLine, true, 0, "Show contact line"))
	        ((bool, dmgLabel, true, 0, "Numerically show contact damage parameter"))
	        ((bool, dmgPlane, false, 0, "[what is this?]"))
	        ((bool, epsT, false, 0, "Show shear strain"))
	        ((bool, epsTAxes, false, 0, "Show axes of shear plane"))
	        ((bool, normal, false, 0, "Show contact normal"))
	        ((Real, colorStrainRatio, -1, 0, "If positive, set the interaction (wire) color based on $\\varepsilon_N$ normalized by $\\varepsilon_0$ × `colorStrainRatio` ($\\varepsilon_0$ = :yref:`CpmPhys.epsCrackOnset` ). Otherwise, color based on the residual strength."))
	        ((bool, epsNLabel, false, 0, "Numerically show normal strain")));
	YADE_GL_ARG_("CpmPhys")
};

class Gl1_NormPhys : public GlIPhysFunctor {
public:
	YADE_CLASS_BASE_DOC_STATICATTRS(Gl1_NormPhys, GlIPhysFunctor, "Renders :yref:`NormPhys` objects as cylinders of which diameter and color depends on :yref:`NormPhys.normalForce` magnitude.",
	        ((Real, maxFn, 0, 0, "Value of :yref:`NormPhys.normalForce` corresponding to :yref:`maxRadius<Gl1_NormPhys.maxRadius>`. This value will be increased (but *not decreased* ) automatically."))
	        ((int, signFilter, 0, 0, "If non-zero, only display contacts with negative (-1) or positive (+1) normal forces; if zero, all contacts will be displayed."))
	        ((Real, refRadius, std::numeric_limits<Real>::infinity(), 0, "Reference (minimum) particle radius; used only if :yref:`maxRadius<Gl1_NormPhys.maxRadius>` is negative. This value will be decreased (but *not increased* ) automatically. |yupdate|"))
	        ((Real, maxRadius, -1, 0, "Cylinder radius corresponding to the maximum normal force. If negative, auto-updated :yref:`refRadius<Gl1_NormPhys.refRadius>` will be used instead."))
	        ((int, slices, 6, 0, "Number of sphere slices; (see `glutCylinder reference <http://www.opengl.org/sdk/docs/man/xhtml/gluCylinder.xml>`__)"))
	        ((int, stacks, 1, 0, "Number of sphere stacks; (see `glutCylinder reference <http://www.opengl.org/sdk/docs/man/xhtml/gluCylinder.xml>`__)"))
	        ((Real, maxWeakFn, std::numeric_limits<Real>::quiet_NaN(), 0, "Value that divides contacts by their normal force into the 'weak fabric' and 'strong fabric'. This value is set as side-effect by :yref:`utils.fabricTensor`."))
	        ((int, weakFilter, 0, 0, "If non-zero, only display contacts belonging to the 'weak' (-1) or 'strong' (+1) fabric."))
	        ((Real, weakScale, 1., 0, "If :yref:`maxWeakFn<Gl1_NormPhys.maxWeakFn>` is set, scale radius of the weak fabric by this amount (usually smaller than 1). If zero, 1 pixel line is displayed. Colors are not affected by this value.")));
	YADE_GL_ARG_("NormPhys")
};

#undef YADE_GL_ARG_

// ---- dispatchers ----
#define YADE_GL_DISPATCHER_(Klass, FunctorT)                                                                                               \
	class Klass : public Dispatcher, public DispatcherBase {                                                                           \
	public:                                                                                                                            \
		YADE_CLASS_BASE_DOC_ATTRS(Klass, Dispatcher, "Dispatcher calling :yref:`functors<" #FunctorT ">` based on received argument type(s).", \
		        ((std::vector<std::shared_ptr<FunctorT>>, functors, , Attr::triggerPostLoad, "Functors associated with this dispatcher."))); \
		void postLoad(const std::string&) override { invalidate(); }                                                               \
                                                                                                                                           \
	protected:                                                                                                                         \
		std::vector<std::pair<Functor*, std::vector<std::string>>> functorTypes() const override;                                  \
	};
YADE_GL_DISPATCHER_(GlShapeDispatcher, GlShapeFunctor)
YADE_GL_DISPATCHER_(GlStateDispatcher, GlStateFunctor)
YADE_GL_DISPATCHER_(GlBoundDispatcher, GlBoundFunctor)
YADE_GL_DISPATCHER_(GlIGeomDispatcher, GlIGeomFunctor)
YADE_GL_DISPATCHER_(GlIPhysDispatcher, GlIPhysFunctor)
#undef YADE_GL_DISPATCHER_

// ---- the renderer ----
class GlExtraDrawer : public Serializable {
public:
	YADE_CLASS_BASE_DOC_ATTRS(GlExtraDrawer, Serializable, "Performing arbitrary OpenGL drawing commands; called from :yref:`OpenGLRenderer` (see :yref:`OpenGLRenderer.extraDrawers`) once regular rendering routines will have finished.\n\nThis class itself does not render anything, derived classes should override the *render* method.",
	        ((bool, dead, false, 0, "Deactivate the object (on error/exception).")));
	virtual void render() { }
};

class OpenGLRenderer : public Serializable {
public:
	static constexpr int numClipPlanes = 3;
	// blinkHighlight (an int in Python)
	enum BlinkHighlight { NEVER = 0, NORMAL = 1, WEAK = 2 };
	YADE_CLASS_BASE_DOC_ATTRS(OpenGLRenderer, Serializable, "Class responsible for rendering scene on OpenGL devices.",
	        ((Vector3r, dispScale, (Vector3r::Ones()), 0, "Artificially enlarge (scale) dispalcements from bodies' :yref:`reference positions<State.refPos>` by this relative amount, so that they become better visible (independently in 3 dimensions). Disbled if (1,1,1)."))
	        ((Real, rotScale, 1., 0, "Artificially enlarge (scale) rotations of bodies relative to their :yref:`reference orientation<State.refOri>`, so the they are better visible."))
	        ((Vector3r, lightPos, (Vector3r(75, 130, 0)), 0, "Position of OpenGL light source in the scene."))
	        ((Vector3r, light2Pos, (Vector3r(-130, 75, 30)), 0, "Position of secondary OpenGL light source in the scene."))
	        ((Vector3r, lightColor, (Vector3r(0.6, 0.6, 0.6)), 0, "Per-color intensity of primary light (RGB)."))
	        ((Vector3r, light2Color, (Vector3r(0.5, 0.5, 0.1)), 0, "Per-color intensity of secondary light (RGB)."))
	        ((Vector3r, cellColor, (Vector3r(1, 1, 0)), 0, "Color of the periodic cell (RGB)."))
	        ((Vector3r, bgColor, (Vector3r(.2, .2, .2)), 0, "Color of the background canvas (RGB)"))
	        ((bool, wire, false, 0, "Render all bodies with wire only (faster)"))
	        ((bool, light1, true, 0, "Turn light 1 on."))
	        ((bool, light2, true, 0, "Turn light 2 on."))
	        ((bool, dof, false, 0, "Show which degrees of freedom are blocked for each body"))
	        ((bool, id, false, 0, "Show body id's"))
	        ((bool, bound, false, 0, "Render body :yref:`Bound`"))
	        ((bool, shape, true, 0, "Render body :yref:`Shape`"))
	        ((bool, intrWire, false, 0, "If rendering interactions, use only wires to represent them."))
	        ((bool, intrGeom, false, 0, "Render :yref:`Interaction::geom` objects."))
	        ((bool, intrPhys, false, 0, "Render :yref:`Interaction::phys` objects"))
	        ((bool, ghosts, true, 0, "Render objects crossing periodic cell edges by cloning them in multiple places (periodic simulations only)."))
	        ((int, mask, ~0, 0, "Bitmask for showing only bodies where ((mask & :yref:`Body::mask`)!=0)"))
	        ((int, selId, Body::ID_NONE, 0, "Id of particle that was selected by the user."))
	        ((std::vector<int>, clipPlaneActive, (std::vector<int>(numClipPlanes, 0)), 0, "Activate/deactivate respective clipping planes"))
	        ((std::vector<Real>, clipPlaneSe3Data, (std::vector<Real> { 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0 }), Attr::noDict, "Position and orientation of clipping planes, 7 numbers (x, y, z; quaternion w, x, y, z) per plane; in Python :yref:`clipPlaneSe3<OpenGLRenderer.clipPlaneSe3>`"))
	        ((int, blinkHighlight, NORMAL, 0, "Adjust blinking of the body selected in the 'Simulation Inspection' window: 0 never, 1 normal, 2 weak."))
	        ((bool, intrAllWire, false, 0, "Draw wire for all interactions, blue for potential and green for real ones (mostly for debugging)"))
	        ((std::vector<std::shared_ptr<GlExtraDrawer>>, extraDrawers, , 0, "Additional rendering components (:yref:`GlExtraDrawer`)."))
	        ((std::vector<int>, hiddenBodies, , Attr::hidden | Attr::noSave, "Ids of the bodies hidden by hideBody.")));
	// (hideBody/showBody: the ids are kept sorted, each once)
	void hideBody(int id);
	void showBody(int id);
	bool isHidden(int id) const;
};

}  // namespace yade
