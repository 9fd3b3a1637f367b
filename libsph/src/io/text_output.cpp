// Plain-text run outputs: CSV time series, the flat JSON run record, atomic text files.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sph/io/text_output.hpp>
#include <stdexcept>
#include <system_error>

#include "fd_write.hpp"

#ifndef SPH_VERSION
#define SPH_VERSION "0.0.0"
#endif
#if __has_include("sph_git_hash.h")
#include "sph_git_hash.h"  // generated at every build (cmake/sph_git_hash.cmake)
#endif
#ifndef SPH_GIT_HASH
#define SPH_GIT_HASH "unknown"
#endif

namespace sph::io {
namespace {

std::string errno_text(int err) { return std::strerror(err); }

/// A CSV header cell: quoted (with doubled quotes) only if it needs to be.
std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

void append_csv_number(std::string& out, double v) {
  char buf[64];
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  if (std::isfinite(v) && v == std::trunc(v) && std::fabs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
  } else {
    std::snprintf(buf, sizeof buf, "%.10g", v);
  }
  out += buf;
}

int write_all(int fd, const std::string& text) {
  return detail::write_all(fd, text.data(), text.size());
}

}  // namespace

// ---------------------------------------------------------------------------------------------

void write_text_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  auto fail = [&](const std::string& what, int err) {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + what + ": " + errno_text(err));
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw std::runtime_error("cannot write '" + path + "': cannot create '" + tmp +
                             "': " + errno_text(errno));
  }
  if (const int err = write_all(fd, text); err != 0) {
    ::close(fd);
    fail("write to '" + tmp + "'", err);
  }
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail("fsync of '" + tmp + "'", err);
  }
  if (::close(fd) != 0) fail("close of '" + tmp + "'", errno);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("rename of '" + tmp + "'", errno);

  // Make the rename itself durable. Some file systems cannot fsync a directory (EINVAL).
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    const int rc = ::fsync(dfd);
    const int err = errno;
    ::close(dfd);
    if (rc != 0 && err != EINVAL) {
      throw std::runtime_error("cannot write '" + path + "': fsync of folder '" + dir +
                               "': " + errno_text(err));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// CsvWriter

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns)
    : columns_(std::move(columns)), path_(path) {
  f_ = std::fopen(path_.c_str(), "w");
  if (!f_) throw std::runtime_error("cannot open CSV file '" + path_ + "': " + errno_text(errno));
  std::string header;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) header += ',';
    header += csv_cell(columns_[i]);
  }
  header += '\n';
  if (std::fputs(header.c_str(), f_) < 0 || std::fflush(f_) != 0) {
    const int err = errno;
    std::fclose(f_);
    f_ = nullptr;
    throw std::runtime_error("cannot write CSV file '" + path_ + "': " + errno_text(err));
  }
}

CsvWriter::CsvWriter(const std::string& path, std::vector<std::string> columns, long keep_bytes)
    : columns_(std::move(columns)), path_(path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path_, ec);
  if (ec || static_cast<long>(size) < keep_bytes)
    throw std::runtime_error("cannot continue CSV file '" + path_ + "': it has " +
                             (ec ? std::string("no size") : std::to_string(size) + " bytes") +
                             ", the checkpoint recorded " + std::to_string(keep_bytes));
  std::filesystem::resize_file(path_, static_cast<std::uintmax_t>(keep_bytes), ec);
  if (ec) throw std::runtime_error("cannot cut CSV file '" + path_ + "': " + ec.message());
  f_ = std::fopen(path_.c_str(), "a");
  if (!f_) throw std::runtime_error("cannot open CSV file '" + path_ + "': " + errno_text(errno));
}

long CsvWriter::bytes() const { return std::ftell(f_); }

CsvWriter::~CsvWriter() {
  if (f_) std::fclose(f_);
}

void CsvWriter::row(const std::vector<double>& values) {
  std::vector<std::string> cells(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) append_csv_number(cells[i], values[i]);
  row_text(cells);
}

void CsvWriter::row_text(const std::vector<std::string>& cells) {
  if (cells.size() != columns_.size()) {
    throw std::invalid_argument("CSV file '" + path_ + "': row has " +
                                std::to_string(cells.size()) + " values, header has " +
                                std::to_string(columns_.size()) + " columns");
  }
  std::string line;
  line.reserve(16 * cells.size() + 1);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) line += ',';
    line += cells[i];
  }
  line += '\n';
  if (std::fputs(line.c_str(), f_) < 0 || std::fflush(f_) != 0) {
    throw std::runtime_error("cannot write CSV file '" + path_ + "': " + errno_text(errno));
  }
}

// ---------------------------------------------------------------------------------------------
// JSON, written by nlohmann-json: its escaper, and its number form (the shortest text that reads
// back as the same double; integral doubles keep a ".0"; NaN and infinities become null).

namespace {

using Json = nlohmann::ordered_json;

/// Invalid UTF-8 (a file name in another encoding) is written as U+FFFD rather than thrown.
std::string dump(const Json& j, int indent = -1) {
  return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace

std::string json_quote(const std::string& s) { return dump(Json(s)); }

JsonObject& JsonObject::store(const std::string& key, std::string json) {
  auto it =
      std::find_if(items_.begin(), items_.end(), [&](const auto& kv) { return kv.first == key; });
  if (it != items_.end()) {
    it->second = std::move(json);
  } else {
    items_.emplace_back(key, std::move(json));
  }
  return *this;
}

JsonObject& JsonObject::set_raw(const std::string& key, const std::string& json) {
  if (!Json::accept(json))
    throw std::invalid_argument("JSON key '" + key + "': the raw value is not valid JSON");
  return store(key, json);
}

JsonObject& JsonObject::set(const std::string& key, double value) {
  return store(key, dump(Json(value)));
}
JsonObject& JsonObject::set(const std::string& key, long value) {
  return store(key, dump(Json(value)));
}
JsonObject& JsonObject::set(const std::string& key, bool value) {
  return store(key, dump(Json(value)));
}
JsonObject& JsonObject::set(const std::string& key, const std::string& value) {
  return store(key, dump(Json(value)));
}

std::string JsonObject::str() const {
  Json out = Json::object();
  for (const auto& [key, value] : items_) out[key] = Json::parse(value);
  return dump(out, 2);
}

bool write_text_in_place(const std::string& path, const std::string& text) noexcept {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  const bool synced = write_all(fd, text) == 0 && ::fsync(fd) == 0;
  return ::close(fd) == 0 && synced;
}

void JsonObject::write(const std::string& path) const { write_text_atomic(path, str() + "\n"); }

// ---------------------------------------------------------------------------------------------

const char* version() noexcept { return SPH_VERSION; }
const char* git_hash() noexcept { return SPH_GIT_HASH; }

}  // namespace sph::io
