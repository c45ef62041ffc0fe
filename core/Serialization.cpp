#include "core/Serialization.hpp"

#include <boost/crc.hpp>
#include <boost/iostreams/copy.hpp>
#include <boost/iostreams/filter/bzip2.hpp>
#include <boost/iostreams/filter/gzip.hpp>
#include <boost/iostreams/filtering_stream.hpp>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

namespace yade { namespace serialization {

namespace {
	const char magic[8] = { 'Y', 'A', 'D', 'E', 'B', 'I', 'N', '\n' };

	bool endsWith(const std::string& s, const std::string& e) { return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0; }

	size_t realsOf(size_t tag) {
		switch (tag) {
			case VariantIndex<Vector2r, AttrValue>::value: return 2;
			case VariantIndex<Vector3r, AttrValue>::value: return 3;
			case VariantIndex<Vector6r, AttrValue>::value: return 6;
			case VariantIndex<Matrix3r, AttrValue>::value: return 9;
			case VariantIndex<Matrix6r, AttrValue>::value: return 36;
			case VariantIndex<Quaternionr, AttrValue>::value: return 4;
			case VariantIndex<AlignedBox3r, AttrValue>::value: return 6;
			default: return 0;
		}
	}
	// fixed-size math values as a flat list of Reals (row-major; quaternion w,x,y,z; box min,max)
	std::vector<Real> flatten(const AttrValue& v) {
		std::vector<Real> r;
		std::visit(
		        [&](const auto& x) {
			        using T = std::decay_t<decltype(x)>;
			        if constexpr (std::is_same_v<T, Quaternionr>) r = { x.w(), x.x(), x.y(), x.z() };
			        else if constexpr (std::is_same_v<T, AlignedBox3r>) r = { x.min()[0], x.min()[1], x.min()[2], x.max()[0], x.max()[1], x.max()[2] };
			        else if constexpr (std::is_same_v<T, Vector2r> || std::is_same_v<T, Vector3r> || std::is_same_v<T, Vector6r>)
				        for (int i = 0; i < x.size(); i++)
					        r.push_back(x[i]);
			        else if constexpr (std::is_same_v<T, Matrix3r> || std::is_same_v<T, Matrix6r>)
				        for (int i = 0; i < x.rows(); i++)
					        for (int j = 0; j < x.cols(); j++)
						        r.push_back(x(i, j));
		        },
		        v);
		return r;
	}
	AttrValue unflatten(size_t tag, const std::vector<Real>& r) {
		switch (tag) {
			case VariantIndex<Vector2r, AttrValue>::value: return AttrValue(Vector2r(r[0], r[1]));
			case VariantIndex<Vector3r, AttrValue>::value: return AttrValue(Vector3r(r[0], r[1], r[2]));
			case VariantIndex<Vector6r, AttrValue>::value: {
				Vector6r v;
				for (int i = 0; i < 6; i++)
					v[i] = r[i];
				return AttrValue(v);
			}
			case VariantIndex<Matrix3r, AttrValue>::value: {
				Matrix3r m;
				for (int i = 0; i < 9; i++)
					m(i / 3, i % 3) = r[i];
				return AttrValue(m);
			}
			case VariantIndex<Matrix6r, AttrValue>::value: {
				Matrix6r m;
				for (int i = 0; i < 36; i++)
					m(i / 6, i % 6) = r[i];
				return AttrValue(m);
			}
			case VariantIndex<Quaternionr, AttrValue>::value: return AttrValue(Quaternionr(r[0], r[1], r[2], r[3]));
			case VariantIndex<AlignedBox3r, AttrValue>::value: return AttrValue(AlignedBox3r(Vector3r(r[0], r[1], r[2]), Vector3r(r[3], r[4], r[5])));
		}
		throw std::logic_error("unflatten: not a fixed-size math type");
	}
	size_t intsOf(size_t tag) {
		if (tag == VariantIndex<Vector2i, AttrValue>::value) return 2;
		if (tag == VariantIndex<Vector3i, AttrValue>::value) return 3;
		if (tag == VariantIndex<Vector6i, AttrValue>::value) return 6;
		return 0;
	}

	// ---------------- binary ----------------
	struct BinWriter {
		std::string                                 out;
		std::map<const Serializable*, unsigned>     ids;
		template <class T> void raw(const T& v) { out.append(reinterpret_cast<const char*>(&v), sizeof(T)); }
		void                    str(const std::string& s) {
                        raw(uint32_t(s.size()));
                        out += s;
		}
		void real(const Real& r) { raw(r); }
		// classes are described once (name, attribute names and types); objects of a known class are just values
		std::map<const ClassInfo*, std::pair<unsigned, std::vector<const AttrInfo*>>> classes;
		void obj(const SerPtr& p) {
			if (!p) {
				raw(uint32_t(0));
				return;
			}
			auto it = ids.find(p.get());
			if (it != ids.end()) {
				raw(uint32_t(it->second));
				return;
			}
			unsigned id = unsigned(ids.size()) + 1;
			ids[p.get()] = id;
			raw(uint32_t(id));
			const ClassInfo* ci = &p->classInfo();
			auto             c  = classes.find(ci);
			if (c == classes.end()) {
				std::vector<const AttrInfo*> attrs;
				for (const AttrInfo* a : ci->allAttrs())
					if (!a->has(Attr::noSave)) attrs.push_back(a);
				c = classes.emplace(ci, std::make_pair(unsigned(classes.size()) + 1, attrs)).first;
				raw(uint32_t(c->second.first));
				str(ci->name);
				raw(uint32_t(attrs.size()));
				for (const AttrInfo* a : attrs) {
					str(a->name);
					raw(uint8_t(a->type));
				}
			} else
				raw(uint32_t(c->second.first));
			for (const AttrInfo* a : c->second.second)
				value(a->get(*p), a->type);
		}
		void value(const AttrValue& v, size_t tag) {
			std::visit(
			        [&](const auto& x) {
				        using T = std::decay_t<decltype(x)>;
				        if constexpr (std::is_same_v<T, bool>) raw(uint8_t(x));
				        else if constexpr (std::is_same_v<T, int>) raw(int32_t(x));
				        else if constexpr (std::is_same_v<T, long long>) raw(int64_t(x));
				        else if constexpr (std::is_same_v<T, Real>) real(x);
				        else if constexpr (std::is_same_v<T, std::string>) str(x);
				        else if constexpr (std::is_same_v<T, Vector2i> || std::is_same_v<T, Vector3i> || std::is_same_v<T, Vector6i>)
					        for (int i = 0; i < x.size(); i++)
						        raw(int32_t(x[i]));
				        else if constexpr (std::is_same_v<T, std::vector<int>>) {
					        raw(uint32_t(x.size()));
					        for (int i : x)
						        raw(int32_t(i));
				        } else if constexpr (std::is_same_v<T, std::vector<Real>>) {
					        raw(uint32_t(x.size()));
					        for (const Real& r : x)
						        real(r);
				        } else if constexpr (std::is_same_v<T, std::vector<Vector3r>>) {
					        raw(uint32_t(x.size()));
					        for (const Vector3r& r : x)
						        real(r[0]), real(r[1]), real(r[2]);
				        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
					        raw(uint32_t(x.size()));
					        for (const std::string& s : x)
						        str(s);
				        } else if constexpr (std::is_same_v<T, SerPtr>)
					        obj(x);
				        else if constexpr (std::is_same_v<T, SerPtrVec>) {
					        raw(uint32_t(x.size()));
					        for (const SerPtr& p : x)
						        obj(p);
				        } else
					        for (const Real& r : flatten(v))
						        real(r);
			        },
			        v);
			(void)tag;
		}
	};

	struct BinReader {
		const std::string&                             in;
		size_t                                         pos = 0;
		const std::string&                             what;
		std::vector<SerPtr>                            objs;
		std::vector<SerPtr>                            loaded;  // in order, for postLoad
		BinReader(const std::string& d, const std::string& w) : in(d), what(w) { }
		[[noreturn]] void fail(const std::string& m) const { throw IOError(what + ": " + m + " (at byte " + std::to_string(pos) + ")."); }
		void              need(size_t n) const {
                        if (n > in.size() - pos) fail("the file is truncated or corrupted");
		}
		template <class T> T raw() {
			need(sizeof(T));
			T v;
			std::memcpy(&v, in.data() + pos, sizeof(T));
			pos += sizeof(T);
			return v;
		}
		std::string str() {
			uint32_t n = raw<uint32_t>();
			need(n);
			std::string s = in.substr(pos, n);
			pos += n;
			return s;
		}
		uint32_t count(size_t minBytesEach) {
			uint32_t n = raw<uint32_t>();
			if (minBytesEach && n > (in.size() - pos) / minBytesEach) fail("an item count is larger than the file");
			return n;
		}
		Real   real() { return raw<Real>(); }
		struct ClassDef {
			const ClassInfo*             ci;
			std::vector<const AttrInfo*> attrs;
		};
		std::vector<ClassDef> classes;
		// a class by the name in the file, and one of its attributes by name and type tag (both as they must be)
		const ClassInfo* classNamed() {
			const std::string cls = str();
			const ClassInfo*  ci  = ClassRegistry::find(cls);
			if (!ci) fail("unknown class '" + cls + "'");
			if (!ci->factory) fail("class '" + cls + "' is abstract");
			return ci;
		}
		const AttrInfo* attrNamed(const ClassInfo* ci) {
			const std::string name = str();
			const uint8_t     tag  = raw<uint8_t>();
			const AttrInfo*   a    = ci->findAttr(name);
			if (!a) fail("class " + ci->name + " has no attribute '" + name + "'");
			if (a->type != tag) fail("attribute " + ci->name + "." + name + " has another type in the file");
			return a;
		}
		void readAttr(Serializable& p, const ClassInfo* ci, const AttrInfo* a, int depth) {
			AttrValue v = value(a->type, a->ptrBase, depth);
			try {
				a->set(p, std::move(v));
			} catch (std::exception& e) {
				fail(std::string("bad value of ") + ci->name + "." + a->name + ": " + e.what());
			}
		}
		// the encoding of the first version-1 files (before the classes were described once, encoding 2): every object
		// gives its class name and, with each value, the attribute's name and type tag
		bool   perObject = false;
		SerPtr objPerObject(int depth) {
			const ClassInfo* ci = classNamed();
			SerPtr           p  = ci->factory();
			objs.push_back(p);
			for (uint32_t k = 0, n = count(5); k < n; k++)
				readAttr(*p, ci, attrNamed(ci), depth);
			loaded.push_back(p);
			return p;
		}
		SerPtr obj(int depth = 0) {
			if (depth > 200) fail("objects are nested too deeply");
			uint32_t id = raw<uint32_t>();
			if (id == 0) return SerPtr();
			if (id <= objs.size()) return objs[id - 1];
			if (id != objs.size() + 1) fail("an object reference points nowhere");
			if (perObject) return objPerObject(depth);
			uint32_t cix = raw<uint32_t>();
			if (cix == classes.size() + 1) {
				ClassDef def { classNamed(), {} };
				for (uint32_t k = 0, n = count(5); k < n; k++)
					def.attrs.push_back(attrNamed(def.ci));
				classes.push_back(def);
			} else if (cix == 0 || cix > classes.size())
				fail("a class reference points nowhere");
			const ClassDef& def = classes[cix - 1];
			SerPtr          p   = def.ci->factory();
			objs.push_back(p);
			for (const AttrInfo* a : def.attrs)
				readAttr(*p, def.ci, a, depth);
			loaded.push_back(p);
			return p;
		}
		AttrValue value(size_t tag, const ClassInfo* ptrBase, int depth) {
			switch (tag) {
				case VariantIndex<bool, AttrValue>::value: return AttrValue(bool(raw<uint8_t>()));
				case VariantIndex<int, AttrValue>::value: return AttrValue(int(raw<int32_t>()));
				case VariantIndex<long long, AttrValue>::value: return AttrValue((long long)raw<int64_t>());
				case VariantIndex<Real, AttrValue>::value: return AttrValue(real());
				case VariantIndex<std::string, AttrValue>::value: return AttrValue(str());
				case VariantIndex<std::vector<int>, AttrValue>::value: {
					std::vector<int> v(count(4));
					for (int& i : v)
						i = raw<int32_t>();
					return AttrValue(std::move(v));
				}
				case VariantIndex<std::vector<Real>, AttrValue>::value: {
					std::vector<Real> v(count(sizeof(Real)));
					for (Real& r : v)
						r = real();
					return AttrValue(std::move(v));
				}
				case VariantIndex<std::vector<Vector3r>, AttrValue>::value: {
					std::vector<Vector3r> v(count(3 * sizeof(Real)));
					for (Vector3r& r : v) {
						Real a = real(), b = real(), c = real();
						r      = Vector3r(a, b, c);
					}
					return AttrValue(std::move(v));
				}
				case VariantIndex<std::vector<std::string>, AttrValue>::value: {
					std::vector<std::string> v(count(4));
					for (auto& s : v)
						s = str();
					return AttrValue(std::move(v));
				}
				case VariantIndex<SerPtr, AttrValue>::value: {
					SerPtr p = obj(depth + 1);
					if (p && ptrBase && !p->classInfo().isA(*ptrBase)) fail("an object of class " + p->getClassName() + " where " + ptrBase->name + " is expected");
					return AttrValue(p);
				}
				case VariantIndex<SerPtrVec, AttrValue>::value: {
					SerPtrVec v(count(4));
					for (auto& p : v) {
						p = obj(depth + 1);
						if (p && ptrBase && !p->classInfo().isA(*ptrBase)) fail("an object of class " + p->getClassName() + " where " + ptrBase->name + " is expected");
					}
					return AttrValue(std::move(v));
				}
			}
			if (size_t n = intsOf(tag)) {
				int32_t x[6];
				for (size_t i = 0; i < n; i++)
					x[i] = raw<int32_t>();
				if (n == 2) return AttrValue(Vector2i(x[0], x[1]));
				if (n == 3) return AttrValue(Vector3i(x[0], x[1], x[2]));
				Vector6i v;
				for (int i = 0; i < 6; i++)
					v[i] = x[i];
				return AttrValue(v);
			}
			if (size_t n = realsOf(tag)) {
				std::vector<Real> r(n);
				for (Real& x : r)
					x = real();
				return unflatten(tag, r);
			}
			fail("unknown value type " + std::to_string(tag));
		}
	};

	uint32_t crc32(const std::string& s) {
		boost::crc_32_type c;
		c.process_bytes(s.data(), s.size());
		return c.checksum();
	}

	// ---------------- XML ----------------
	using boost::property_tree::ptree;
	std::string realText(const Real& r) { return realToString(r); }
	Real        parseReal(const std::string& s, const std::string& what) {
                try {
                        size_t      used = 0;
                        long double v    = std::stold(s, &used);
                        while (used < s.size() && std::isspace((unsigned char)s[used]))
                                used++;
                        if (used != s.size()) throw std::invalid_argument(s);
                        return Real(v);
                } catch (std::exception&) {
                        if (s == "nan" || s == "-nan") return math::NaN();
                        if (s == "inf") return std::numeric_limits<Real>::infinity();
                        if (s == "-inf") return -std::numeric_limits<Real>::infinity();
                        throw IOError(what + ": '" + s + "' is not a number.");
                }
	}
	long long parseInt(const std::string& s, const std::string& what) {
		try {
			size_t    used = 0;
			long long v    = std::stoll(s, &used);
			if (used != s.size()) throw std::invalid_argument(s);
			return v;
		} catch (std::exception&) {
			throw IOError(what + ": '" + s + "' is not an integer.");
		}
	}
	std::vector<std::string> words(const std::string& s) {
		std::istringstream       i(s);
		std::vector<std::string> w;
		std::string              x;
		while (i >> x)
			w.push_back(x);
		return w;
	}

	struct XmlWriter {
		std::map<const Serializable*, unsigned> ids;
		void                                    obj(ptree& node, const SerPtr& p) {
                        if (!p) {
                                node.put("<xmlattr>.null", 1);
                                return;
                        }
                        auto it = ids.find(p.get());
                        if (it != ids.end()) {
                                node.put("<xmlattr>.ref", it->second);
                                return;
                        }
                        unsigned id  = unsigned(ids.size()) + 1;
                        ids[p.get()] = id;
                        node.put("<xmlattr>.class", p->getClassName());
                        node.put("<xmlattr>.id", id);
                        for (const AttrInfo* a : p->classInfo().allAttrs()) {
                                if (a->has(Attr::noSave)) continue;
                                ptree& c = node.add_child(a->name, ptree());
                                value(c, a->get(*p));
                        }
		}
		void value(ptree& c, const AttrValue& v) {
			std::visit(
			        [&](const auto& x) {
				        using T = std::decay_t<decltype(x)>;
				        if constexpr (std::is_same_v<T, bool>) c.put_value(x ? "1" : "0");
				        else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, long long>) c.put_value(std::to_string(x));
				        else if constexpr (std::is_same_v<T, Real>) c.put_value(realText(x));
				        else if constexpr (std::is_same_v<T, std::string>) c.put_value(x);
				        else if constexpr (std::is_same_v<T, Vector2i> || std::is_same_v<T, Vector3i> || std::is_same_v<T, Vector6i>) {
					        std::string s;
					        for (int i = 0; i < x.size(); i++)
						        s += (i ? " " : "") + std::to_string(x[i]);
					        c.put_value(s);
				        } else if constexpr (std::is_same_v<T, std::vector<int>>) {
					        std::string s;
					        for (size_t i = 0; i < x.size(); i++)
						        s += (i ? " " : "") + std::to_string(x[i]);
					        c.put_value(s);
				        } else if constexpr (std::is_same_v<T, std::vector<Real>>) {
					        std::string s;
					        for (size_t i = 0; i < x.size(); i++)
						        s += (i ? " " : "") + realText(x[i]);
					        c.put_value(s);
				        } else if constexpr (std::is_same_v<T, std::vector<Vector3r>>) {
					        for (const Vector3r& r : x)
						        c.add("v", realText(r[0]) + " " + realText(r[1]) + " " + realText(r[2]));
				        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
					        for (const std::string& s : x)
						        c.add("s", s);
				        } else if constexpr (std::is_same_v<T, SerPtr>)
					        obj(c, x);
				        else if constexpr (std::is_same_v<T, SerPtrVec>) {
					        for (const SerPtr& p : x)
						        obj(c.add_child("item", ptree()), p);
				        } else {
					        std::string s;
					        auto        r = flatten(v);
					        for (size_t i = 0; i < r.size(); i++)
						        s += (i ? " " : "") + realText(r[i]);
					        c.put_value(s);
				        }
			        },
			        v);
		}
	};

	struct XmlReader {
		std::map<unsigned, SerPtr> objs;
		std::vector<SerPtr>        loaded;
		std::string                what;
		SerPtr                     obj(const ptree& node, const ClassInfo* base, int depth) {
                        if (depth > 200) throw IOError(what + ": objects are nested too deeply.");
                        if (node.get_optional<int>("<xmlattr>.null")) return SerPtr();
                        if (auto ref = node.get_optional<unsigned>("<xmlattr>.ref")) {
                                auto it = objs.find(*ref);
                                if (it == objs.end()) throw IOError(what + ": reference to object " + std::to_string(*ref) + ", which is not defined before.");
                                return it->second;
                        }
                        auto cls = node.get_optional<std::string>("<xmlattr>.class");
                        auto id  = node.get_optional<unsigned>("<xmlattr>.id");
                        if (!cls || !id) throw IOError(what + ": an object without class and id.");
                        const ClassInfo* ci = ClassRegistry::find(*cls);
                        if (!ci || !ci->factory) throw IOError(what + ": unknown or abstract class '" + *cls + "'.");
                        if (base && !ci->isA(*base)) throw IOError(what + ": an object of class " + *cls + " where " + base->name + " is expected.");
                        SerPtr p = ci->factory();
                        objs[*id] = p;
                        for (const auto& kv : node) {
                                if (kv.first == "<xmlattr>" || kv.first == "<xmlcomment>") continue;
                                const AttrInfo* a = ci->findAttr(kv.first);
                                if (!a) throw IOError(what + ": class " + *cls + " has no attribute '" + kv.first + "'.");
                                std::string w = what + ": " + *cls + "." + kv.first;
                                try {
                                        a->set(*p, value(kv.second, *a, w, depth));
                                } catch (IOError&) {
                                        throw;
                                } catch (std::exception& e) {
                                        throw IOError(w + ": " + e.what());
                                }
                        }
                        loaded.push_back(p);
                        return p;
		}
		AttrValue value(const ptree& c, const AttrInfo& a, const std::string& w, int depth) {
			const std::string txt = c.get_value<std::string>();
			switch (a.type) {
				case VariantIndex<bool, AttrValue>::value: return AttrValue(parseInt(txt, w) != 0);
				case VariantIndex<int, AttrValue>::value: return AttrValue(int(parseInt(txt, w)));
				case VariantIndex<long long, AttrValue>::value: return AttrValue(parseInt(txt, w));
				case VariantIndex<Real, AttrValue>::value: return AttrValue(parseReal(txt, w));
				case VariantIndex<std::string, AttrValue>::value: return AttrValue(txt);
				case VariantIndex<std::vector<int>, AttrValue>::value: {
					std::vector<int> v;
					for (auto& s : words(txt))
						v.push_back(int(parseInt(s, w)));
					return AttrValue(v);
				}
				case VariantIndex<std::vector<Real>, AttrValue>::value: {
					std::vector<Real> v;
					for (auto& s : words(txt))
						v.push_back(parseReal(s, w));
					return AttrValue(v);
				}
				case VariantIndex<std::vector<Vector3r>, AttrValue>::value: {
					std::vector<Vector3r> v;
					for (auto& kv : c) {
						if (kv.first != "v") continue;
						auto ws = words(kv.second.get_value<std::string>());
						if (ws.size() != 3) throw IOError(w + ": a vector needs 3 numbers.");
						v.emplace_back(parseReal(ws[0], w), parseReal(ws[1], w), parseReal(ws[2], w));
					}
					return AttrValue(v);
				}
				case VariantIndex<std::vector<std::string>, AttrValue>::value: {
					std::vector<std::string> v;
					for (auto& kv : c)
						if (kv.first == "s") v.push_back(kv.second.get_value<std::string>());
					return AttrValue(v);
				}
				case VariantIndex<SerPtr, AttrValue>::value: return AttrValue(obj(c, a.ptrBase, depth + 1));
				case VariantIndex<SerPtrVec, AttrValue>::value: {
					SerPtrVec v;
					for (auto& kv : c)
						if (kv.first == "item") v.push_back(obj(kv.second, a.ptrBase, depth + 1));
					return AttrValue(v);
				}
			}
			auto ws = words(txt);
			if (size_t n = intsOf(a.type)) {
				if (ws.size() != n) throw IOError(w + ": expected " + std::to_string(n) + " integers.");
				if (n == 2) return AttrValue(Vector2i(int(parseInt(ws[0], w)), int(parseInt(ws[1], w))));
				if (n == 3) return AttrValue(Vector3i(int(parseInt(ws[0], w)), int(parseInt(ws[1], w)), int(parseInt(ws[2], w))));
				Vector6i v;
				for (int i = 0; i < 6; i++)
					v[i] = int(parseInt(ws[i], w));
				return AttrValue(v);
			}
			if (size_t n = realsOf(a.type)) {
				if (ws.size() != n) throw IOError(w + ": expected " + std::to_string(n) + " numbers.");
				std::vector<Real> r;
				for (auto& s : ws)
					r.push_back(parseReal(s, w));
				return unflatten(a.type, r);
			}
			throw IOError(w + ": unsupported type.");
		}
	};

	void runPostLoad(const std::vector<SerPtr>& objs, const std::string& what) {
		for (auto& p : objs) {
			try {
				p->postLoad("");
			} catch (std::exception& e) {
				throw IOError(what + ": invalid " + p->getClassName() + ": " + e.what());
			}
		}
	}

	std::string compress(const std::string& data, const std::string& fileName) {
		if (!endsWith(fileName, ".gz") && !endsWith(fileName, ".bz2")) return data;
		std::ostringstream                  out;
		boost::iostreams::filtering_ostream f;
		if (endsWith(fileName, ".gz")) f.push(boost::iostreams::gzip_compressor());
		else f.push(boost::iostreams::bzip2_compressor());
		f.push(out);
		f << data;
		f.reset();
		return out.str();
	}
	std::string decompress(const std::string& data, const std::string& fileName) {
		if (!endsWith(fileName, ".gz") && !endsWith(fileName, ".bz2")) return data;
		try {
			std::istringstream                  in(data);
			boost::iostreams::filtering_istream f;
			if (endsWith(fileName, ".gz")) f.push(boost::iostreams::gzip_decompressor());
			else f.push(boost::iostreams::bzip2_decompressor());
			f.push(in);
			std::ostringstream out;
			boost::iostreams::copy(f, out);
			return out.str();
		} catch (std::exception& e) {
			throw IOError(fileName + ": cannot decompress (" + e.what() + ").");
		}
	}
}  // namespace

Format formatOf(const std::string& fileName) { return fileName.find("xml") != std::string::npos ? Format::xml : Format::binary; }

std::string toBinary(const SerPtr& root) {
	BinWriter w;
	w.obj(root);
	std::string head(magic, sizeof(magic));
	BinWriter   h;
	h.raw(uint32_t(binaryVersion));
	h.str(realTypeName());
	h.raw(uint64_t(w.out.size()));
	h.raw(uint32_t(crc32(w.out)));
	return head + h.out + w.out;
}

SerPtr fromBinary(const std::string& data, const std::string& what) {
	if (data.size() < sizeof(magic) || std::memcmp(data.data(), magic, sizeof(magic)) != 0)
		throw IOError(what + ": not a yade binary file (no YADEBIN header).");
	BinReader h(data, what);
	h.pos            = sizeof(magic);
	uint32_t version = h.raw<uint32_t>();
	if (version > binaryVersion)
		throw IOError(what + ": written by a newer format version (" + std::to_string(version) + ") than this program reads (" + std::to_string(binaryVersion) + ").");
	std::string real = h.str();
	if (real != realTypeName()) throw IOError(what + ": written with Real=" + real + ", this build uses " + realTypeName() + " (use an XML file to convert).");
	uint64_t size = h.raw<uint64_t>();
	uint32_t crc  = h.raw<uint32_t>();
	if (size != data.size() - h.pos) throw IOError(what + ": the file is truncated or has extra bytes (" + std::to_string(data.size() - h.pos) + " payload bytes, header says " + std::to_string(size) + ").");
	std::string payload = data.substr(h.pos);
	if (crc32(payload) != crc) throw IOError(what + ": checksum mismatch, the file is corrupted.");
	BinReader r(payload, what);
	// version 1 covers two encodings (the class descriptions came without a new version number): the root object's
	// id is followed by its class index, 1, in the later one, by the length of its class name (more than one
	// character) in the first
	if (version == 1 && payload.size() >= 8) {
		uint32_t second;
		std::memcpy(&second, payload.data() + 4, sizeof second);
		r.perObject = second != 1;
	}
	SerPtr root = r.obj();
	if (r.pos != payload.size()) throw IOError(what + ": unexpected data after the scene.");
	runPostLoad(r.loaded, what);
	return root;
}

std::string toXml(const SerPtr& root) {
	ptree     doc;
	ptree&    top = doc.add_child("yade", ptree());
	top.put("<xmlattr>.format", formatVersion);
	top.put("<xmlattr>.real", realTypeName());
	XmlWriter w;
	w.obj(top.add_child("object", ptree()), root);
	std::ostringstream out;
	boost::property_tree::write_xml(out, doc, boost::property_tree::xml_writer_make_settings<std::string>(' ', 1));
	return out.str();
}

SerPtr fromXml(const std::string& data, const std::string& what) {
	ptree doc;
	try {
		std::istringstream in(data);
		boost::property_tree::read_xml(in, doc);
	} catch (std::exception& e) {
		throw IOError(what + ": not a valid XML file (" + e.what() + ").");
	}
	auto top = doc.get_child_optional("yade");
	if (!top) throw IOError(what + ": not a yade XML file (no <yade> element).");
	unsigned version = top->get<unsigned>("<xmlattr>.format", 0);
	if (version == 0) throw IOError(what + ": no format version in the <yade> element.");
	if (version > formatVersion) throw IOError(what + ": written by a newer format version (" + std::to_string(version) + ").");
	auto obj = top->get_child_optional("object");
	if (!obj) throw IOError(what + ": no <object> in the file.");
	XmlReader r;
	r.what      = what;
	SerPtr root = r.obj(*obj, nullptr, 0);
	runPostLoad(r.loaded, what);
	return root;
}

void save(const SerPtr& root, const std::string& fileName) {
	std::string data = formatOf(fileName) == Format::xml ? toXml(root) : toBinary(root);
	data             = compress(data, fileName);
	std::string tmp  = fileName + ".tmp" + std::to_string(getpid());
	{
		std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
		if (!f) throw IOError(fileName + ": cannot write (" + std::strerror(errno) + ").");
		f.write(data.data(), std::streamsize(data.size()));
		f.flush();
		if (!f) {
			std::remove(tmp.c_str());
			throw IOError(fileName + ": writing failed (disk full?); the previous file is kept.");
		}
	}
	if (std::rename(tmp.c_str(), fileName.c_str()) != 0) {
		std::string e = std::strerror(errno);
		std::remove(tmp.c_str());
		throw IOError(fileName + ": cannot rename the temporary file into place (" + e + ").");
	}
}

SerPtr load(const std::string& fileName) {
	std::ifstream f(fileName, std::ios::binary);
	if (!f) throw IOError(fileName + ": cannot open (" + std::strerror(errno) + ").");
	std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
	data = decompress(data, fileName);
	return formatOf(fileName) == Format::xml ? fromXml(data, fileName) : fromBinary(data, fileName);
}

}}  // namespace yade::serialization
