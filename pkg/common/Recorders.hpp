// Periodic engines writing measurements to a file (Recorder, ForceRecorder, TorqueRecorder) and DomainLimiter,
// which erases the bodies that left a box.
#pragma once

#include "pkg/common/Engines.hpp"

#include <fstream>

namespace yade {

class Recorder : public PeriodicEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(Recorder, PeriodicEngine, "Engine periodically storing some data to (one) external file. In addition PeriodicEngine, it handles opening the file as needed. See :yref:`PeriodicEngine` for controlling periodicity.",
	        ((std::string, file, "", 0, "Name of file to save to; must not be empty."))
	        ((bool, truncate, false, 0, "Whether to delete current file contents, if any, when opening (false by default)"))
	        ((bool, addIterNum, false, 0, "Adds an iteration number to the file name, when the file was created. Useful for creating new files at each call (false by default)")));
	void action() override { openFile(); }
	// (writes a file; changes no body)
	bool keepsKinematics() const override { return true; }

protected:
	// the stream to write to: opened at the first call (truncated if `truncate`, else appended to) and again when
	// `file` changes; with addIterNum a new file "<file>-<iter>" at every call. RuntimeError for an empty name or a
	// file that cannot be opened. Returns whether the file is empty (a header may be written).
	bool          openFile();
	std::ofstream out;
	std::string   openedName;
};

class ForceRecorder : public Recorder {
public:
	YADE_CLASS_BASE_DOC_ATTRS(ForceRecorder, Recorder, "Engine saves the resultant force affecting to bodies, listed in :yref:`ids<ForceRecorder::ids>`. For instance, can be useful for defining the forces, which affects to _buldozer_ during its work.",
	        ((std::vector<int>, ids, , 0, "List of bodies whose state will be measured"))
	        ((Vector3r, totalForce, (Vector3r::Zero()), 0, "Resultant force, returning by the function.")));
	void action() override;
};

class TorqueRecorder : public Recorder {
public:
	YADE_CLASS_BASE_DOC_ATTRS(TorqueRecorder, Recorder, "Engine saves the total torque according to the given axis and ZeroPoint, the force is taken from bodies, listed in :yref:`ids<TorqueRecorder::ids>` For instance, can be useful for defining the torque, which affects on ball mill during its work.",
	        ((std::vector<int>, ids, , 0, "List of bodies whose state will be measured"))
	        ((Vector3r, rotationAxis, (Vector3r::UnitX()), 0, "Rotation axis"))
	        ((Vector3r, zeroPoint, (Vector3r::Zero()), 0, "Point of rotation center"))
	        ((Real, totalTorque, 0, 0, "Resultant torque, returning by the function.")));
	void action() override;
};

class DomainLimiter : public PeriodicEngine {
public:
	YADE_CLASS_BASE_DOC_ATTRS(DomainLimiter, PeriodicEngine, "Delete particles that are out of axis-aligned box given by :yref:`lo<DomainLimiter.lo>` and :yref:`hi<DomainLimiter.hi>`.",
	        ((Vector3r, lo, (Vector3r::Zero()), 0, "Lower corner of the domain."))
	        ((Vector3r, hi, (Vector3r::Zero()), 0, "Upper corner of the domain."))
	        ((long, nDeleted, 0, 0, "Cummulative number of particles deleted."))
	        ((Real, mDeleted, 0, 0, "Mass of deleted particles."))
	        ((Real, vDeleted, 0, 0, "Volume of deleted spheres (clumps not counted, in that case check :yref:`mDeleted<DomainLimiter.mDeleted>`)"))
	        ((int, mask, -1, 0, "If mask is defined, only particles with corresponding groupMask will be deleted.")));
	void action() override;
};

// the resultant force on the bodies `ids` (IndexError naming `who` for an id without a body)
Vector3r sumForcesOf(Scene& scene, const std::vector<int>& ids, const std::string& who);
// erases a body and its interactions (a clump with its members); returns false if there was none
bool eraseBody(Scene& scene, Body::id_t id);

}  // namespace yade
