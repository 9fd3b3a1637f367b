// Plain-text run outputs: CSV time series, the flat JSON run record, atomic text files.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <sph/io/text_output.hpp>
#include <stdexcept>
#include <system_error>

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

/// Shortest text that reads back as exactly `v` (finite values only); valid JSON number syntax.
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// write() all of `text`, retrying after EINTR and short writes. Returns 0 or an errno value.
int write_all(int fd, const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, p, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += w;
    left -= static_cast<std::size_t>(w);
  }
  return 0;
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
// JSON

std::string json_quote(const std::string& s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += ch;  // UTF-8 bytes pass through unchanged
        }
    }
  }
  out += '"';
  return out;
}

JsonObject& JsonObject::set_raw(const std::string& key, const std::string& json) {
  if (json.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw std::invalid_argument("JSON key '" + key + "': empty raw value");
  }
  auto it =
      std::find_if(items_.begin(), items_.end(), [&](const auto& kv) { return kv.first == key; });
  if (it != items_.end()) {
    it->second = json;
  } else {
    items_.emplace_back(key, json);
  }
  return *this;
}

JsonObject& JsonObject::set(const std::string& key, double value) {
  return set_raw(key, json_number(value));
}
JsonObject& JsonObject::set(const std::string& key, long value) {
  return set_raw(key, std::to_string(value));
}
JsonObject& JsonObject::set(const std::string& key, bool value) {
  return set_raw(key, value ? "true" : "false");
}
JsonObject& JsonObject::set(const std::string& key, const std::string& value) {
  return set_raw(key, json_quote(value));
}

std::string JsonObject::str() const {
  if (items_.empty()) return "{}";
  std::string out = "{\n";
  for (std::size_t i = 0; i < items_.size(); ++i) {
    out += "  ";
    out += json_quote(items_[i].first);
    out += ": ";
    out += items_[i].second;
    out += i + 1 < items_.size() ? ",\n" : "\n";
  }
  out += '}';
  return out;
}

void JsonObject::write(const std::string& path) const { write_text_atomic(path, str() + "\n"); }

// ---------------------------------------------------------------------------------------------

const char* version() noexcept { return SPH_VERSION; }
const char* git_hash() noexcept { return SPH_GIT_HASH; }

}  // namespace sph::io
