#pragma once
/// Plain-text run outputs: timeseries.csv rows and the run.json record.
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace sph::io {

/// A CSV file with a fixed header; each row is flushed so a crash loses at most one row.
class CsvWriter {
 public:
  CsvWriter(const std::string& path, std::vector<std::string> columns);
  /// Continues an existing file (a resumed run): cuts it to its first `keep_bytes` bytes (what a
  /// checkpoint recorded) and appends from there, without a header.
  CsvWriter(const std::string& path, std::vector<std::string> columns, long keep_bytes);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  /// One value per column, written with 10 significant digits (integers exactly).
  void row(const std::vector<double>& values);
  /// One already-formatted cell per column (numbers and method names such as "cfl").
  void row_text(const std::vector<std::string>& cells);
  std::size_t columns() const noexcept { return columns_.size(); }
  /// Bytes written to the file so far (header included).
  long bytes() const;

 private:
  std::FILE* f_ = nullptr;
  std::vector<std::string> columns_;
  std::string path_;
};

/// A flat JSON object built key by key; values are numbers, strings, booleans or raw JSON text.
class JsonObject {
 public:
  JsonObject& set(const std::string& key, double value);
  JsonObject& set(const std::string& key, long value);
  JsonObject& set(const std::string& key, int value) { return set(key, static_cast<long>(value)); }
  JsonObject& set(const std::string& key, bool value);
  JsonObject& set(const std::string& key, const std::string& value);
  JsonObject& set(const std::string& key, const char* value) {
    return set(key, std::string(value));
  }
  JsonObject& set_raw(const std::string& key, const std::string& json);
  std::string str() const;  ///< pretty-printed, two-space indent, keys in insertion order
  /// Writes str() to PATH.tmp and renames it to PATH. Throws std::runtime_error on failure.
  void write(const std::string& path) const;

 private:
  JsonObject& store(const std::string& key, std::string json);  // json: valid, encoded here
  std::vector<std::pair<std::string, std::string>> items_;      // key, encoded value
};

/// JSON string literal for `s` (quotes and escapes included).
std::string json_quote(const std::string& s);

/// Writes `text` to PATH.tmp, fsyncs it, renames it to PATH and fsyncs the folder, so PATH is
/// always either the old or the new complete file. Throws std::runtime_error naming PATH.
void write_text_atomic(const std::string& path, const std::string& text);
/// Rewrites `path` with `text` in place (truncate, write, fsync): where write_text_atomic cannot
/// (a full disk has no room for the second copy; truncating first frees the old one's blocks).
/// True if all of it is on disk; never throws.
bool write_text_in_place(const std::string& path, const std::string& text) noexcept;

/// The library's version string and the git hash it was built from.
const char* version() noexcept;
const char* git_hash() noexcept;

}  // namespace sph::io
