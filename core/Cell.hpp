// The periodic cell (documentation §2.1.6 "Periodic boundary conditions" and the class reference of Cell): the
// parallelepiped whose repetition fills space, its deformation by a homogeneous velocity gradient, and what the
// collider, the contact geometry and NewtonIntegrator need of it.
#pragma once

#include "core/Serializable.hpp"

namespace yade {

class Cell : public Serializable {
public:
	// (the attributes the documentation gives as settable; the derived values after them: read-only, not saved, left
	// out of dict(), kept up to date by update() whenever hSize, trsf or refHSize change)
	YADE_CLASS_BASE_DOC_ATTRS(Cell, Serializable, "Parameters of periodic boundary conditions. Only applies if O.isPeriodic==True.",
	        ((Matrix3r, trsf, (Matrix3r::Identity()), Attr::triggerPostLoad, "Current transformation matrix of the cell, obtained from time integration of :yref:`Cell.velGrad`."))
	        ((Matrix3r, refHSize, (Matrix3r::Identity()), Attr::triggerPostLoad, "Reference cell configuration, only used with :yref:`OpenGLRenderer.dispScale`. Updated automatically when :yref:`hSize<Cell.hSize>` or :yref:`trsf<Cell.trsf>` is assigned directly; also modified by :yref:`yade.utils.setRefSe3` (called e.g. by the ``Reference`` button in the UI)."))
	        ((Matrix3r, hSize, (Matrix3r::Identity()), Attr::triggerPostLoad, "Base cell vectors (columns of the matrix), updated at every step from :yref:`velGrad<Cell.velGrad>` (:yref:`trsf<Cell.trsf>` accumulates applied :yref:`velGrad<Cell.velGrad>` transformations). Setting *hSize* during a simulation is not supported by most contact laws, it is only meant to be used at iteration 0 before any interactions have been created."))
	        ((Matrix3r, prevHSize, (Matrix3r::Identity()), 0, ":yref:`hSize<Cell.hSize>` from the previous step, used in the definition of relative velocity across periods."))
	        ((Matrix3r, velGrad, (Matrix3r::Zero()), 0, "Velocity gradient of the transformation; used in :yref:`NewtonIntegrator`. Values of :yref:`velGrad<Cell.velGrad>` accumulate in :yref:`trsf<Cell.trsf>` at every step.\n\n note: changing velGrad at the beginning of a timestep would lead to inaccurate integration for that step, as it should normally be changed after the contact laws (but before Newton). To avoid this problem, assignment is deferred automatically. The assigned value is internaly stored in :yref:`Cell.nextVelGrad` and will be applied right in time by Newton integrator.\n\n.. warning::\n\tAssigning individual components as in *O.cell.velGrad[0,0]=1* is not possible (it will not return any error but it will have no effect). Instead, the whole matrix should be assigned, as in *O.cell.velGrad=Matrix3(...)*. Alternatively :yref:`nextVelGrad<Cell.nextVelGrad>` can be assigned directly (both per-component or as a whole) and the effect should be the same."))
	        ((Matrix3r, nextVelGrad, (Matrix3r::Zero()), Attr::triggerPostLoad, "see :yref:`Cell.velGrad`."))
	        ((Matrix3r, prevVelGrad, (Matrix3r::Zero()), 0, "Velocity gradient in the previous step."))
	        ((bool, velGradChanged, false, 0, "true when velGrad has been changed manually (see also :yref:`Cell.nextVelGrad`)"))
	        ((int, homoDeform, 2, Attr::triggerPostLoad, "If >0, deform (:yref:`velGrad<Cell.velGrad>`) the cell homothetically by adjusting positions and velocities of bodies. The velocity change is obtained by deriving the expression v=∇v.x, where ∇v is the macroscopic velocity gradient, giving in an incremental form: Δv=Δ∇v x + ∇v Δx. As a result, velocities are modified as soon as ``velGrad`` changes, according to the first term: Δv(t)=Δ∇v x(t), while the 2nd term reflects a convective term: Δv'= ∇v v(t-dt/2). The second term is neglected if homoDeform=1. All terms are included if homoDeform=2 (default)"))
	        ((Vector3r, refSize, (Vector3r::Ones()), Attr::triggerPostLoad | Attr::noSave | Attr::noDict, "Reference size of the cell (lengths of initial cell vectors, i.e. column norms of :yref:`hSize<Cell.hSize>`).\n\n.. note::\n\tModifying this value is deprecated, use :yref:`setBox<Cell.setBox>` instead."))
	        ((Vector3r, size, (Vector3r::Ones()), Attr::readonly | Attr::noSave | Attr::noDict, "Current size of the cell, i.e. lengths of the 3 cell lateral vectors contained in :yref:`Cell.hSize` columns. Updated automatically at every step."))
	        ((Real, volume, 1, Attr::readonly | Attr::noSave | Attr::noDict, "Current volume of the cell."))
	        ((Matrix3r, hSize0, (Matrix3r::Identity()), Attr::readonly | Attr::noSave | Attr::noDict, "Value of untransformed hSize, with respect to current :yref:`trsf<Cell.trsf>` (computed as :yref:`trsf<Cell.trsf>` ⁻¹ × :yref:`hSize<Cell.hSize>`."))
	        ((Matrix3r, shearTrsf, (Matrix3r::Identity()), Attr::readonly | Attr::noSave | Attr::noDict, "Current skew+rot transformation (no resize)"))
	        ((Matrix3r, unshearTrsf, (Matrix3r::Identity()), Attr::readonly | Attr::noSave | Attr::noDict, "Inverse of the current skew+rot transformation (no resize)")));

	// what update() derives besides the attributes: whether the cell is sheared or rotated (hSize not diagonal), the
	// norms of unshearTrsf's rows (the half-extents of a unit sphere's box in unsheared coordinates, Bo1_Sphere_Aabb),
	// and the velocity of a shift by one cell along each base vector in the last step (velGrad × prevHSize, as
	// integrateAndUpdate left it: the relative velocity of a body's image, ScGeom's incident velocity)
	bool     hasShear = false;
	Vector3r unshearRowNorm = Vector3r::Ones();
	Matrix3r shiftVelGrad   = Matrix3r::Zero();

	Cell() { update(); }
	void postLoad(const std::string& attr) override;
	// the derived values from hSize, trsf and refHSize
	void update();

	// ---- the shape ----
	// hSize := m (with what assigning it from Python does: refHSize and prevHSize follow); ValueError for a cell that
	// is degenerate (zero or negative volume) or not finite, nothing changed then
	void setHSize(const Matrix3r& m);
	void setBox(const Vector3r& s) { setHSize(s.asDiagonal()); }
	// ValueError naming `what` unless m is a finite matrix of positive determinant
	static void checkCellMatrix(const Matrix3r& m, const char* what);
	Vector3r    shearPt(const Vector3r& p) const { return shearTrsf * p; }
	Vector3r    unshearPt(const Vector3r& p) const { return unshearTrsf * p; }
	// an arbitrary point into the reference cell (its image in the cell); wrapPt assuming the cell has no skew+rot
	Vector3r wrap(const Vector3r& p) const;
	Vector3r wrapPt(const Vector3r& p) const;
	// x - floor(x/s)*s, and the period floor(x/s)
	static Real wrapNum(Real x, Real s, int& period);

	// ---- motion: the velocity gradient ----
	// what assigning velGrad does (deferred: NewtonIntegrator applies it, see applyNextVelGrad); for controllers too,
	// which must not write velGrad directly (it would be overwritten by nextVelGrad)
	void setVelGrad(const Matrix3r& m) {
		nextVelGrad    = m;
		velGradChanged = true;
	}
	// NewtonIntegrator, before it moves the bodies: velGrad takes nextVelGrad (prevVelGrad the previous velGrad)
	void applyNextVelGrad() {
		prevVelGrad    = velGrad;
		velGrad        = nextVelGrad;
		velGradChanged = false;
	}
	// the scene's prologue (subStep -1, at the start of every step): hSize and trsf by (I + velGrad dt), prevHSize the
	// previous hSize; runtime_error (nothing changed) if the cell would become degenerate
	void integrateAndUpdate(Real dt);

	// ---- the shift of an interaction's second body (Interaction.cellDist c): its image at x2 + hSize·c, moving at
	// v2 + shiftVelGrad·c. (Each component summed left to right, in one inline function: the generic path and the
	// fused kernels compute the same bits.)
	static YADE_ALWAYS_INLINE Vector3r timesCells(const Matrix3r& M, const Vector3i& c) {
		const Real a = Real(c[0]), b = Real(c[1]), d = Real(c[2]);
		return Vector3r(M(0, 0) * a + M(0, 1) * b + M(0, 2) * d, M(1, 0) * a + M(1, 1) * b + M(1, 2) * d, M(2, 0) * a + M(2, 1) * b + M(2, 2) * d);
	}
	Vector3r intrShiftPos(const Vector3i& c) const { return timesCells(hSize, c); }
	Vector3r intrShiftVel(const Vector3i& c) const { return timesCells(shiftVelGrad, c); }
	// A body's velocity without the mean field of the velocity gradient L (the fluctuating velocity): vel - L x₀, x₀ =
	// pos - vel dt the position where the motion at vel started (a body following the field exactly, vel = L x₀ after
	// NewtonIntegrator's homothetic correction, has none)
	static Vector3r fluctuationVel(const Vector3r& pos, const Vector3r& vel, const Matrix3r& L, Real dt) { return vel - L * (pos - vel * dt); }

	// ---- the deformation (documentation: finite strain theory; F = trsf) ----
	Matrix3r getDefGrad() const { return trsf; }
	Matrix3r getSmallStrain() const { return Real(0.5) * (trsf + trsf.transpose()) - Matrix3r::Identity(); }
	Matrix3r getLCauchyGreenDef() const { return trsf * trsf.transpose(); }
	Matrix3r getRCauchyGreenDef() const { return trsf.transpose() * trsf; }
	Matrix3r getEulerianAlmansiStrain() const { return Real(0.5) * (Matrix3r::Identity() - getLCauchyGreenDef().inverse()); }
	Matrix3r getLagrangianStrain() const { return Real(0.5) * (getRCauchyGreenDef() - Matrix3r::Identity()); }
	// F = R U, R orthogonal, U symmetric positive semi-definite
	void     getPolarDecOfDefGrad(Matrix3r& R, Matrix3r& U) const;
	Matrix3r getRotation() const;
	Matrix3r getLeftStretch() const;   // U of F = R U (the documentation's naming)
	Matrix3r getRightStretch() const;  // V = F Rᵀ
	// the spin vector of the skew-symmetric part W = (velGrad - velGradᵀ)/2, W x = spin × x
	Vector3r getSpin() const;
};

}  // namespace yade
