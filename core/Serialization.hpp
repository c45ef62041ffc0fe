// Saving and loading object graphs (a whole Scene) in binary (with a checksum) or XML, optionally compressed.
// Sharing is kept: an object reached twice is written once and referenced after. See doc/file-format.md.
#pragma once

#include "core/Serializable.hpp"

namespace yade {
namespace serialization {
	// the XML encoding's version, and the binary one's (2: each class described once, then objects as values; the
	// binary files of version 1 are read in either of its two encodings, doc/file-format.md)
	constexpr unsigned formatVersion = 1;
	constexpr unsigned binaryVersion = 2;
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
