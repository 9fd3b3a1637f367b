// I/O layer: HDF5 snapshots, XDMF series, CSV and JSON run outputs.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sph/io/hdf5_snapshot.hpp>
#include <sph/io/text_output.hpp>
#include <sph/io/xdmf.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace sph;
using namespace sph::io;

namespace {

/// A fresh folder under the system temp dir, removed (with its contents) at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::random_device rd;
    path_ = fs::temp_directory_path() /
            ("sph_io_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }
  /// Names of all entries in the folder, sorted.
  std::vector<std::string> listing() const {
    std::vector<std::string> v;
    for (const auto& e : fs::directory_iterator(path_)) v.push_back(e.path().filename().string());
    std::sort(v.begin(), v.end());
    return v;
  }

 private:
  fs::path path_;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::size_t count(const std::string& hay, const std::string& needle) {
  std::size_t k = 0;
  for (auto p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++k;
  return k;
}

/// True if every element opened in `xml` is closed in the right order (a small well-formedness
/// check: handles <?..?>, <!...>, self-closing tags and quoted attribute values).
bool tags_balanced(const std::string& xml) {
  std::vector<std::string> stack;
  std::size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 2, "<?") == 0) {
      i = xml.find("?>", i);
      if (i == std::string::npos) return false;
      continue;
    }
    if (xml.compare(i, 2, "<!") == 0) {
      i = xml.find('>', i);
      if (i == std::string::npos) return false;
      continue;
    }
    // Find the end of the tag, skipping quoted attribute values.
    std::size_t j = i + 1;
    char quote = 0;
    for (; j < xml.size(); ++j) {
      if (quote) {
        if (xml[j] == quote) quote = 0;
      } else if (xml[j] == '"' || xml[j] == '\'') {
        quote = xml[j];
      } else if (xml[j] == '<') {
        return false;
      } else if (xml[j] == '>') {
        break;
      }
    }
    if (j >= xml.size()) return false;
    const std::string tag = xml.substr(i + 1, j - i - 1);
    const bool closing = !tag.empty() && tag[0] == '/';
    const bool self_closing = !tag.empty() && tag.back() == '/';
    const std::size_t start = closing ? 1 : 0;
    const std::size_t end = tag.find_first_of(" \t\r\n/>", start);
    const std::string name = tag.substr(start, end == std::string::npos ? end : end - start);
    if (name.empty()) return false;
    if (closing) {
      if (stack.empty() || stack.back() != name) return false;
      stack.pop_back();
    } else if (!self_closing) {
      stack.push_back(name);
    }
    i = j + 1;
  }
  return stack.empty();
}

bool python_h5py_available() {
  return std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") == 0;
}

/// A small 3-particle state: positions (3 x 2), velocity (3 x 2), density, kind, ids.
struct Sample {
  std::vector<double> x{0.0,       0.1,   1.0 / 3.0,
                        -2.5e-300, 1e300, std::numeric_limits<double>::denorm_min()};
  std::vector<double> v{1, 2, 3, 4, 5, 6};
  std::vector<double> rho{1000.0, 999.999999999, -0.0};
  std::vector<std::int32_t> kind{0, 1, 0};
  std::vector<std::int32_t> pair{std::numeric_limits<std::int32_t>::min(), -1, 0, 7,
                                 std::numeric_limits<std::int32_t>::max(), 42};
  std::vector<FieldView> views() const {
    return {{"x", DType::f64, 2, x.data()},
            {"v", DType::f64, 2, v.data()},
            {"rho", DType::f64, 1, rho.data()},
            {"kind", DType::i32, 1, kind.data()},
            {"pair", DType::i32, 2, pair.data()}};
  }
};

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

// =============================================================================================
// HDF5 snapshots

TEST_CASE("snapshot round trip returns exact values, types, shapes and attributes", "[io]") {
  TempDir dir("roundtrip");
  const std::string path = dir.file("s_000000.h5");
  Sample s;
  const long step = 1234567890123L;
  write_snapshot(path, 0.25, step, 3, s.views());

  CHECK(dir.listing() == std::vector<std::string>{"s_000000.h5"});  // no .tmp left behind

  const Snapshot r = read_snapshot(path);
  CHECK(r.time == 0.25);
  CHECK(r.step == step);
  CHECK(r.n == 3);
  REQUIRE(r.f64.size() == 3);
  REQUIRE(r.i32.size() == 2);
  CHECK(same_bits(r.f64.at("x"), s.x));
  CHECK(same_bits(r.f64.at("v"), s.v));
  CHECK(same_bits(r.f64.at("rho"), s.rho));  // including the sign of -0.0
  CHECK(r.i32.at("kind") == s.kind);
  CHECK(r.i32.at("pair") == s.pair);
  CHECK(r.components.at("x") == 2);
  CHECK(r.components.at("v") == 2);
  CHECK(r.components.at("rho") == 1);
  CHECK(r.components.at("kind") == 1);
  CHECK(r.components.at("pair") == 2);
}

TEST_CASE("snapshot overwrites an existing file and keeps odd times exact", "[io]") {
  TempDir dir("overwrite");
  const std::string path = dir.file("snap.h5");
  Sample s;
  write_snapshot(path, 1.0, 1, 3, s.views());
  std::vector<double> x2{9, 8, 7, 6, 5, 4};
  const double t = 0.1 + 0.2;
  write_snapshot(path, t, -5, 3, {{"x", DType::f64, 2, x2.data()}});
  const Snapshot r = read_snapshot(path);
  CHECK(r.time == t);
  CHECK(r.step == -5);
  CHECK(r.f64.size() == 1);
  CHECK(r.i32.empty());
  CHECK(r.f64.at("x") == x2);
  CHECK(dir.listing() == std::vector<std::string>{"snap.h5"});
}

TEST_CASE("snapshot with zero particles round trips", "[io]") {
  TempDir dir("empty");
  const std::string path = dir.file("empty.h5");
  const std::vector<FieldView> fields{{"x", DType::f64, 2, nullptr},
                                      {"rho", DType::f64, 1, nullptr},
                                      {"kind", DType::i32, 1, nullptr}};
  write_snapshot(path, 0.0, 0, 0, fields);
  const Snapshot r = read_snapshot(path);
  CHECK(r.n == 0);
  CHECK(r.time == 0.0);
  CHECK(r.step == 0);
  REQUIRE(r.f64.count("x") == 1);
  REQUIRE(r.f64.count("rho") == 1);
  REQUIRE(r.i32.count("kind") == 1);
  CHECK(r.f64.at("x").empty());
  CHECK(r.f64.at("rho").empty());
  CHECK(r.i32.at("kind").empty());
  CHECK(r.components.at("x") == 2);
  CHECK(r.components.at("rho") == 1);
  CHECK(dir.listing() == std::vector<std::string>{"empty.h5"});

  // No fields at all: only the attributes.
  write_snapshot(path, 2.0, 7, 0, {});
  const Snapshot e = read_snapshot(path);
  CHECK(e.n == 0);
  CHECK(e.time == 2.0);
  CHECK(e.step == 7);
  CHECK(e.f64.empty());
  CHECK(e.i32.empty());
}

TEST_CASE("snapshot errors name the file", "[io]") {
  TempDir dir("errors");
  Sample s;
  const std::string missing_dir = dir.file("no/such/folder/s.h5");
  CHECK_THROWS_AS(write_snapshot(missing_dir, 0, 0, 3, s.views()), std::runtime_error);
  CHECK_THROWS_WITH(write_snapshot(missing_dir, 0, 0, 3, s.views()), Catch::Contains(missing_dir));

  const std::string missing_file = dir.file("absent.h5");
  CHECK_THROWS_AS(read_snapshot(missing_file), std::runtime_error);
  CHECK_THROWS_WITH(read_snapshot(missing_file), Catch::Contains(missing_file));

  // Not an HDF5 file at all.
  const std::string junk = dir.file("junk.h5");
  std::ofstream(junk) << "not hdf5\n";
  CHECK_THROWS_WITH(read_snapshot(junk), Catch::Contains(junk));

  // A duplicate field name is refused before anything is written.
  auto dup = s.views();
  dup.push_back(dup.front());
  CHECK_THROWS_WITH(write_snapshot(dir.file("dup.h5"), 0, 0, 3, dup), Catch::Contains("x"));
  CHECK_FALSE(fs::exists(dir.file("dup.h5")));
  CHECK_FALSE(fs::exists(dir.file("dup.h5.tmp")));
}

TEST_CASE("snapshot is readable by h5py with the documented layout", "[io]") {
  if (!python_h5py_available()) {
    WARN("/usr/bin/python3 with h5py not available; skipping");
    return;
  }
  TempDir dir("h5py");
  const std::string path = dir.file("s.h5");
  Sample s;
  write_snapshot(path, 0.25, 12, 3, s.views());
  const std::string cmd =
      "/usr/bin/python3 -c \"import h5py,sys; f=h5py.File(sys.argv[1],'r'); "
      "assert f['x'].shape==(3,2); assert f['rho'].shape==(3,); assert f['kind'].shape==(3,); "
      "assert f['x'].dtype.str=='<f8'; assert f['kind'].dtype.str=='<i4'; "
      "assert f['x'][2,0]==1e300; assert list(f['pair'][1])==[0,7]; "
      "assert abs(f.attrs['time']-0.25)<1e-15; assert f.attrs['step']==12; "
      "assert f.attrs['step'].dtype.str=='<i8'\" '" +
      path + "'";
  CHECK(std::system(cmd.c_str()) == 0);
}

// =============================================================================================
// XDMF

TEST_CASE("XDMF series lists every snapshot with its time and datasets", "[io]") {
  TempDir dir("xdmf");
  const std::string xdmf = dir.file("run.xdmf");
  Sample s;
  XdmfSeries series(xdmf);
  CHECK_FALSE(fs::exists(xdmf));  // starts empty, nothing written yet

  series.add("s_000000.h5", 0.0, 3, s.views());
  const std::string one = slurp(xdmf);
  CHECK(count(one, "<Grid ") == 2);

  const double t1 = 0.1 + 0.2;  // needs 17 significant digits
  series.add("s_000001.h5", t1, 3, s.views());
  const std::string doc = slurp(xdmf);
  CHECK(dir.listing() == std::vector<std::string>{"run.xdmf"});

  CHECK(tags_balanced(doc));
  CHECK(doc.find("<Xdmf Version=\"3.0\"") != std::string::npos);
  CHECK(count(doc, "GridType=\"Collection\" CollectionType=\"Temporal\"") == 1);
  CHECK(count(doc, "GridType=\"Uniform\"") == 2);
  CHECK(count(doc, "<Grid ") == 3);
  CHECK(count(doc, "</Grid>") == 3);
  CHECK(count(doc, "<Time ") == 2);
  CHECK(count(doc, "TopologyType=\"Polyvertex\" NumberOfElements=\"3\"") == 2);
  CHECK(count(doc, ".h5:/connectivity</DataItem>") == 2);  // one vertex cell per particle
  CHECK(count(doc, "<Geometry GeometryType=\"XY\">") == 2);
  CHECK(count(doc, "<Attribute ") == 8);  // v, rho, kind, pair per grid; x is the geometry
  CHECK(count(doc, "<Attribute Name=\"x\"") == 0);

  CHECK(doc.find("<Time Value=\"0\"/>") != std::string::npos);
  const std::string tkey = "<Time Value=\"";
  const auto grid1 = doc.find("Name=\"s_000001\"");
  REQUIRE(grid1 != std::string::npos);
  const auto tpos = doc.find(tkey, grid1);
  REQUIRE(tpos != std::string::npos);
  CHECK(std::strtod(doc.c_str() + tpos + tkey.size(), nullptr) == t1);

  CHECK(doc.find("Dimensions=\"3 2\" NumberType=\"Float\" Precision=\"8\">s_000000.h5:/x<") !=
        std::string::npos);
  CHECK(doc.find("Dimensions=\"3 2\" NumberType=\"Float\" Precision=\"8\">s_000001.h5:/x<") !=
        std::string::npos);
  CHECK(doc.find("Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\">s_000001.h5:/rho<") !=
        std::string::npos);
  CHECK(doc.find("Dimensions=\"3\" NumberType=\"Int\" Precision=\"4\">s_000000.h5:/kind<") !=
        std::string::npos);
  CHECK(doc.find("Dimensions=\"3 2\" NumberType=\"Int\" Precision=\"4\">s_000000.h5:/pair<") !=
        std::string::npos);
  CHECK(count(doc, "<Attribute Name=\"v\" AttributeType=\"Vector\" Center=\"Node\">") == 2);
  CHECK(count(doc, "<Attribute Name=\"rho\" AttributeType=\"Scalar\" Center=\"Node\">") == 2);
  CHECK(count(doc, "<Attribute Name=\"kind\" AttributeType=\"Scalar\" Center=\"Node\">") == 2);
}

TEST_CASE("XDMF add refuses fields without 2-D positions and leaves the file alone", "[io]") {
  TempDir dir("xdmf_bad");
  const std::string xdmf = dir.file("run.xdmf");
  Sample s;
  XdmfSeries series(xdmf);
  series.add("a.h5", 0.5, 3, s.views());
  const std::string before = slurp(xdmf);
  std::vector<FieldView> no_x{{"rho", DType::f64, 1, s.rho.data()}};
  CHECK_THROWS_AS(series.add("b.h5", 1.0, 3, no_x), std::invalid_argument);
  CHECK(slurp(xdmf) == before);
  CHECK_THROWS_AS(XdmfSeries(dir.file("missing/run.xdmf")).add("a.h5", 0, 3, s.views()),
                  std::runtime_error);
}

TEST_CASE("snapshot carries units, phase names, a vertex per particle and 2D vectors as 3D",
          "[io]") {
  TempDir dir("meta");
  const std::string path = dir.file("s.h5");
  Sample s;
  auto views = s.views();
  views[0].units = "m";
  views[1].units = "m/s";
  views[1].vector = true;  // v: written as N x 3 with z = 0
  views[0].vector = true;  // x stays N x 2: the XY geometry
  write_snapshot(path, 1.5, 7, 3, views, {"water", "sand"});
  const Snapshot r = read_snapshot(path);
  CHECK(r.phase_names == std::vector<std::string>{"water", "sand"});
  CHECK(r.units.at("x") == "m");
  CHECK(r.units.at("v") == "m/s");
  CHECK(r.units.count("rho") == 0);  // no units given, none written
  CHECK(r.components.at("x") == 2);
  REQUIRE(r.components.at("v") == 3);
  CHECK(r.f64.at("v") == std::vector<double>{1, 2, 0, 3, 4, 0, 5, 6, 0});
  CHECK(r.i32.count("connectivity") == 0);  // the writer's own dataset is not a field
  std::vector<FieldView> clash = s.views();
  clash.push_back({"connectivity", DType::i32, 1, s.kind.data()});
  CHECK_THROWS_AS(write_snapshot(dir.file("c.h5"), 0, 0, 3, clash), std::invalid_argument);
}

TEST_CASE("XDMF references resolve to matching HDF5 datasets (python check)", "[io]") {
  if (!python_h5py_available()) {
    WARN("/usr/bin/python3 with h5py not available; skipping");
    return;
  }
  TempDir dir("xdmf_py");
  Sample s;
  XdmfSeries series(dir.file("run.xdmf"));
  for (int k = 0; k < 2; ++k) {
    const std::string name = "s_00000" + std::to_string(k) + ".h5";
    write_snapshot(dir.file(name), 0.5 * k, k, 3, s.views());
    series.add(name, 0.5 * k, 3, s.views());
  }
  const std::string script = dir.file("check.py");
  std::ofstream(script) << R"(import sys, os, h5py
import xml.etree.ElementTree as ET
xdmf = sys.argv[1]
root = ET.parse(xdmf).getroot()
assert root.tag == 'Xdmf' and root.get('Version') == '3.0'
coll = root.find('Domain/Grid')
assert coll.get('GridType') == 'Collection' and coll.get('CollectionType') == 'Temporal'
grids = coll.findall('Grid')
assert [float(g.find('Time').get('Value')) for g in grids] == [0.0, 0.5]
for g in grids:
    n = int(g.find('Topology').get('NumberOfElements'))
    items = g.findall('.//DataItem')
    assert len(items) == 6  # the connectivity, x and four attributes
    topo = g.find('Topology/DataItem')
    assert topo.text.strip().endswith(':/connectivity') and topo.get('NumberType') == 'Int'
    for it in items:
        fname, dset = it.text.strip().split(':')
        with h5py.File(os.path.join(os.path.dirname(xdmf), fname), 'r') as f:
            d = f[dset]
            dims = tuple(int(v) for v in it.get('Dimensions').split())
            assert d.shape == dims, (dset, d.shape, dims)
            assert dims[0] == n
            kind = 'f' if it.get('NumberType') == 'Float' else 'i'
            assert d.dtype.kind == kind and d.dtype.itemsize == int(it.get('Precision'))
)";
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + dir.file("run.xdmf") + "'";
  CHECK(std::system(cmd.c_str()) == 0);
}

// =============================================================================================
// CSV

TEST_CASE("CSV writes the header and formats integers exactly, others with 10 digits", "[io]") {
  TempDir dir("csv");
  const std::string path = dir.file("timeseries.csv");
  {
    CsvWriter csv(path, {"t", "step", "energy"});
    CHECK(csv.columns() == 3);
    CHECK(slurp(path) == "t,step,energy\n");
    csv.row({0.5, 3, 1.0 / 3.0});
    CHECK(slurp(path) == "t,step,energy\n0.5,3,0.3333333333\n");  // flushed per row
    csv.row({1e15, -2, std::nan("")});
    csv.row({-0.0, 123456789012345.0, 1e-20});
    csv.row({std::numeric_limits<double>::infinity(), -7.25, 2.0 / 3.0 * 1e20});
    CHECK_THROWS_AS(csv.row({1, 2}), std::invalid_argument);
    CHECK_THROWS_AS(csv.row({1, 2, 3, 4}), std::invalid_argument);
  }
  CHECK(slurp(path) ==
        "t,step,energy\n"
        "0.5,3,0.3333333333\n"
        "1e+15,-2,nan\n"
        "0,123456789012345,1e-20\n"
        "inf,-7.25,6.666666667e+19\n");
}

TEST_CASE("CSV open failure names the path", "[io]") {
  TempDir dir("csv_bad");
  const std::string path = dir.file("missing/timeseries.csv");
  CHECK_THROWS_AS(CsvWriter(path, {"a"}), std::runtime_error);
  CHECK_THROWS_WITH(CsvWriter(path, {"a"}), Catch::Contains(path));
}

// =============================================================================================
// JSON

TEST_CASE("json_quote escapes quotes, backslashes and control characters", "[io]") {
  CHECK(json_quote("") == "\"\"");
  CHECK(json_quote("plain") == "\"plain\"");
  CHECK(json_quote("a\"b") == R"("a\"b")");
  CHECK(json_quote("a\\b") == R"("a\\b")");
  CHECK(json_quote("line1\nline2\ttab\r") == R"("line1\nline2\ttab\r")");
  CHECK(json_quote(std::string("x\x01y\x1f", 4)) == R"("x\u0001y\u001f")");
  CHECK(json_quote(std::string("nul\0z", 5)) == R"("nul\u0000z")");
  CHECK(json_quote("caf\xc3\xa9") == "\"caf\xc3\xa9\"");  // UTF-8 passes through
}

TEST_CASE("JsonObject encodes values, replaces keys in place and pretty-prints", "[io]") {
  JsonObject j;
  CHECK(j.str() == "{}");
  j.set("name", "dam \"break\"")
      .set("dt", 0.1)
      .set("steps", 1200L)
      .set("threads", 4)
      .set("ok", true)
      .set("bad", std::nan(""))
      .set("inf", std::numeric_limits<double>::infinity())
      .set_raw("size", "[1, 2]");
  CHECK(j.str() ==
        "{\n"
        "  \"name\": \"dam \\\"break\\\"\",\n"
        "  \"dt\": 0.1,\n"
        "  \"steps\": 1200,\n"
        "  \"threads\": 4,\n"
        "  \"ok\": true,\n"
        "  \"bad\": null,\n"
        "  \"inf\": null,\n"
        "  \"size\": [\n"
        "    1,\n"
        "    2\n"
        "  ]\n"
        "}");

  j.set("dt", 2.5e-7).set("ok", false).set("name", std::string("x"));
  CHECK(j.str() ==
        "{\n"
        "  \"name\": \"x\",\n"
        "  \"dt\": 2.5e-07,\n"
        "  \"steps\": 1200,\n"
        "  \"threads\": 4,\n"
        "  \"ok\": false,\n"
        "  \"bad\": null,\n"
        "  \"inf\": null,\n"
        "  \"size\": [\n"
        "    1,\n"
        "    2\n"
        "  ]\n"
        "}");

  // A double stays a double to a reader (2.0, not 2); raw text must be JSON.
  CHECK(JsonObject().set("x", 2.0).str() == "{\n  \"x\": 2.0\n}");
  CHECK_THROWS_AS(JsonObject().set_raw("x", "[1, 2"), std::invalid_argument);
  CHECK_THROWS_AS(JsonObject().set_raw("x", " "), std::invalid_argument);

  // Numbers round-trip exactly, the awkward ones included.
  for (const double v : {1.0 / 3.0, 0.1 + 0.2, 1e-300, 5e-324, 1.7976931348623157e308, -2.5e-7}) {
    const std::string s = JsonObject().set("v", v).str();
    const auto colon = s.find(": ");
    CHECK(std::strtod(s.c_str() + colon + 2, nullptr) == v);
  }
}

TEST_CASE("JsonObject::write is atomic and reports the path on failure", "[io]") {
  TempDir dir("json");
  const std::string path = dir.file("run.json");
  JsonObject j;
  j.set("version", version()).set("git", git_hash()).set("n", 3);
  j.write(path);
  CHECK(slurp(path) == j.str() + "\n");
  j.set("n", 4);
  j.write(path);  // replaces the old file
  CHECK(slurp(path) == j.str() + "\n");
  CHECK(dir.listing() == std::vector<std::string>{"run.json"});

  const std::string bad = dir.file("missing/run.json");
  CHECK_THROWS_AS(j.write(bad), std::runtime_error);
  CHECK_THROWS_WITH(j.write(bad), Catch::Contains(bad));
}

TEST_CASE("version and git hash are non-empty strings", "[io]") {
  REQUIRE(version() != nullptr);
  REQUIRE(git_hash() != nullptr);
  CHECK(std::strlen(version()) > 0);
  CHECK(std::strlen(git_hash()) > 0);
}
