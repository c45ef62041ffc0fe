#include "core/Cell.hpp"
#include "core/Interaction.hpp"

#include <Eigen/SVD>
#include <sstream>

namespace yade {

YADE_PLUGIN(Cell)

namespace {
	std::string matrixText(const Matrix3r& m) {
		std::ostringstream o;
		o.precision(6);
		o << "Matrix3(";
		for (int i = 0; i < 9; i++)
			o << (i ? (i % 3 ? "," : ", ") : "") << static_cast<double>(m(i / 3, i % 3));
		return o.str() + ")";
	}
	void checkFinite(const Matrix3r& m, const char* what) {
		if (!m.allFinite()) throw ValueError(std::string(what) + " must be finite (got " + matrixText(m) + ").");
	}
}

void Cell::checkCellMatrix(const Matrix3r& m, const char* what) {
	checkFinite(m, what);
	const Real det = m.determinant();
	if (!(det > 0))
		throw ValueError(std::string(what) + ": the cell would be degenerate (determinant " + std::to_string(static_cast<double>(det)) +
		                 ", it must be positive: three base vectors, the columns, spanning a right-handed volume); got " + matrixText(m) + ".");
}

void Cell::update() {
	for (int i = 0; i < 3; i++)
		size[i] = hSize.col(i).norm(), refSize[i] = refHSize.col(i).norm();
	volume = hSize.determinant();
	for (int i = 0; i < 3; i++)
		shearTrsf.col(i) = hSize.col(i) / size[i];
	unshearTrsf = shearTrsf.inverse();
	hSize0      = trsf.inverse() * hSize;
	hasShear    = false;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			if (i != j && hSize(i, j) != 0) hasShear = true;
	for (int i = 0; i < 3; i++)
		unshearRowNorm[i] = hasShear ? unshearTrsf.row(i).norm() : Real(1);
}

void Cell::setHSize(const Matrix3r& m) {
	checkCellMatrix(m, "Cell.hSize");
	hSize = refHSize = prevHSize = m;
	update();
	Interaction::edits++;  // (the contact loop's pairs across the cell: their images jumped)
}

void Cell::postLoad(const std::string& attr) {
	// (an assignment from Python: the attribute holds the new value already; an exception restores the old one)
	if (attr == "hSize") setHSize(hSize);
	else if (attr == "trsf") {
		checkCellMatrix(trsf, "Cell.trsf");
		refHSize = hSize;
	} else if (attr == "refHSize") checkCellMatrix(refHSize, "Cell.refHSize");
	else if (attr == "refSize") {
		for (int i = 0; i < 3; i++)
			if (!(refSize[i] > 0) || !math::isfinite(refSize[i]))
				throw ValueError("Cell.refSize: the sizes must be positive and finite (got " + std::to_string(static_cast<double>(refSize[i])) + " along axis " +
				                 std::to_string(i) + "); Cell.setBox is the documented way to set them.");
		setBox(refSize);
	} else if (attr == "nextVelGrad") checkFinite(nextVelGrad, "Cell.nextVelGrad");
	else if (attr == "homoDeform") {
		if (homoDeform < 0 || homoDeform > 2) throw ValueError("Cell.homoDeform must be 0, 1 or 2 (got " + std::to_string(homoDeform) + ").");
	}
	// (and after loading: the derived values; a file's shiftVelGrad as the next step's prologue will make it)
	if (attr.empty()) shiftVelGrad = velGrad * prevHSize;
	update();
}

void Cell::integrateAndUpdate(Real dt) {
	// F⁺ = (I + ∇v Δt) F°, the same for hSize (§2.1.6)
	const Matrix3r inc = Matrix3r::Identity() + velGrad * dt;
	const Matrix3r h   = inc * hSize;
	if (!h.allFinite() || !(h.determinant() > 0))
		throw std::runtime_error("Cell: the periodic cell became degenerate (its volume would be " + std::to_string(static_cast<double>(h.determinant())) +
		                         ") integrating velGrad " + matrixText(velGrad) + " over dt=" + std::to_string(static_cast<double>(dt)) +
		                         "; the cell was left as it was (hSize " + matrixText(hSize) + ").");
	prevHSize    = hSize;
	hSize        = h;
	trsf         = inc * trsf;
	shiftVelGrad = velGrad * prevHSize;
	update();
}

Real Cell::wrapNum(Real x, Real s, int& period) {
	const Real q = math::floor(x / s);
	period       = int(q);
	return x - q * s;
}

Vector3r Cell::wrapPt(const Vector3r& p) const {
	Vector3r r;
	int      k;
	for (int i = 0; i < 3; i++)
		r[i] = wrapNum(p[i], size[i], k);
	return r;
}

Vector3r Cell::wrap(const Vector3r& p) const { return shearPt(wrapPt(unshearPt(p))); }

void Cell::getPolarDecOfDefGrad(Matrix3r& R, Matrix3r& U) const {
	// F = W Σ Vᵀ (singular values): R = W Vᵀ, U = V Σ Vᵀ
	Eigen::JacobiSVD<Matrix3r> svd(trsf, Eigen::ComputeFullU | Eigen::ComputeFullV);
	const Matrix3r             W = svd.matrixU(), V = svd.matrixV();
	R = W * V.transpose();
	U = V * svd.singularValues().asDiagonal() * V.transpose();
}
Matrix3r Cell::getRotation() const {
	Matrix3r R, U;
	getPolarDecOfDefGrad(R, U);
	return R;
}
Matrix3r Cell::getLeftStretch() const {
	Matrix3r R, U;
	getPolarDecOfDefGrad(R, U);
	return U;
}
Matrix3r Cell::getRightStretch() const {
	Matrix3r R, U;
	getPolarDecOfDefGrad(R, U);
	return trsf * R.transpose();
}
Vector3r Cell::getSpin() const {
	const Matrix3r W = Real(0.5) * (velGrad - velGrad.transpose());
	return Vector3r(W(2, 1), W(0, 2), W(1, 0));
}

}  // namespace yade
