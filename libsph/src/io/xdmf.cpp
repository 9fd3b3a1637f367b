// XDMF 3 temporal collection over the HDF5 snapshots, rewritten atomically after every add().
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sph/io/hdf5_snapshot.hpp>
#include <sph/io/text_output.hpp>
#include <sph/io/xdmf.hpp>
#include <stdexcept>
#include <utility>

namespace sph::io {
namespace {

/// Text for an XML attribute value or element content.
std::string xml_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// Shortest decimal text that reads back as exactly `t` (at least as precise as %.17g).
std::string time_text(double t) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, t);
  return std::string(buf, r.ptr);
}

/// The XDMF attribute type of per-particle field `name` with `c` components (the persistent
/// particle number is the readers' global id).
const char* attribute_type(const std::string& name, int c) {
  if (name == "id" && c == 1) return "GlobalId";
  if (c == 1) return "Scalar";
  if (c == 2 || c == 3) return "Vector";
  return "Matrix";  // e.g. a 2x2 tensor stored as 4 values per particle
}

/// A <DataItem> pointing at dataset `name` in `file`.
std::string data_item(const std::string& file, const std::string& name, Index n, int components,
                      DType type) {
  std::string dims = std::to_string(n);
  if (components != 1) dims += " " + std::to_string(components);
  const bool f64 = type == DType::f64;
  return std::string("<DataItem Format=\"HDF\" Dimensions=\"") + dims + "\" NumberType=\"" +
         (f64 ? "Float" : "Int") + "\" Precision=\"" + (f64 ? "8" : "4") + "\">" +
         xml_escape(file + ":/" + name) + "</DataItem>";
}

}  // namespace

XdmfSeries::XdmfSeries(std::string xdmf_path) : path_(std::move(xdmf_path)) {}

void XdmfSeries::add(const std::string& h5_file, double time, Index n,
                     const std::vector<FieldView>& fields, bool write_now) {
  if (n < 0) throw std::invalid_argument("XDMF '" + path_ + "': negative particle count");
  if (!std::isfinite(time)) {
    throw std::invalid_argument("XDMF '" + path_ + "': non-finite time for '" + h5_file + "'");
  }
  const auto x =
      std::find_if(fields.begin(), fields.end(), [](const FieldView& f) { return f.name == "x"; });
  if (x == fields.end() || x->components != 2 || x->type != DType::f64) {
    throw std::invalid_argument("XDMF '" + path_ + "': snapshot '" + h5_file +
                                "' needs an f64 field \"x\" with 2 components");
  }
  Entry e{h5_file, time, n, {}, {}};
  for (const auto& f : fields) {
    if (f.components < 1) {
      throw std::invalid_argument("XDMF '" + path_ + "': field '" + f.name + "' has no components");
    }
    e.fields.emplace_back(f.name, written_components(f));
    e.types.push_back(f.type);
  }
  entries_.push_back(std::move(e));
  if (!write_now) return;
  try {
    write();
  } catch (...) {
    entries_.pop_back();  // keep the in-memory series equal to what is on disk
    throw;
  }
}

void XdmfSeries::write() const {
  std::string s;
  s += "<?xml version=\"1.0\" ?>\n";
  s += "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  s += "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n";
  s += "  <Domain>\n";
  s += "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& e : entries_) {
    const std::string n = std::to_string(e.n);
    const std::string grid_name = std::filesystem::path(e.file).stem().string();
    s += "      <Grid Name=\"" + xml_escape(grid_name) + "\" GridType=\"Uniform\">\n";
    s += "        <Time Value=\"" + time_text(e.time) + "\"/>\n";
    // One vertex cell per particle, with explicit connectivity: readers that build cells from
    // the topology's data (ParaView's XDMF3 readers) show N cells, not none.
    s += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n +
         "\" NodesPerElement=\"1\">\n";
    s += "          " + data_item(e.file, kConnectivity, e.n, 1, DType::i32) + "\n";
    s += "        </Topology>\n";
    s += "        <Geometry GeometryType=\"XY\">\n";
    s += "          " + data_item(e.file, "x", e.n, 2, DType::f64) + "\n";
    s += "        </Geometry>\n";
    for (std::size_t i = 0; i < e.fields.size(); ++i) {
      const auto& [name, components] = e.fields[i];
      if (name == "x") continue;  // the geometry
      s += "        <Attribute Name=\"" + xml_escape(name) + "\" AttributeType=\"" +
           attribute_type(name, components) + "\" Center=\"Node\">\n";
      s += "          " + data_item(e.file, name, e.n, components, e.types[i]) + "\n";
      s += "        </Attribute>\n";
    }
    s += "      </Grid>\n";
  }
  s += "    </Grid>\n";
  s += "  </Domain>\n";
  s += "</Xdmf>\n";
  write_text_atomic(path_, s);
}

}  // namespace sph::io
