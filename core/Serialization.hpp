// Saving and loading object graphs (a whole Scene) in binary (with a checksum) or XML, optionally compressed.
// Sharing is kept: an object reached twice is written once and referenced after. See doc/file-format.md.
#pragma once

#include "core/Serializable.hpp"

namespace yade {
namespace serialization {
	constexpr unsigned formatVersion = 1;
	enum class Format { binary, xml };
	// binary unless the name contains "xml"; compression from the .gz / .bz2 ending
	Format formatOf(const std::string& fileName);

	std::string toBinary(const SerPtr& root);
	std::string toXml(const SerPtr& root);
	// `what` names the source (file name) in error messages; throws IOError
	SerPtr      fromBinary(const std::string& data, const std::string& what);
	SerPtr      fromXml(const std::string& data, const std::string& what);

	// whole files: written to a temporary name and renamed into place
	void   save(const SerPtr& root, const std::string& fileName);
	SerPtr load(const std::string& fileName);
}
}  // namespace yade
